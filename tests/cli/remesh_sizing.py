#!/usr/bin/env python3
"""`meshbrep remesh`'s sizing through the CLI, measured on the written mesh (meshio, numpy):

- --region-size on the two unit cubes (tags 100 and 107): each TF's median edge within 30% of the
  smaller size of the regions it bounds (found from the tets on its triangles), and with
  --volume-sizing on (the default) the mean tet and nine in ten within the regular tet of the
  region's size, h^3 / (6 sqrt 2); off, fewer tets;
- --hausdorff D on the cylinder of radius R = 0.4: every edge of the lateral face (its points at
  distance R from the axis) at most sqrt(8 D R), the longest chord whose sagitta h^2 / (8 R) is D;
- bad values and unknown tags: status 2, one line on stderr, nothing written.

Usage: remesh_sizing.py MESHBREP_CLI TESTS_DATA_DIR WORK_DIR
"""
import math
import os
import sys

import meshio
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402

CLI, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
TWO = os.path.join(DATA, "cad-truth", "two_cubes", "volume.msh")
CYL = os.path.join(DATA, "cad-truth", "cylinder", "volume.msh")
checks = Checks(verbose=True)


def check(what, ok, detail=""):
    return checks.that(ok, what, detail)


def run(args):
    return run_cli(CLI, "remesh", *args, timeout=600, echo_failure=True)[0]


def cells(mesh, kind, data):
    for block, values in zip(mesh.cells, mesh.cell_data[data]):
        if block.type == kind:
            return block.data, np.asarray(values)
    raise SystemExit(f"no {kind} cells with {data}")


def face_edges(points, triangles):
    """Lengths of the distinct edges of TRIANGLES."""
    e = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    e = np.unique(e, axis=0)
    return np.linalg.norm(points[e[:, 0]] - points[e[:, 1]], axis=1)


def tet_volumes(points, tets):
    a, b, c, d = (points[tets[:, k]] for k in range(4))
    return np.abs(np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a))) / 6


# --region-size: the left cube (x < 1) and the right one get different sizes.
mesh_in = meshio.read(TWO)
tets_in, tags_in = cells(mesh_in, "tetra", "gmsh:physical")
x = mesh_in.points[tets_in].mean(axis=1)[:, 0]
left, right = int(np.unique(tags_in[x < 1])[0]), int(np.unique(tags_in[x > 1])[0])
asked = {left: 0.08, right: 0.16}
counts = {}
for volumes in ("on", "off"):
    out = os.path.join(WORK, f"two_cubes_{volumes}.vtu")
    r = run([TWO, "-o", out, "--region-size", f"{left}={asked[left]}", "--region-size", f"{right}={asked[right]}",
             "--quality", "1.5", "--volume-sizing", volumes])
    check(f"--region-size, --volume-sizing {volumes}: status 0", r.returncode == 0, r.stderr.strip())
    if r.returncode != 0:
        continue
    m = meshio.read(out)
    tets, region = cells(m, "tetra", "region")
    tris, face = cells(m, "triangle", "face")
    counts[volumes] = len(tets)
    # The regions on each triangle, from the tets that have it as a face.
    regions_of = {}
    for t, g in zip(tets, region):
        for k in range(4):
            key = tuple(sorted(np.delete(t, k)))
            regions_of.setdefault(key, set()).add(int(g))
    if volumes == "on":
        for f in np.unique(face):
            mine = tris[face == f]
            tags = set().union(*(regions_of[tuple(sorted(t))] for t in mine))
            want = min(asked[t] for t in tags)
            med = float(np.median(face_edges(m.points, mine)))
            check(f"TF {f} (regions {sorted(tags)}): median edge {med:.4f} within 30% of {want}",
                  abs(med / want - 1) <= 0.3)
    # TetGen's volume bound is not a hard one next to a kept boundary (-Y: a tet whose split
    # needs a point on the boundary stays), so: the mean tet within it (at least the region's
    # volume over the bound tets) and nine tets in ten.
    vol = tet_volumes(m.points, tets)
    for tag, h in asked.items():
        bound = h ** 3 / (6 * math.sqrt(2))
        mine = vol[region == tag]
        within = float(np.mean(mine <= bound))
        if volumes == "on":
            check(f"--volume-sizing on: region {tag}: mean tet {mine.mean():.3g} <= {bound:.3g}, "
                  f"{100 * within:.1f}% within it", mine.mean() <= bound and within >= 0.9)
if len(counts) == 2:
    check(f"--volume-sizing off makes fewer tets ({counts['off']} against {counts['on']})", counts["off"] < counts["on"])

# --hausdorff on the cylinder of radius 0.4.
R, D = 0.4, 0.002
bound = math.sqrt(8 * D * R)
out = os.path.join(WORK, "cylinder.vtu")
r = run([CYL, "-o", out, "--size", "0.3", "--hausdorff", str(D)])
check("--hausdorff: status 0", r.returncode == 0, r.stderr.strip())
if r.returncode == 0:
    m = meshio.read(out)
    tris, face = cells(m, "triangle", "face")
    p = m.points
    z = p[tris][:, :, 2]
    on_side = np.ptp(z, axis=1) > 1e-9  # the caps lie in z = 0 and z = 1
    lateral = np.unique(face[on_side])
    check("one lateral TF", len(lateral) == 1, str(lateral))
    longest = float(face_edges(p, tris[face == lateral[0]]).max())
    check(f"--hausdorff {D}: lateral edges at most sqrt(8 D R) = {bound:.4f} (longest {longest:.4f})",
          longest <= bound * (1 + 1e-9))

# Bad values: status 2, one line, nothing written.
def expect_error(what, args, words):
    out = os.path.join(WORK, "bad.msh")
    if os.path.exists(out):
        os.remove(out)
    r, _ = run_cli(CLI, "remesh", *args, "-o", out, timeout=120)
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    left_behind = [f for f in os.listdir(WORK) if f.startswith("bad") or f.startswith(".bad")]
    ok = (r.returncode == 2 and len(lines) == 1 and lines[0].startswith("meshbrep: error: ")
          and all(w in lines[0] for w in words) and not left_behind)
    check(what, ok, f"rc={r.returncode} {r.stderr.strip()}" + (f" left: {left_behind}" if left_behind else ""))


for v in ("100=0", "100=-1", "100=nan", "100=inf", "100", "=0.1", "abc=0.1", "100=0.1x"):
    expect_error(f"--region-size {v}", [TWO, "--region-size", v], ["--region-size", v])
expect_error("--region-size unknown tag", [TWO, "--region-size", "7=0.1"], ["--region-size", "no region has tag 7", "100, 107"])
for v in ("0", "-1", "nan", "inf"):
    expect_error(f"--hausdorff {v}", [TWO, "--hausdorff", v], ["--hausdorff"])
for v in ("1", "0.5", "0", "-2", "nan"):
    expect_error(f"--gradation {v}", [TWO, "--size", "0.2", "--gradation", v], ["--gradation"])
expect_error("--region-size with --surface keep", [TWO, "--region-size", "100=0.1", "--surface", "keep"],
             ["--region-size", "--surface keep"])
expect_error("--volume-sizing maybe", [TWO, "--size", "0.2", "--volume-sizing", "maybe"], ["--volume-sizing"])

checks.finish("all ok")
