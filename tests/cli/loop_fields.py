#!/usr/bin/env python3
"""The solver's state through two cycles of the remeshing loop, read back by Gmsh itself.

For the deformed cases of tests/data/loop that carry a state (two_cubes_twisted, tube_twisted:
T = 300 + 50 x - 20 y + 5 z at the nodes, eps = 0.1 x the region tag and sig = 100 x the centroid's x
in the tets; meta.json has T's coefficients, eps and the integral of sig per region):

  cycle 1: meshbrep remesh input.msh -o out1.msh --features-from reference.msh --size H [--transfer M]
  cycle 2: meshbrep remesh out1.msh -o out2.msh --size H [--transfer M]

Each output is opened with the gmsh Python API (its nodes, its tets per physical volume, and the
views meshbrep wrote as $NodeData/$ElementData) and must give:
- T at every node equal to the linear formula at the node's coordinates (to 1e-9 relative: a linear
  field is reproduced exactly by barycentric interpolation and extrapolation);
- eps in every tet equal to its region's value (average: exactly; conservative: within 1e-6, the
  region's relative volume change, which --keep-volumes keeps at 1e-7);
- the integral of sig over each region within 1% of meta.json's (average) and, with
  --transfer conservative, within 1e-9 of the input's own integral (meta.json, computed on the
  input's tets).

Usage: loop_fields.py MESHBREP_CLI TESTS_DATA_DIR WORK_DIR
"""
import json
import os
import sys

import gmsh
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402
from tet_measures import tet_volumes  # noqa: E402

CLI, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
checks = Checks(verbose=True)


def read_state(path):
    """Node coordinates by tag, tets by physical tag (node tags, element tags), and each view's
    values by node or element tag."""
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    nodes = dict(zip(tags.tolist(), np.asarray(xyz).reshape(-1, 3)))
    regions = {}
    for dim, phys in gmsh.model.getPhysicalGroups(3):
        for ent in gmsh.model.getEntitiesForPhysicalGroup(dim, phys):
            etypes, etags, enodes = gmsh.model.mesh.getElements(3, ent)
            for t, et, en in zip(etypes, etags, enodes):
                if t == 4:  # 4-node tet
                    r = regions.setdefault(phys, ([], []))
                    r[0].extend(et.tolist())
                    r[1].extend(np.asarray(en).reshape(-1, 4).tolist())
    views = {}
    for v in gmsh.view.getTags():
        name = gmsh.option.getString(f"View[{gmsh.view.getIndex(v)}].Name")
        kind, vtags, data, _, _ = gmsh.view.getModelData(v, 0)
        views[name] = (kind, dict(zip(list(vtags), [d[0] for d in data])))
    gmsh.finalize()
    return nodes, regions, views


cases = [c for c in ("two_cubes_twisted", "tube_twisted") if os.path.exists(os.path.join(DATA, "loop", c, "meta.json"))]
checks.that(len(cases) == 2, "the two loop cases with a state are there", str(cases))
for case in cases:
    d = os.path.join(DATA, "loop", case)
    meta = json.load(open(os.path.join(d, "meta.json")))
    c0, cx, cy, cz = meta["T"]
    for mode in ("average", "conservative"):
        src, extra = os.path.join(d, "input.msh"), ["--features-from", os.path.join(d, "reference.msh")]
        for cycle in (1, 2):
            out = os.path.join(WORK, f"{case}_{mode}_{cycle}.msh")
            r, _ = run_cli(CLI, "remesh", src, "-o", out, *extra, "--size", meta["size"], "--quality", 1.4, "--transfer", mode)
            label = f"{case} {mode} cycle {cycle}"
            if not checks.that(r.returncode == 0, f"{label}: remesh", r.stderr.strip()):
                break
            nodes, regions, views = read_state(out)
            checks.that({"T", "eps", "sig"} <= set(views), f"{label}: Gmsh sees the views T, eps, sig", str(list(views)))
            if not {"T", "eps", "sig"} <= set(views):
                break
            T = views["T"][1]
            err = max(abs(T[n] - (c0 + cx * p[0] + cy * p[1] + cz * p[2])) / abs(c0) for n, p in nodes.items() if n in T)
            checks.that(len(T) == len(nodes) and err < 1e-9, f"{label}: T linear at every node", f"{len(T)} of {len(nodes)}, err {err:.2e}")
            for phys, (etags, enodes) in sorted(regions.items()):
                eps = np.array([views["eps"][1][e] for e in etags])
                want = meta["eps"][str(phys)]  # 0.1 x the tag
                tol = 0 if mode == "average" else 1e-6 * want
                checks.that(np.all(np.abs(eps - want) <= tol), f"{label}: eps = {want:g} in every tet of region {phys}",
                            f"range {eps.min():.12g} .. {eps.max():.12g}")
                pts = np.array([[nodes[n] for n in t] for t in enodes])
                vol = tet_volumes(pts.reshape(-1, 3), np.arange(4 * len(enodes)).reshape(-1, 4))
                integral = float(np.dot(vol, [views["sig"][1][e] for e in etags]))
                was = meta["sig_integral"][str(phys)]
                tol = 0.01 if mode == "average" else 1e-9
                checks.that(abs(integral / was - 1) <= tol, f"{label}: integral of sig over region {phys} within {tol:g}",
                            f"{integral:.12g} against {was:.12g}")
            src, extra = out, []
checks.finish("the state came through both cycles")
