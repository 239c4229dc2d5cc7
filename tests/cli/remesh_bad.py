#!/usr/bin/env python3
"""Bad input to `meshbrep remesh` gets one clear error line and exit status 1, never a crash:
an open surface, a flat mesh, a self-intersecting surface (checked before TetGen, and with
--no-check handed to TetGen, which crashes in its child process); bad switches, outputs and
option values are status 2.
The STL files are written here; each is drawn in its comment.

Usage: remesh_bad.py MESHBREP_CLI WORK_DIR
"""
import os
import subprocess
import sys

CLI, WORK = sys.argv[1], sys.argv[2]
os.makedirs(WORK, exist_ok=True)
failures = []


def box(lo, hi):
    """12 outward triangles of the box [lo, hi]."""
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0), (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    tris = []
    for a, b, c, d in quads:
        tris += [(v[a], v[b], v[c]), (v[a], v[c], v[d])]
    return tris


def write_stl(name, tris):
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write("solid t\n")
        for t in tris:
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for p in t:
                f.write(f"   vertex {p[0]!r} {p[1]!r} {p[2]!r}\n")
            f.write("  endloop\n endfacet\n")
        f.write("endsolid t\n")
    return path


def expect_error(what, args, words, status=1):
    r = subprocess.run([CLI, *args], capture_output=True, text=True)
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    ok = (r.returncode == status and len(lines) == 1 and lines[0].startswith("meshbrep: error: ")
          and all(w in lines[0] for w in words))
    print(("ok  " if ok else "FAIL") + f" {what}: rc={r.returncode} {r.stderr.strip()}")
    if not ok:
        failures.append(what)


out = os.path.join(WORK, "out.msh")
# Open: the unit cube without its top (10 triangles).
open_box = write_stl("open_box.stl", box((0, 0, 0), (1, 1, 1))[:2] + box((0, 0, 0), (1, 1, 1))[4:])
expect_error("open surface", ["remesh", open_box, "-o", out], ["open_box.stl"])
# Flat: a unit square of two triangles, z = 0.
flat = write_stl("flat.stl", [((0, 0, 0), (1, 0, 0), (1, 1, 0)), ((0, 0, 0), (1, 1, 0), (0, 1, 0))])
expect_error("flat mesh", ["remesh", flat, "-o", out], ["flat.stl"])
# Self-intersecting: the unit cube and a bar poking out through its side x = 1.
cross = write_stl("crossing.stl", box((0, 0, 0), (1, 1, 1)) + box((0.5, 0.25, 0.25), (1.5, 0.75, 0.75)))
expect_error("self-intersecting surface", ["remesh", cross, "-o", out], ["intersects itself", "TF"])
# The same handed to TetGen unchecked: TetGen dies in its child; we report it.
expect_error("TetGen crash", ["remesh", cross, "-o", out, "--no-check"], ["TetGen"])
cube = write_stl("cube.stl", box((0, 0, 0), (1, 1, 1)))
expect_error("bad switches", ["remesh", cube, "-o", out, "--tetgen", "q1.2;ls"], ["--tetgen"], 2)
expect_error("refused switch", ["remesh", cube, "-o", out, "--tetgen", "r"], ["--tetgen"], 2)
expect_error("unknown output", ["remesh", cube, "-o", os.path.join(WORK, "out.obj")], ["out.obj"], 2)
expect_error("bad region volume", ["remesh", cube, "-o", out, "--region-max-volume", "1=x"], ["--region-max-volume"], 2)
expect_error("unknown region tag", ["remesh", cube, "-o", out, "--only-regions", "99"], ["no region has tag 99"], 2)
expect_error("no region left", ["remesh", cube, "-o", out, "--skip-regions", "1"], ["nothing to mesh"])
# And the good cube still works.
r = subprocess.run([CLI, "remesh", cube, "-o", out], capture_output=True, text=True)
print(("ok  " if r.returncode == 0 else "FAIL") + f" closed cube: rc={r.returncode} {r.stderr.strip()}")
if r.returncode != 0:
    failures.append("closed cube")

if failures:
    sys.exit(f"{len(failures)} failures: {failures}")
