#!/usr/bin/env python3
"""`meshbrep info` lists the fields a file carried: two_cubes_twisted's T per node and eps, sig per
cell, with their ranges checked against the values computed here (numpy) from the file's
coordinates and region tags by the formulas of tests/data/loop/SOURCES.md.
Usage: info_fields.py MESHBREP DATA"""
import re
import subprocess
import sys

import meshio

cli, data = sys.argv[1], sys.argv[2]
path = data + "/loop/two_cubes_twisted/input.msh"
out = subprocess.run([cli, "info", path, "--threads", "1"], capture_output=True, text=True, check=True).stdout
lines = out.split("\n")
assert "fields:" in lines, out
got = {}
for line in lines[lines.index("fields:") + 1:]:
    m = re.match(r"  (\S+): per (node|cell), (\d+) components?, (\d+) of (\d+) values given, min (\S+), max (\S+)$", line)
    if not m:
        break
    got[m[1]] = (m[2], int(m[3]), int(m[4]), int(m[5]), float(m[6]), float(m[7]))

mesh = meshio.read(path)
p = mesh.points
tets = mesh.cells_dict["tetra"]
tags = mesh.cell_data_dict["gmsh:physical"]["tetra"]
want = {
    "T": ("node", 300 + 50 * p[:, 0] - 20 * p[:, 1] + 5 * p[:, 2]),
    "eps": ("cell", 0.1 * tags),
    "sig": ("cell", 100 * p[tets][:, :, 0].mean(axis=1)),
}
assert set(got) == set(want), (got, out)
for name, (on, values) in want.items():
    g = got[name]
    assert g[:4] == (on, 1, len(values), len(values)), (name, g)
    assert abs(g[4] - values.min()) <= 1e-6 * max(1, abs(values.min())), (name, g, values.min())
    assert abs(g[5] - values.max()) <= 1e-6 * max(1, abs(values.max())), (name, g, values.max())
print("info fields ok:", ", ".join(sorted(got)))
