#!/usr/bin/env python3
"""Gmsh remeshes meshbrep's MSH output: it opens the file, builds a geometry for our discrete
entities (createGeometry: they are already the topology, no classifySurfaces), meshes in 3D, and
must keep the BRep's regions: as many volumes as TRs, each filled with tets whose volume is the
TR's (within 2 %), and the physical volumes of the input tags."""
import sys

import gmsh
import numpy as np

from meshbrep_outputs import Failures, load_brep, parse_args, prepare


def tet_volume(tag):
    types, _, nodes = gmsh.model.mesh.getElements(3, tag)
    if 4 not in list(types):
        return 0, 0.0
    conn = np.array(nodes[list(types).index(4)], dtype=np.int64).reshape(-1, 4)
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    where = np.zeros(int(tags.max()) + 1, dtype=np.int64)
    where[tags.astype(np.int64)] = np.arange(len(tags))
    p = xyz.reshape(-1, 3)[where[conn]]
    v = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0]) / 6
    return len(conn), float(np.abs(v).sum())


def remesh(msh, brep, fail):
    gmsh.clear()
    gmsh.open(msh)
    groups_before = sorted(gmsh.model.getPhysicalGroups(3))
    gmsh.model.mesh.createGeometry()
    gmsh.model.mesh.generate(3)
    vols = gmsh.model.getEntities(3)
    fail.check(len(vols) == brep["summary"]["tr"], f"{len(vols)} volumes after meshing, {brep['summary']['tr']} TRs")
    counts = []
    for r, region in enumerate(brep["regions"]):
        n, vol = tet_volume(r + 1)
        counts.append(n)
        fail.check(n > 0, f"volume {r + 1} got no tets")
        want = region.get("volume")
        if want and want > 0:
            fail.check(abs(vol - want) <= 0.02 * want, f"volume {r + 1}: tets fill {vol:.6g}, TR {r} has {want:.6g}")
    fail.check(sorted(gmsh.model.getPhysicalGroups(3)) == groups_before, "the physical volumes changed")
    return counts


def main():
    args = parse_args(__doc__)
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    ok = True
    for name, prefix in prepare(args):
        brep = load_brep(prefix + ".json")
        fail = Failures()
        try:
            counts = remesh(prefix + ".msh", brep, fail)
        except Exception as e:  # Gmsh reports meshing failures as exceptions
            fail.check(False, f"Gmsh failed: {e}")
            counts = []
        if fail.report(name):
            print(f"ok {name}: Gmsh meshed {len(counts)} regions into {sum(counts)} tets ({counts})")
        ok &= not fail.items
    gmsh.finalize()
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
