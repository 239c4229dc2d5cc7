#!/usr/bin/python3
"""`meshbrep extract` writes the same bytes for any --threads, with --order input and morton: a surface big enough that
every threaded stage really splits on 2 and 3 threads (the exact weld from 2 x 65,536 corners, the
STL's triangles after it and the mesh edges' chunks of triangles from 2 x 65,536 triangles, their
ranges of vertices from 2 x 65,536 vertices, the normals and crease test from 2 x 32,768
triangles), as a binary STL soup: a torus (curved, no creases) pierced by nothing, and a box cut
into a fine grid (creases, corners), 288,000 triangles and 144,002 vertices in all.

usage: threads_identical.py MESHBREP WORKDIR
"""
import filecmp
import json
import math
import os
import struct
import subprocess
import sys


def torus(n_major, n_minor, R, r, centre):
    def p(i, j):
        u, v = 2 * math.pi * (i % n_major) / n_major, 2 * math.pi * (j % n_minor) / n_minor
        return ((R + r * math.cos(v)) * math.cos(u) + centre[0], (R + r * math.cos(v)) * math.sin(u) + centre[1],
                r * math.sin(v) + centre[2])
    for i in range(n_major):
        for j in range(n_minor):
            a, b, c, d = p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)
            yield (a, b, c)
            yield (a, c, d)


def box(n, size, origin):
    # six sides of an n x n grid each, outward; corners computed from integer grid positions so
    # that shared edges of the sides weld exactly
    def q(x, y, z):
        return (origin[0] + size * x / n, origin[1] + size * y / n, origin[2] + size * z / n)
    for axis in range(3):
        for side in (0, n):
            for i in range(n):
                for j in range(n):
                    def at(a, b):
                        c = [0, 0, 0]
                        c[axis], c[(axis + 1) % 3], c[(axis + 2) % 3] = side, a, b
                        return q(*c)
                    a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
                    if side == 0:
                        a, c = c, a  # keep the normal outward on the low side
                    yield (a, b, c)
                    yield (a, c, d)


def main():
    cli, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    tris = list(torus(480, 280, 3.0, 1.0, (0, 0, 0))) + list(box(40, 2.0, (6.0, -1.0, -1.0)))
    assert len(tris) == 480 * 280 * 2 + 6 * 40 * 40 * 2 == 288_000  # 3 chunks of 65,536 on 3 threads
    stl = os.path.join(work, "threads.stl")
    with open(stl, "wb") as f:
        f.write(b"meshbrep threads test".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<12fH", 0, 0, 0, *t[0], *t[1], *t[2], 0))
    for order in ("input", "morton"):  # morton: past 2^16 triangles, the radix sort
        outputs = {}
        for threads in (1, 2, 3):
            base = os.path.join(work, f"{order}_t{threads}")
            cmd = [cli, "extract", stl, "--threads", str(threads), "--order", order, "--json", base + ".json",
                   "--msh", base + ".msh", "--vtu", base + ".vtu"]
            run = subprocess.run(cmd, capture_output=True, text=True)
            if run.returncode != 0:
                sys.exit(f"FAIL: {' '.join(cmd)} exited {run.returncode}: {run.stderr.strip()}")
            lines = [l for l in run.stdout.splitlines() if not l.startswith("time ")]
            outputs[threads] = (base, lines)
        ref, ref_lines = outputs[1]
        # the torus is one TF and its one TS; the box 6 TFs, 12 TEs, 8 TVs (independent of the output)
        with open(ref + ".json") as f:
            brep = json.load(f)
        counts = {k: len(brep[k]) for k in ("faces", "edges", "vertices", "shells")}
        if counts != {"faces": 7, "edges": 12, "vertices": 8, "shells": 2}:
            sys.exit(f"FAIL: --order {order}: unexpected BRep counts {counts}")
        for threads in (2, 3):
            base, lines = outputs[threads]
            for ext in (".json", ".msh", ".vtu"):
                if not filecmp.cmp(ref + ext, base + ext, shallow=False):
                    sys.exit(f"FAIL: --order {order} --threads {threads} wrote a different {ext} than --threads 1")
            if lines != ref_lines:
                sys.exit(f"FAIL: --order {order} --threads {threads} printed a different report than --threads 1")
    print(f"ok: {len(tris)} triangles, identical JSON, MSH and VTU for 1, 2 and 3 threads, in input and Morton order")


if __name__ == "__main__":
    main()
