"""What Gmsh and meshio see of the fields of FILE, as JSON: per Gmsh view its name, type, components
and entries (MSH only); meshio's error if it refuses the file, else per meshio point_data / cell_data array its components and the count of
rows that are not all NaN (cell data: over the cell blocks)."""
import json
import sys

import meshio
import numpy as np

path = sys.argv[1]
out = {"gmsh": {}, "meshio": {"point_data": {}, "cell_data": {}}}
if path.endswith(".msh"):
    import gmsh
    gmsh.initialize(["-noenv"])
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    for v in gmsh.view.getTags():
        name = gmsh.option.getString(f"View[{gmsh.view.getIndex(v)}].Name")
        kind, tags, data, _, comps = gmsh.view.getModelData(v, 0)
        out["gmsh"][name] = {"type": kind, "components": comps, "entries": len(tags)}
    gmsh.finalize()
try:
    m = meshio.read(path)
except ValueError as e:  # meshio wants MSH element data on every element
    out["meshio_error"] = str(e)
    print(json.dumps(out))
    sys.exit(0)


def rows(a):
    a = np.asarray(a, dtype=float).reshape(len(a), -1)
    return a.shape[1], int(np.sum(~np.all(np.isnan(a), axis=1)))


for name, a in m.point_data.items():
    c, n = rows(a)
    out["meshio"]["point_data"][name] = {"components": c, "count": n}
for name, blocks in m.cell_data.items():
    c, n = 0, 0
    for a in blocks:
        if len(a) == 0:
            continue
        cc, nn = rows(a)
        c, n = cc, n + nn
    out["meshio"]["cell_data"][name] = {"components": c, "count": n}
print(json.dumps(out))
