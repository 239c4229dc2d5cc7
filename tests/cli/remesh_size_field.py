#!/usr/bin/env python3
"""`meshbrep remesh --size-field NAME` through the CLI, measured on the written mesh (meshio, numpy).

The two unit cubes (x from 0 to 2) get a node field h = 0.06 where x < 0.8, else 0.24, written
with meshio as MSH 2.2 $NodeData; remesh --size 0.24 --size-field h:
- the surface where h is 0.06 (triangles with every corner at x < 0.5) has a median edge within
  30% of 0.06;
- inside, TetGen's sizes follow h (-m, the input's tets as background mesh): the tets with their
  centroid at x < 0.5 have a median edge under 0.7 of those at x > 1.5 (the field says 0.25;
  TetGen refines toward it under its radius-edge bound, graded from the surface: 0.62 here);
- a size varying inside one TF: h = 0.03 within 0.25 of the middle of the top face (z = 1, x < 1),
  else 0.24; on that face the triangles within 0.1 of the middle have a median edge within 30% of
  0.03, those more than 0.5 away a median edge over 0.15 (the field's 0.24, graded from the spot
  by at most a factor 2 per edge: a size per TF would be 0.03 over the whole face), and no
  triangle of the face has an angle under 15 degrees;
- errors (status 1, one line naming the file and the field, nothing written): a name the file has
  no node field of (the message lists those it has), a field of 3 components, a zero value.

Usage: remesh_size_field.py MESHBREP_CLI TESTS_DATA_DIR WORK_DIR
"""
import os
import sys

import meshio
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402

CLI, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
checks = Checks(verbose=True)


def check(what, ok, detail=""):
    return checks.that(ok, what, detail)


def run(args):
    return run_cli(CLI, "remesh", *args, timeout=600, echo_failure=False)[0]


m = meshio.read(os.path.join(DATA, "cad-truth", "two_cubes", "volume.msh"))
x = m.points[:, 0]
h = np.where(x < 0.8, 0.06, 0.24)
zero = h.copy()
zero[7] = 0.0
middle = np.array([0.5, 0.5, 1.0])
spot = np.where(np.linalg.norm(m.points - middle, axis=1) < 0.25, 0.03, 0.24)
m.point_data = {"h": h, "v": np.stack([h, h, h], axis=1), "zero": zero, "spot": spot}
m.cell_data = {k: v for k, v in m.cell_data.items() if k.startswith("gmsh:")}
src = os.path.join(WORK, "two_cubes_h.msh")
meshio.write(src, m, file_format="gmsh22", binary=False)



def remeshed(field):
    """remesh SRC --size 0.24 --size-field FIELD: (points, tets, triangles), or None when it failed."""
    out = os.path.join(WORK, f"sized_{field}.msh")
    r = run([src, "-o", out, "--size", "0.24", "--size-field", field, "--quality", "1.4"])
    if not check(f"remesh --size-field {field}", r.returncode == 0, r.stderr.strip()):
        return None
    o = meshio.read(out)
    return (o.points, np.vstack([c.data for c in o.cells if c.type == "tetra"]),
            np.vstack([c.data for c in o.cells if c.type == "triangle"]))


result = remeshed("h")
if result:
    p, tets, tris = result
    fine = tris[np.all(p[tris][:, :, 0] < 0.5, axis=1)]
    e = np.concatenate([np.linalg.norm(p[fine[:, a]] - p[fine[:, b]], axis=1) for a, b in ((0, 1), (1, 2), (2, 0))])
    check("surface where h = 0.06", len(e) > 0 and abs(np.median(e) / 0.06 - 1) < 0.3, f"median edge {np.median(e):.4f}")
    c = p[tets].mean(axis=1)
    te = np.linalg.norm(p[tets[:, 1]] - p[tets[:, 0]], axis=1)
    left, right = np.median(te[c[:, 0] < 0.5]), np.median(te[c[:, 0] > 1.5])
    check("tets follow the field inside", left < 0.7 * right, f"median edge {left:.4f} at x < 0.5, {right:.4f} at x > 1.5")

result = remeshed("spot")
if result:
    p, _, tris = result
    top = tris[np.all((np.abs(p[tris][:, :, 2] - 1) < 1e-9) & (p[tris][:, :, 0] < 1 + 1e-9), axis=1)]
    r_mid = np.linalg.norm(p[top].mean(axis=1) - middle, axis=1)

    def edges(t):
        return np.concatenate([np.linalg.norm(p[t[:, a]] - p[t[:, b]], axis=1) for a, b in ((0, 1), (1, 2), (2, 0))])

    near, far = edges(top[r_mid < 0.1]), edges(top[r_mid > 0.5])
    check("the spot at the field's 0.03", len(near) > 0 and abs(np.median(near) / 0.03 - 1) < 0.3,
          f"median edge {np.median(near) if len(near) else 0:.4f}")
    check("the rest of the face coarse", len(far) > 0 and np.median(far) > 0.15,
          f"median edge {np.median(far) if len(far) else 0:.4f}")
    u, v, w = p[top[:, 0]], p[top[:, 1]], p[top[:, 2]]

    def angle(a, b, c):
        x, y = b - a, c - a
        return np.degrees(np.arccos(np.clip((x * y).sum(1) / np.linalg.norm(x, axis=1) / np.linalg.norm(y, axis=1), -1, 1)))

    smallest = np.minimum(np.minimum(angle(u, v, w), angle(v, w, u)), angle(w, u, v))
    check("the face's triangles: no angle under 15 degrees", len(top) > 0 and smallest.min() >= 15,
          f"smallest {smallest.min() if len(top) else 0:.1f} deg over {len(top)} triangles")

for name, expect in (("nosuch", "no node field of that name (the file has h, spot, v, zero)"),
                     ("v", "has 3 components, a size needs 1"),
                     ("zero", "the value 0, a size must be positive and finite")):
    bad = os.path.join(WORK, f"bad_{name}.msh")
    r = run([src, "-o", bad, "--size", "0.24", "--size-field", name])
    lines = r.stderr.strip().splitlines()
    check(f"--size-field {name}: status 1, one line naming the file and the field",
          r.returncode == 1 and len(lines) == 1 and src in lines[0] and expect in lines[0], r.stderr.strip())
    check(f"--size-field {name}: nothing written", not os.path.exists(bad))

checks.finish("all passed")
