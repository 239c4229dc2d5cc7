#!/usr/bin/env python3
"""The bench's floor programs count what meshbrep counts: meshbrep_bench_surface, as the
floor (open-addressing weld, sort of (edge, triangle) pairs) and as the naive program (--naive:
std::unordered_map weld, std::sort of the bare edge keys), welds the same vertices and finds the same
edges as `meshbrep extract` on clean STLs (no degenerate or duplicate triangles, so extract drops
nothing), and on a two-triangle STL whose shared corner is written as -0.0 in one of them and +0.0
in the other (one vertex, 4 points). Usage: floor_counts.py BUILD_DIR STL..."""
import os
import re
import struct
import subprocess
import sys
import tempfile

build, files = sys.argv[1], sys.argv[2:]
floor_exe = os.path.join(build, "meshbrep_bench_surface")
meshbrep = os.path.join(build, "meshbrep")
failures = []


def floor_counts(path, *flags):
    p = subprocess.run([floor_exe, path, *flags], capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        sys.exit(f"{floor_exe} {path} {' '.join(flags)} failed: {p.stderr}")
    m = re.search(r"(\d+) welded vertices, (\d+) edges", p.stdout)
    t = re.search(r"^time total +([\d.]+) s$", p.stdout, re.M)
    if not m or not t:
        sys.exit(f"{floor_exe} {path}: no counts or total in {p.stdout!r}")
    return int(m.group(1)), int(m.group(2))


def extract_counts(path):
    p = subprocess.run([meshbrep, "extract", path], capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        sys.exit(f"meshbrep extract {path} failed: {p.stderr}")
    if re.search(r"^note: weld: .*(degenerate|duplicate)", p.stdout, re.M):
        sys.exit(f"{path}: extract dropped triangles, not a clean input for this test")
    m = re.search(r"^mesh: (\d+) vertices, (\d+) edges", p.stdout, re.M)
    return int(m.group(1)), int(m.group(2))


def compare(path, want=None):
    want = want or extract_counts(path)
    for flags in ((), ("--default-heap",), ("--naive",)):
        got = floor_counts(path, *flags)
        if got != want:
            failures.append(f"{path} {' '.join(flags)}: {got[0]} vertices, {got[1]} edges; want {want}")


for f in files:
    compare(f)

with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "signed_zero.stl")
    tris = [[(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)],
            [(-0.0, 0.0, -0.0), (0.0, -1.0, 0.0), (1.0, 0.0, 0.0)]]
    with open(path, "wb") as out:
        out.write(b"\0" * 80 + struct.pack("<I", len(tris)))
        for t in tris:
            out.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0")
    # 4 vertices; 5 edges (the diagonal shared)
    compare(path, (4, 5))
    if extract_counts(path) != (4, 5):
        failures.append(f"{path}: meshbrep extract does not weld -0.0 with +0.0")

for f in failures:
    print("FAIL:", f)
print(f"{len(files) + 1} files, {len(failures)} failures")
sys.exit(1 if failures else 0)
