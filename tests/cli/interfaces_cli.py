#!/usr/bin/env python3
"""`meshbrep extract --interfaces F` against an independent count.

For t5.msh (five inclusions in a matrix) and nested_cubes.msh, the interfaces are found here from
the input alone (meshio + numpy): every tet face shared by two tets of different physical tags,
its area summed per pair of tags (smaller first), and for each such face the tet of the larger tag.
Then for every output format:
- .stl: one solid per pair, named "A|B", whose triangles have the pair's area, each normal pointing
  into the tet of tag B (the one of the two tets on that face whose fourth corner lies on the
  normal's side);
- .obj: a group per pair with the pair's area;
- .vtu (meshio): cell data back_tag/front_tag = (A, B), the pair's area;
- .msh (meshio, MSH 2.2): a physical surface per pair named "A|B", the pair's area;
and the areas printed on stdout ("interface A|B: ... area X") are the pair's. A bad extension is
status 2 with one line naming it, and nothing is written.

Usage: interfaces_cli.py MESHBREP_CLI TESTS_DATA_DIR WORK_DIR
"""
import os
import re
import sys

import meshio
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402

CLI, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
checks = Checks(verbose=True)


def area(p, tris):
    return 0.5 * np.linalg.norm(np.cross(p[tris[:, 1]] - p[tris[:, 0]], p[tris[:, 2]] - p[tris[:, 0]]), axis=1)


def truth(path):
    """Per pair (a, b), a < b: its area; and per shared face (sorted node triple) the higher-tag
    tet's fourth node, to check orientation."""
    m = meshio.read(path)
    tets = np.vstack([c.data for c in m.cells if c.type == "tetra"])
    tags = np.concatenate([np.asarray(d) for c, d in zip(m.cells, m.cell_data["gmsh:physical"]) if c.type == "tetra"])
    faces = {}
    for t, tag in zip(tets, tags):
        for k in range(4):
            f = tuple(sorted(np.delete(t, k)))
            faces.setdefault(f, []).append((tag, t[k]))
    pairs, beyond = {}, {}
    for f, sides in faces.items():
        if len(sides) == 2 and sides[0][0] != sides[1][0]:
            (ta, na), (tb, nb) = sorted(sides)
            key = (int(ta), int(tb))
            pairs[key] = pairs.get(key, 0.0) + area(m.points, np.array([f]))[0]
            beyond[f] = nb  # the fourth corner of the higher-tag tet
    return m.points, pairs, beyond


def close(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(b))


for case in ("t5.msh", "nested_cubes.msh"):
    src = os.path.join(DATA, "volume", case)
    pts, want, beyond = truth(src)
    names = {f"{a}|{b}" for a, b in want}
    index = {tuple(p): i for i, p in enumerate(pts)}
    base = os.path.join(WORK, case.split(".")[0])
    for ext in ("stl", "obj", "vtu", "msh"):
        out = f"{base}_if.{ext}"
        r, _ = run_cli(CLI, "extract", src, "--interfaces", out)
        if not checks.that(r.returncode == 0, f"{case} --interfaces .{ext}", r.stderr.strip()):
            continue
        if ext == "stl":
            printed = {m.group(1): float(m.group(2)) for m in re.finditer(r"^interface (\S+): .* area (\S+)$", r.stdout, re.M)}
            checks.that(set(printed) == names and all(close(printed[f"{a}|{b}"], v) for (a, b), v in want.items()),
                        f"{case}: printed areas per pair", f"{printed} against {want}")
            solids, cur, oriented, total = {}, None, 0, 0
            verts = []
            for line in open(out):
                w = line.split()
                if w[0] == "solid":
                    cur = w[1]
                    solids[cur] = 0.0
                elif w[0] == "vertex":
                    verts.append(np.array([float(x) for x in w[1:]]))
                elif w[0] == "endloop":
                    a, b, c = verts
                    solids[cur] += 0.5 * np.linalg.norm(np.cross(b - a, c - a))
                    face = tuple(sorted(index[tuple(v)] for v in verts))
                    n = np.cross(b - a, c - a)
                    oriented += np.dot(pts[beyond[face]] - a, n) > 0
                    total += 1
                    verts = []
            checks.that(set(solids) == names and all(close(solids[f"{a}|{b}"], v) for (a, b), v in want.items()),
                        f"{case}: .stl solids per pair with their areas", str(solids))
            checks.that(total > 0 and oriented == total, f"{case}: every .stl normal points into the larger tag",
                        f"{oriented} of {total}")
        elif ext == "obj":
            groups, cur, v = {}, None, []
            for line in open(out):
                w = line.split()
                if not w or w[0] == "#":
                    continue
                if w[0] == "v":
                    v.append([float(x) for x in w[1:]])
                elif w[0] == "g":
                    cur = w[1]
                    groups[cur] = []
                elif w[0] == "f":
                    groups[cur].append([int(x) - 1 for x in w[1:]])
            v = np.array(v)
            got = {g: area(v, np.array(t)).sum() for g, t in groups.items()}
            checks.that(set(got) == names and all(close(got[f"{a}|{b}"], x) for (a, b), x in want.items()),
                        f"{case}: .obj groups per pair with their areas", str(got))
        elif ext == "vtu":
            m = meshio.read(out)
            tri = m.cells_dict["triangle"]
            lo, hi = m.cell_data["back_tag"][0], m.cell_data["front_tag"][0]
            a = area(m.points, tri)
            got = {(int(x), int(y)): a[(lo == x) & (hi == y)].sum() for x, y in set(zip(lo, hi))}
            checks.that(set(got) == set(want) and all(close(got[k], x) for k, x in want.items()),
                        f"{case}: .vtu back_tag/front_tag per pair with their areas", str(got))
        else:
            m = meshio.read(out)
            tri = m.cells_dict["triangle"]
            phys = m.cell_data_dict["gmsh:physical"]["triangle"]
            by_name = {name: int(tag_dim[0]) for name, tag_dim in m.field_data.items()}
            a = area(m.points, tri)
            got = {name: a[phys == tag].sum() for name, tag in by_name.items()}
            checks.that(set(got) == names and all(close(got[f"{x}|{y}"], v) for (x, y), v in want.items()),
                        f"{case}: .msh physical surfaces named per pair with their areas", str(got))

bad = os.path.join(WORK, "t5_if.ply")
r, _ = run_cli(CLI, "extract", os.path.join(DATA, "volume", "t5.msh"), "--interfaces", bad)
lines = r.stderr.strip().splitlines()
checks.that(r.returncode == 2 and len(lines) == 1 and "t5_if.ply" in lines[0] and not os.path.exists(bad),
            "--interfaces with an extension no writer has: status 2, one line, nothing written", r.stderr.strip())
checks.finish("all --interfaces checks passed")
