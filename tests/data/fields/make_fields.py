"""Writes two_cubes_fields.msh (MSH 4.1 binary) and two_cubes_fields.vtu (base64, no compression)
into the folder given as argument, from ../loop/two_cubes_twisted/input.msh with its fields
(T per node, eps and sig per cell), through meshio. Run with /usr/bin/python3."""
import os
import sys

import meshio

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1]
os.makedirs(out, exist_ok=True)
m = meshio.read(os.path.join(here, "..", "loop", "two_cubes_twisted", "input.msh"))
meshio.write(os.path.join(out, "two_cubes_fields.msh"), m, file_format="gmsh", binary=True)
v = meshio.Mesh(m.points, m.cells, point_data={"T": m.point_data["T"]},
                cell_data={k: m.cell_data[k] for k in ("gmsh:physical", "eps", "sig")})
meshio.write(os.path.join(out, "two_cubes_fields.vtu"), v, binary=True, compression=None)
