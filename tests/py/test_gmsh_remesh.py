#!/usr/bin/env python3
"""Gmsh remeshes meshbrep's MSH output: it opens the file, builds a geometry for our discrete
entities (createGeometry: they are already the topology, no classifySurfaces), meshes in 3D, and
must keep the BRep's regions: as many volumes as TRs, each filled with tets whose volume is the
TR's (within 2 %), and the physical volumes of the input tags. Gmsh 4.8 does not mesh discrete
volumes as read ("No elements in volume") until createGeometry; where that fails (a TF without a
loop cannot be parametrized) or aborts, the volumes are rebuilt as GEO volumes bounded by our TFs
and meshed on our triangulation."""
import json
import subprocess
import sys

import gmsh
import numpy as np

from meshbrep_outputs import Failures, load_brep, parse_args, prepare


def tet_volume(tag):
    types, _, nodes = gmsh.model.mesh.getElements(3, tag)
    if 4 not in list(types):
        return 0, 0.0
    conn = np.array(nodes[list(types).index(4)], dtype=np.int64).reshape(-1, 4)
    # Gmsh 4.8 may store a tet twice in a GEO volume over discrete surfaces: count each once.
    conn = np.unique(np.sort(conn, axis=1), axis=0)
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    where = np.zeros(int(tags.max()) + 1, dtype=np.int64)
    where[tags.astype(np.int64)] = np.arange(len(tags))
    p = xyz.reshape(-1, 3)[where[conn]]
    v = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0]) / 6
    return len(conn), float(np.abs(v).sum())


OFFSET = 1000000  # GEO volumes cannot take the tags of the discrete ones they replace


def shell_loops(brep):
    """Per TR (Gmsh tag r + 1): one surface loop per shell, the outer shell (largest box) first."""
    pts = np.array(brep["mesh"]["vertices"], dtype=float).reshape(-1, 3)
    tris = np.array(brep["mesh"]["triangles"], dtype=np.int64).reshape(-1, 3)
    tf = np.array(brep["mesh"]["triangle_face"], dtype=np.int64)
    loops = {}
    for r, region in enumerate(brep["regions"]):
        shells = []
        for sh in region["shells"]:
            faces = sorted({u["face"] for u in brep["shells"][sh]["uses"]})
            p = pts[tris[np.isin(tf, faces)].ravel()]
            shells.append((-float(np.prod(p.max(axis=0) - p.min(axis=0))), [f + 1 for f in faces]))
        loops[r + 1] = [faces for _, faces in sorted(shells)]
    return loops


def volumes_on_our_surfaces(brep):
    """Replaces each discrete volume t by a GEO volume OFFSET + t bounded by the same TFs, one
    surface loop per shell: Gmsh fills it with tets on our surface triangulation as it is."""
    vols = gmsh.model.getEntities(3)
    groups = [(t, gmsh.model.getEntitiesForPhysicalGroup(3, t), gmsh.model.getPhysicalName(3, t))
              for _, t in gmsh.model.getPhysicalGroups(3)]
    gmsh.model.mesh.clear(vols)  # the input's cells, if any
    for t, loops in shell_loops(brep).items():
        gmsh.model.geo.addVolume([gmsh.model.geo.addSurfaceLoop(faces) for faces in loops], OFFSET + t)
    gmsh.model.geo.synchronize()  # (brings back discrete volumes removed before it)
    for v in vols:
        gmsh.model.removeEntities([v])
    for t, ents, name in groups:
        gmsh.model.addPhysicalGroup(3, [OFFSET + int(e) for e in ents], t)
        if name:
            gmsh.model.setPhysicalName(3, t, name)


def remesh(msh, route):
    """Meshes MSH in 3D by ROUTE and returns, per volume tag, (tets, their volume), the physical
    volumes before and after. Route A: createGeometry (Gmsh reparametrizes our TFs) and a full
    remesh. Route B: tets on our surface triangulation as it is."""
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(msh)
    def groups():
        return sorted((t, sorted(int(e) % OFFSET for e in gmsh.model.getEntitiesForPhysicalGroup(3, t)))
                      for _, t in gmsh.model.getPhysicalGroups(3))
    before = groups()
    if route == "A":
        gmsh.model.mesh.createGeometry()
    else:
        volumes_on_our_surfaces(load_brep(msh[:-len(".msh")] + ".json"))
    gmsh.model.mesh.generate(3)
    vols = {t % OFFSET: tet_volume(t) for _, t in gmsh.model.getEntities(3)}
    after = groups()
    gmsh.finalize()
    return {"volumes": vols, "before": before, "after": after}


ROUTES = {"A": "reparametrized and remeshed", "B": "tets on our surfaces"}


def run_route(msh, route):
    """One route in a child process: Gmsh may abort on input it cannot parametrize."""
    r = subprocess.run([sys.executable, __file__, "--one", msh, route], capture_output=True, text=True, timeout=600)
    if r.returncode != 0 or not r.stdout.strip():
        return None, (r.stderr.strip().splitlines() or [f"exit status {r.returncode}"])[-1]
    return json.loads(r.stdout.strip().splitlines()[-1]), ""


def check(prefix, brep, fail):
    res, why = run_route(prefix + ".msh", "A")
    route = ROUTES["A"]
    if res is None:
        res, why_b = run_route(prefix + ".msh", "B")
        route = f"{ROUTES['B']} (route A failed: {why})"
        if res is None:
            fail.check(False, f"Gmsh failed: A: {why}; B: {why_b}")
            return [], route
    vols = {int(t): v for t, v in res["volumes"].items()}
    fail.check(len(vols) == brep["summary"]["tr"], f"{len(vols)} volumes after meshing, {brep['summary']['tr']} TRs")
    counts = []
    for r, region in enumerate(brep["regions"]):
        n, vol = vols.get(r + 1, (0, 0.0))
        counts.append(n)
        fail.check(n > 0, f"volume {r + 1} got no tets")
        want = region.get("volume")
        if want and want > 0:
            fail.check(abs(vol - want) <= 0.02 * want, f"volume {r + 1}: tets fill {vol:.6g}, TR {r} has {want:.6g}")
    fail.check(res["after"] == res["before"], "the physical volumes changed")
    return counts, route


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--one":
        print(json.dumps(remesh(sys.argv[2], sys.argv[3])))
        return 0
    args = parse_args(__doc__)
    ok = True
    for name, prefix in prepare(args):
        brep = load_brep(prefix + ".json")
        fail = Failures()
        counts, route = check(prefix, brep, fail)
        if fail.report(name):
            print(f"ok {name}: Gmsh meshed {len(counts)} regions into {sum(counts)} tets {counts}, {route}")
        ok &= not fail.items
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
