# Writes example.1.msh (MSH 2.2 binary) from example.1.{node,ele,face} with Debian python3-meshio
# 7.0.0: tets with the first .ele attribute and faces with their .face markers as gmsh:physical.
# Run with /usr/bin/python3 in this folder.
import meshio
import numpy as np

def rows(name):
    with open(name) as f:
        lines = [l.split("#")[0].split() for l in f]
    lines = [l for l in lines if l]
    return lines[0], np.array(lines[1:], dtype=float)

_, node = rows("example.1.node")
_, ele = rows("example.1.ele")
_, face = rows("example.1.face")
first = int(node[0, 0])
points = node[:, 1:4]
tets = ele[:, 1:5].astype(int) - first
tris = face[:, 1:4].astype(int) - first
tet_tag = ele[:, 5].astype(int)
tri_tag = face[:, 4].astype(int)
m = meshio.Mesh(points, [("triangle", tris), ("tetra", tets)],
                cell_data={"gmsh:physical": [tri_tag, tet_tag], "gmsh:geometrical": [tri_tag, tet_tag]})
meshio.gmsh.write("example.1.msh", m, fmt_version="2.2", binary=True)
