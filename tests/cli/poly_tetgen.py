#!/usr/bin/env python3
"""The .poly that `meshbrep remesh --poly` writes is the PLC TetGen gets: the `tetgen` program meshes
it (-pA: PLC, region attributes) into tets whose attributes are exactly the input region tags, and
whose per-tag volumes equal the input cells' volumes (the boundary is kept, so 1e-9 relative).

poly_tetgen.py MESHBREP DATA_DIR WORK_DIR
"""
import os, shutil, subprocess, sys

cli, data, work = sys.argv[1:4]
tetgen = shutil.which("tetgen")
if not tetgen:
    print("tetgen program not installed: skipped")
    sys.exit(77)
os.makedirs(work, exist_ok=True)


def tet_volume(p, q, r, s):
    a = [q[i] - p[i] for i in range(3)]
    b = [r[i] - p[i] for i in range(3)]
    c = [s[i] - p[i] for i in range(3)]
    return abs(a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6


def tag_volumes_msh22(path):
    """Per physical tag, the volume of the tets of an MSH 2.2 ASCII file (the cad-truth volume.msh)."""
    lines = open(path).read().split("\n")
    nodes, vol = {}, {}
    i = lines.index("$Nodes") + 2
    while lines[i] != "$EndNodes":
        t, x, y, z = lines[i].split()
        nodes[int(t)] = (float(x), float(y), float(z))
        i += 1
    i = lines.index("$Elements") + 2
    while lines[i] != "$EndElements":
        f = [int(v) for v in lines[i].split()]
        if f[1] == 4:
            ntags = f[2]
            tag = f[3]
            vol[tag] = vol.get(tag, 0.0) + tet_volume(*[nodes[n] for n in f[3 + ntags:7 + ntags]])
        i += 1
    return vol


def tag_volumes_tetgen(base):
    node = [l.split() for l in open(base + ".node") if l.strip() and not l.startswith("#")]
    pts = {int(r[0]): tuple(map(float, r[1:4])) for r in node[1:]}
    ele = [l.split() for l in open(base + ".ele") if l.strip() and not l.startswith("#")]
    assert int(ele[0][2]) == 1, "expected one region attribute per tet"
    vol = {}
    for r in ele[1:]:
        tag = int(float(r[5]))
        vol[tag] = vol.get(tag, 0.0) + tet_volume(*[pts[int(v)] for v in r[1:5]])
    return vol


failed = []
for case in ("two_cubes", "box_with_void", "cylinder"):
    src = os.path.join(data, "cad-truth", case, "volume.msh")
    poly = os.path.join(work, case + ".poly")
    subprocess.run([cli, "remesh", src, "-o", os.path.join(work, case + ".msh"), "--poly", poly],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run([tetgen, "-pAQ", poly], check=True, cwd=work, stdout=subprocess.DEVNULL)
    got = tag_volumes_tetgen(os.path.join(work, case + ".1"))
    want = tag_volumes_msh22(src)
    if sorted(got) != sorted(want):
        print(f"{case}: tetgen region attributes {sorted(got)}, input tags {sorted(want)}")
        failed.append(case)
        continue
    wrong = [t for t in want if abs(got[t] - want[t]) > 1e-9 * max(1.0, want[t])]
    for t in wrong:
        print(f"{case}: tag {t}: tetgen volume {got[t]!r}, input {want[t]!r}")
    if wrong:
        failed.append(case)
    else:
        print(f"{case}: tags {sorted(got)}, volumes ok")
print(f"{3 - len(failed)} passed, {len(failed)} failed")
sys.exit(1 if failed else 0)
