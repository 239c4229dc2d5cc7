#!/usr/bin/env python3
"""End-to-end `meshbrep remesh` through the CLI, checked with independent readers.

For each volume input: the output .msh opened by Gmsh's own reader has one physical volume per
input tag with the input's volume (computed here from the input cells with numpy), one physical
surface per input surface tag and per region pair of the TFs without one, whose area equals its
TFs' (from `meshbrep extract --json` of the input), and the remeshing loop holds: extract(output) gives the same BRep as extract(input) (counts,
region tags and volumes, the same TF partition of the boundary triangles), and remesh(output)
again gives the same BRep. Surface inputs give one region per bounded cell.

Usage: remesh_e2e.py MESHBREP_CLI TESTS_DATA_DIR WORK_DIR [case ...]
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402
from remesh_summary import summary, tet_volumes  # noqa: E402

CLI, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
checks = Checks()
check = checks.that


def run(*args):
    return run_cli(CLI, *args)[0]


def remesh_ok(name, path, out):
    r = run("remesh", path, "-o", out)
    if not check(r.returncode == 0, f"{name}: remesh failed: {r.stderr.strip()}"):
        return False
    print(r.stdout, end="")
    return True


def extract_json(path, name):
    out = os.path.join(WORK, name + ".json")
    r = run("extract", path, "--json", out)
    if r.returncode != 0:
        raise SystemExit(f"extract {path} failed: {r.stderr}")
    with open(out) as f:
        return json.load(f)


def input_volumes(path, brep):
    """Volume per region tag from the input cells (tets; hexes split into 6 tets), via meshio; for
    formats meshio cannot read (MFEM), the BRep's region volumes (summed from the cells by meshbrep)."""
    import meshio
    with open(path, "rb") as f:
        mfem = f.read(4) == b"MFEM"
    if mfem:
        vols = {}
        for r in brep["regions"]:
            vols[r["tag"]] = vols.get(r["tag"], 0.0) + r["volume"]
        return vols
    m = meshio.read(path)
    pts = np.asarray(m.points, dtype=float)
    vols = {}
    for i, block in enumerate(m.cells):
        tags = None
        for key in ("gmsh:physical", "medit:ref", "tetgen:ref"):
            if key in m.cell_data:
                tags = np.asarray(m.cell_data[key][i]).astype(int).reshape(-1)
                break
        if block.type == "tetra":
            v = tet_volumes(pts, np.asarray(block.data))
        elif block.type == "hexahedron":
            h = np.asarray(block.data)
            split = [(0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)]
            v = sum(tet_volumes(pts, h[:, list(s)]) for s in split)
        else:
            continue
        if tags is None:
            tags = np.zeros(len(v), dtype=int)
        for t in np.unique(tags):
            vols[int(t)] = vols.get(int(t), 0.0) + float(np.sum(v[tags == t]))
    return vols


def tf_areas(brep):
    pts = np.asarray(brep["mesh"]["vertices"], dtype=float)
    tris = np.asarray(brep["mesh"]["triangles"], dtype=int)
    face = np.asarray(brep["mesh"]["triangle_face"], dtype=int)
    a, b, c = (pts[tris[:, k]] for k in range(3))
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    return np.bincount(face, weights=area, minlength=len(brep["faces"]))


def partition(brep):
    """The TF partition of the surface triangles, as a set of frozensets of coordinate triples."""
    pts = [tuple(p) for p in brep["mesh"]["vertices"]]
    groups = {}
    for tri, f in zip(brep["mesh"]["triangles"], brep["mesh"]["triangle_face"]):
        groups.setdefault(f, set()).add(tuple(sorted(pts[i] for i in tri)))
    return {frozenset(g) for g in groups.values()}


def regions_of(brep):
    return sorted((r["tag"], round(r["volume"], 9)) for r in brep["regions"])


def same_brep(a, b, what):
    check(a["summary"] == b["summary"], f"{what}: counts {a['summary']} vs {b['summary']}")
    ra, rb = sorted((r["tag"], r["volume"]) for r in a["regions"]), sorted((r["tag"], r["volume"]) for r in b["regions"])
    check([t for t, _ in ra] == [t for t, _ in rb], f"{what}: region tags {ra} vs {rb}")
    check(all(abs(x - y) <= 1e-9 * abs(x) for (_, x), (_, y) in zip(ra, rb)), f"{what}: region volumes {ra} vs {rb}")
    check(partition(a) == partition(b), f"{what}: TF partitions differ")


def volume_case(name, path, only_loop=False):
    print(f"== {name}: {path}", flush=True)
    out = os.path.join(WORK, name + ".msh")
    if not remesh_ok(name, path, out):
        return
    s = summary(out)
    bin_ = extract_json(path, name + ".in")
    vin = input_volumes(path, bin_)
    tags_out = sorted(int(t) for t in s["regions"])
    check(tags_out == sorted(vin), f"{name}: physical volumes {tags_out} vs input tags {sorted(vin)}")
    for t, v in vin.items():
        got = s["regions"].get(str(t), {}).get("volume", 0.0)
        check(abs(got - v) <= 1e-9 * abs(v), f"{name}: tag {t} volume {got} vs input {v}")
        check(s["regions"].get(str(t), {}).get("negative", 1) == 0, f"{name}: tag {t} has non-positive tets")
    # Physical surfaces: the input's surface tags, and one generated tag per region pair of the TFs
    # without one (above the input's, in the order of the pairs), each with the area of its TFs.
    areas = tf_areas(bin_)
    want_area = {}
    side = [r["tag"] if r["tag"] is not None else i + 1 for i, r in enumerate(bin_["regions"])]
    inf = float("inf")
    pairs = {}
    for f, face in enumerate(bin_["faces"]):
        if face["surface_tag"] is not None:
            want_area[face["surface_tag"]] = want_area.get(face["surface_tag"], 0.0) + areas[f]
        else:
            ab = tuple(sorted(side[r] if r is not None else inf for r in (face["front_region"], face["back_region"])))
            pairs[ab] = pairs.get(ab, 0.0) + areas[f]
    top = max([t for t in want_area] + [0])
    for k, ab in enumerate(sorted(pairs)):
        want_area[top + 1 + k] = pairs[ab]
    surf_tags = sorted(int(t) for t in s["surfaces"])
    check(surf_tags == sorted(t for t in want_area if t > 0), f"{name}: physical surfaces {surf_tags[:8]}... vs {sorted(want_area)[:8]}...")
    for t in surf_tags:
        got, want = s["surfaces"][str(t)]["area"], want_area.get(t, 0.0)
        check(abs(got - want) <= 1e-9 * want, f"{name}: surface {t} area {got} vs {want}")
    # The remeshing loop.
    bout = extract_json(out, name + ".out")
    same_brep(bin_, bout, f"{name}: extract(remesh(input)) vs extract(input)")
    out2 = os.path.join(WORK, name + ".2.msh")
    r = run("remesh", out, "-o", out2)
    if check(r.returncode == 0, f"{name}: remesh of the output failed: {r.stderr.strip()}"):
        same_brep(bout, extract_json(out2, name + ".out2"), f"{name}: second round")


def surface_case(name, path):
    print(f"== {name}: {path}", flush=True)
    out = os.path.join(WORK, name + ".msh")
    if not remesh_ok(name, path, out):
        return
    brep = extract_json(path, name + ".in")
    s = summary(out)
    n_regions = len(brep["regions"])
    check(n_regions >= 1, f"{name}: no bounded cell")
    check(len(s["regions"]) == n_regions, f"{name}: {len(s['regions'])} physical volumes vs {n_regions} bounded cells")
    want = sorted(r["volume"] for r in brep["regions"])
    got = sorted(v["volume"] for v in s["regions"].values())
    check(all(abs(x - y) <= 1e-9 * abs(x) for x, y in zip(want, got)), f"{name}: volumes {got} vs {want}")


CASES = {
    # name: (kind, path relative to DATA)
    "nested_cubes": ("volume", "volume/nested_cubes.msh"),
    "t5": ("volume", "volume/t5.msh"),
    "indheat": ("volume", "volume/indheat.msh"),
    "compsolid": ("volume", "volume/compsolid.mesh"),
    "example1": ("volume", "volume/example.1.node"),
    "beam_hex": ("volume", "volume/beam-hex.mesh"),
    "three_blocks": ("volume", "../../examples/three_blocks.msh"),
    "hinge": ("surface", "surface/hinge.stl"),
    "t5_surfaces": ("surface", "surface/t5_surfaces.stl"),
}
cad = os.path.join(DATA, "cad-truth")
if os.path.isdir(cad):
    for d in sorted(os.listdir(cad)):
        if os.path.exists(os.path.join(cad, d, "volume.msh")):
            CASES["cad_" + d] = ("volume", f"cad-truth/{d}/volume.msh")

wanted = sys.argv[4:] or list(CASES)
for name in wanted:
    kind, rel = CASES[name]
    path = os.path.normpath(os.path.join(DATA, rel))
    if not os.path.exists(path):
        check(False, f"{name}: missing test file {path}")
        continue
    (volume_case if kind == "volume" else surface_case)(name, path)

checks.finish("all remesh end-to-end checks passed")
