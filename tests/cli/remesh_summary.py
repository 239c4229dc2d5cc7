#!/usr/bin/env python3
"""Reads a remesh output with an independent reader and prints a JSON summary on stdout:
{"reader", "regions": {tag: {"tets", "volume", "negative"}}, "surfaces": {tag: {"triangles", "area"}}}.

.msh is opened by Gmsh's own reader (gmsh.open; physical groups of dimension 3 and 2), .vtu/.mesh
/.node/.ele by meshio (cell data `region`/`surface_tag`, Medit refs, TetGen attributes). Volumes and areas are
computed here with numpy from the coordinates, independently of meshbrep.
Usage: remesh_summary.py FILE
"""
import json
import sys

import numpy as np


def tet_volumes(pts, tets):
    a, b, c, d = (pts[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0


def tri_areas(pts, tris):
    a, b, c = (pts[tris[:, k]] for k in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def add(summary, key, tag, count_name, count, measure_name, values):
    entry = summary[key].setdefault(str(int(tag)), {count_name: 0, measure_name: 0.0})
    entry[count_name] += int(count)
    entry[measure_name] += float(np.sum(values))
    if measure_name == "volume":
        entry["negative"] = entry.get("negative", 0) + int(np.sum(values <= 0))


def summary_gmsh(path):
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    try:
        gmsh.open(path)
        node_tags, coords, _ = gmsh.model.mesh.getNodes()
        pts = np.zeros((int(node_tags.max()) + 1, 3))
        pts[node_tags.astype(int)] = coords.reshape(-1, 3)
        out = {"reader": "gmsh", "regions": {}, "surfaces": {}}
        for dim, key, etype, nn, cname, mname, fn in ((3, "regions", 4, 4, "tets", "volume", tet_volumes),
                                                       (2, "surfaces", 2, 3, "triangles", "area", tri_areas)):
            for _, tag in gmsh.model.getPhysicalGroups(dim):
                for ent in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
                    types, _, nodes = gmsh.model.mesh.getElements(dim, ent)
                    for t, n in zip(types, nodes):
                        if t != etype:
                            continue
                        conn = n.astype(int).reshape(-1, nn)
                        add(out, key, tag, cname, len(conn), mname, fn(pts, conn))
        return out
    finally:
        gmsh.finalize()


def summary_meshio(path):
    import meshio
    m = meshio.read(path)
    pts = np.asarray(m.points, dtype=float)
    out = {"reader": "meshio", "regions": {}, "surfaces": {}}
    names = list(m.cell_data.keys())
    for i, block in enumerate(m.cells):
        data = None
        if block.type == "tetra":
            for n in ("region", "medit:ref", "tetgen:ref"):
                if n in m.cell_data:
                    data = m.cell_data[n][i]
                    break
            key, cname, mname, fn = "regions", "tets", "volume", tet_volumes
        elif block.type == "triangle":
            for n in ("surface_tag", "medit:ref", "tetgen:ref"):
                if n in m.cell_data:
                    data = m.cell_data[n][i]
                    break
            key, cname, mname, fn = "surfaces", "triangles", "area", tri_areas
        else:
            continue
        if data is None:
            raise SystemExit(f"{path}: no tag array among {names}")
        data = np.asarray(data).astype(float).reshape(-1)
        values = fn(pts, np.asarray(block.data))
        for tag in np.unique(data):
            sel = data == tag
            add(out, key, tag, cname, int(sel.sum()), mname, values[sel])
    return out


def summary(path):
    return summary_gmsh(path) if path.endswith(".msh") else summary_meshio(path)


if __name__ == "__main__":
    print(json.dumps(summary(sys.argv[1])))
