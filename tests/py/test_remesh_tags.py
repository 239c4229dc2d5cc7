#!/usr/bin/env python3
"""The surface tags and the BRep in `meshbrep remesh`'s outputs, read by Gmsh's own reader and by
meshio. For each input: the MSH 4.1 output opens in Gmsh with as many points, curves, surfaces and
volumes as the BRep has TVs, TEs, TFs and TRs (cad-truth: truth.json's counts), a point element on
each point, line elements on each curve along edges of the output triangles; the physical volumes
are the input's (tags and names); every output triangle carries, in MSH 4.1 and 2.2, Medit, TetGen
.face and VTU (cell data surface_tag, meshio), the input's surface tag of the face it lies on
(read from the input here with Gmsh) or, on a face without one, a tag of its own per pair of region
tags it separates, above the input's surface tags and named "A|B" / "A|outside"; the VTU's
`region` is the input's region tag of the tet.
Usage: test_remesh_tags.py --cli MESHBREP --out DIR INPUT..."""
import json
import os
import subprocess
import sys

import gmsh
import meshio
import numpy as np

from meshbrep_outputs import Failures, case_name, extract_options, load_brep

TET_FACES = ((1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1))


def key(p):
    """A triangle by its sorted corner coordinates."""
    return tuple(sorted(tuple(float(x) for x in c) for c in p))


def gmsh_open(path):
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    pts = np.zeros((int(tags.max()) + 1, 3))
    pts[tags.astype(np.int64)] = xyz.reshape(-1, 3)
    return pts


def elements(dim, ent, etype, n):
    types, _, nodes = gmsh.model.mesh.getElements(dim, ent)
    out = [np.asarray(nd, dtype=np.int64).reshape(-1, n) for t, nd in zip(types, nodes) if t == etype]
    return np.concatenate(out) if out else np.zeros((0, n), dtype=np.int64)


def physical_of(dim, ent):
    groups = gmsh.model.getPhysicalGroupsForEntity(dim, ent)
    return int(groups[0]) if len(groups) else None


def read_input(path):
    """From the input, with Gmsh: the region tag of each tet, the surface tag of each tagged
    triangle (its physical group, else its entity's tag, as the MSH readers give), the names, and
    the region tags on both sides of every boundary / interface face."""
    pts = gmsh_open(path)
    names = {(d, t): gmsh.model.getPhysicalName(d, t) for d in (2, 3) for _, t in gmsh.model.getPhysicalGroups(d)}
    tets, tet_tag = [], []
    for _, e in gmsh.model.getEntities(3):
        t = elements(3, e, 4, 4)
        tets.append(t)
        tag = physical_of(3, e)
        tet_tag.append(np.full(len(t), tag if tag is not None else e))
    tets, tet_tag = np.concatenate(tets), np.concatenate(tet_tag)
    tagged = {}
    for _, e in gmsh.model.getEntities(2):
        tag = physical_of(2, e)
        for tri in elements(2, e, 2, 3):
            tagged[key(pts[tri])] = tag if tag is not None else e
    gmsh.finalize()
    sides = {}
    for tet, tag in zip(tets, tet_tag):
        for f in TET_FACES:
            sides.setdefault(key(pts[tet[list(f)]]), []).append(int(tag))
    pair = {}
    for k, tags in sides.items():
        if len(tags) == 1 or tags[0] != tags[1] or k in tagged:
            pair[k] = tuple(sorted(tags)) if len(tags) == 2 else (tags[0], None)
    return {"region_tags": sorted(set(int(t) for t in tet_tag)), "tagged": tagged, "pair": pair, "names": names}


def pair_name(p):
    return f"{p[0]}|{p[1] if p[1] is not None else 'outside'}"


class Expect:
    """Checks the tag of each output triangle against the input."""

    def __init__(self, inp, fail, what):
        self.inp, self.fail, self.what = inp, fail, what
        self.top = max([t for t in inp["tagged"].values()] + [0])
        self.generated = {}  # tag -> pair
        self.bad = 0
        self.count = 0

    def triangle(self, k, tag):
        self.count += 1
        want = self.inp["tagged"].get(k)
        if want is not None:
            self.bad += tag != want
            return
        p = self.inp["pair"].get(k)
        if p is None or tag <= self.top:
            self.bad += 1
            return
        self.bad += self.generated.setdefault(tag, p) != p

    def done(self, names=None):
        self.fail.check(self.count == len(self.inp["pair"]), f"{self.what}: {self.count} triangles, the input has {len(self.inp['pair'])} boundary/interface faces")
        self.fail.check(self.bad == 0, f"{self.what}: {self.bad} of {self.count} triangles with the wrong surface tag")
        self.fail.check(len(set(self.generated.values())) == len(self.generated), f"{self.what}: a region pair with two tags")
        if names is not None:
            for t, p in self.generated.items():
                self.fail.check(names.get(t) == pair_name(p), f"{self.what}: surface {t} named {names.get(t)!r}, not {pair_name(p)!r}")
            for (d, t), n in self.inp["names"].items():
                if d == 2 and n and t in set(self.inp["tagged"].values()):
                    self.fail.check(names.get(t) == n, f"{self.what}: surface {t} named {names.get(t)!r}, the input {n!r}")


def check_msh41(path, inp, brep, counts, fail):
    pts = gmsh_open(path)
    got = [len(gmsh.model.getEntities(d)) for d in range(4)]
    fail.check(got == counts, f"msh 4.1: Gmsh sees {got} points/curves/surfaces/volumes, the BRep has {counts}")
    vols = {t: gmsh.model.getPhysicalName(3, t) for _, t in gmsh.model.getPhysicalGroups(3)}
    want = {t: inp["names"].get((3, t), "") for t in inp["region_tags"]}
    fail.check(vols == want, f"msh 4.1: physical volumes {vols}, the input's {want}")
    names = {t: gmsh.model.getPhysicalName(2, t) for _, t in gmsh.model.getPhysicalGroups(2)}
    exp = Expect(inp, fail, "msh 4.1")
    tri_edges = set()
    for _, s in gmsh.model.getEntities(2):
        tag = physical_of(2, s)
        tris = elements(2, s, 2, 3)
        fail.check(len(tris) > 0, f"msh 4.1: surface {s} has no triangles")
        for tri in tris:
            exp.triangle(key(pts[tri]), tag)
            tri_edges.update(tuple(sorted((int(tri[i]), int(tri[(i + 1) % 3])))) for i in range(3))
        bnd = gmsh.model.getBoundary([(2, s)], combined=False, oriented=False)
        fail.check(all(d == 1 for d, _ in bnd), f"msh 4.1: surface {s} bounded by {bnd}")
    exp.done(names)
    for _, c in gmsh.model.getEntities(1):
        lines = elements(1, c, 1, 2)
        fail.check(len(lines) > 0, f"msh 4.1: curve {c} has no line elements")
        off = sum(tuple(sorted(map(int, ln))) not in tri_edges for ln in lines)
        fail.check(off == 0, f"msh 4.1: {off} line elements of curve {c} are not triangle edges")
    for _, p in gmsh.model.getEntities(0):
        fail.check(len(elements(0, p, 15, 1)) == 1, f"msh 4.1: point {p} without its point element")
    for _, v in gmsh.model.getEntities(3):
        fail.check(len(elements(3, v, 4, 4)) > 0, f"msh 4.1: volume {v} has no tets")
    gmsh.finalize()


def check_msh22(path, inp, fail):
    pts = gmsh_open(path)
    exp = Expect(inp, fail, "msh 2.2")
    for _, s in gmsh.model.getEntities(2):
        tag = physical_of(2, s)
        for tri in elements(2, s, 2, 3):
            exp.triangle(key(pts[tri]), tag)
    exp.done({t: gmsh.model.getPhysicalName(2, t) for _, t in gmsh.model.getPhysicalGroups(2)})
    gmsh.finalize()


def check_meshio(path, inp, fail, array):
    m = meshio.read(path)
    exp = Expect(inp, fail, os.path.basename(path))
    tags = set()
    for i, block in enumerate(m.cells):
        data = np.asarray(m.cell_data[array][i]).reshape(-1)
        if block.type == "triangle":
            for tri, t in zip(np.asarray(block.data), data):
                exp.triangle(key(m.points[tri]), int(t))
        elif block.type == "tetra":
            region = np.asarray(m.cell_data["region" if array == "surface_tag" else array][i]).reshape(-1)
            tags.update(int(t) for t in region)
    exp.done()
    fail.check(sorted(tags) == inp["region_tags"], f"{os.path.basename(path)}: region tags {sorted(tags)}, the input's {inp['region_tags']}")
    if array == "surface_tag":
        fail.check("face" in m.cell_data, "vtu: no cell data face")


def check_tetgen_face(prefix, inp, fail):
    with open(prefix + ".node") as f:
        n = int(f.readline().split()[0])
        pts = np.array([[float(x) for x in f.readline().split()[1:4]] for _ in range(n)])
    exp = Expect(inp, fail, "tetgen .face")
    with open(prefix + ".face") as f:
        for _ in range(int(f.readline().split()[0])):
            v = f.readline().split()
            exp.triangle(key(pts[[int(x) - 1 for x in v[1:4]]]), int(v[4]))
    exp.done()


def main():
    import argparse
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--cli", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("cases", nargs="+")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    ok = True
    for path in args.cases:
        name = case_name(path)
        prefix = os.path.join(args.out, name)
        fail = Failures()
        opts = extract_options(path)
        r = subprocess.run([args.cli, "extract", path, "--json", prefix + ".json"] + opts, capture_output=True, text=True)
        if r.returncode != 0:
            raise SystemExit(f"extract {path}: {r.stderr.strip()}")
        brep = load_brep(prefix + ".json")
        s = brep["summary"]
        counts = [s["tv"], s["te"], s["tf"], s["tr"]]
        truth = os.path.join(os.path.dirname(path), "truth.json")
        if os.path.exists(truth):
            with open(truth) as f:
                c = json.load(f)["counts"]
            fail.check([c["te"], c["tf"], c["tr"]] == counts[1:], f"BRep {counts} vs truth {c}")
        outs = {"msh41": prefix + ".msh", "msh22": prefix + ".22.msh", "mesh": prefix + ".mesh",
                "vtu": prefix + ".vtu", "node": prefix + ".node"}
        for k, out in outs.items():
            extra = ["--msh-version", "2.2"] if k == "msh22" else []
            r = subprocess.run([args.cli, "remesh", path, "-o", out] + extra + opts, capture_output=True, text=True)
            if not fail.check(r.returncode == 0, f"remesh -o {out}: {r.stderr.strip()}"):
                outs[k] = None
        inp = read_input(path)
        if outs["msh41"]:
            check_msh41(outs["msh41"], inp, brep, counts, fail)
        if outs["msh22"]:
            check_msh22(outs["msh22"], inp, fail)
        if outs["mesh"]:
            check_meshio(outs["mesh"], inp, fail, "medit:ref")
        if outs["vtu"]:
            check_meshio(outs["vtu"], inp, fail, "surface_tag")
        if outs["node"]:
            check_tetgen_face(prefix, inp, fail)
        if fail.report(name):
            print(f"ok {name}: {counts} entities, {len(inp['pair'])} triangles tagged in every format")
        ok &= not fail.items
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
