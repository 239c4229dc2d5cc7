# Writes VTK legacy / VTU copies of two small Gmsh meshes of this folder with Debian python3-meshio
# 7.0.0 (plus one hand-built appended-raw VTU) for the cross-format tests. Run with /usr/bin/python3.
#   pripyrtet_51.vtk      VTK 5.1 ASCII (OFFSETS/CONNECTIVITY), points/lines/tris/quads/tets/wedges/pyramids
#   pripyrtet_42b.vtk     VTK 4.2 BINARY (big endian)
#   pripyrtet.vtu         VTU ascii
#   two_boxes_b64.vtu     VTU inline base64, no compression, UInt64 headers
#   two_boxes_zlib.vtu    VTU inline base64, zlib blocks, UInt32 headers
#   two_boxes_raw.vtu     VTU appended raw (hand-built), tets only, cell array "region"
import struct
import meshio
import numpy as np

m = meshio.read("pripyrtet.msh")
m = meshio.Mesh(m.points, m.cells, cell_data={k: m.cell_data[k] for k in m.cell_data if k.startswith("gmsh:")})
meshio.write("pripyrtet_51.vtk", m, binary=False)
meshio.vtk.write("pripyrtet_42b.vtk", m, binary=True, fmt_version="4.2")
meshio.write("pripyrtet.vtu", m, binary=False)

b = meshio.read("two_boxes_41b.msh")
b = meshio.Mesh(b.points, [c for c in b.cells if c.type in ("tetra", "triangle")],
                cell_data={"gmsh:physical": [d for c, d in zip(b.cells, b.cell_data["gmsh:physical"])
                                             if c.type in ("tetra", "triangle")]})
meshio.vtu.write("two_boxes_b64.vtu", b, binary=True, compression=None, header_type="UInt64")
meshio.vtu.write("two_boxes_zlib.vtu", b, binary=True, compression="zlib")

tets = np.concatenate([c.data for c in b.cells if c.type == "tetra"]).astype("<i8")
tags = np.concatenate([d for c, d in zip(b.cells, b.cell_data["gmsh:physical"]) if c.type == "tetra"]).astype("<i4")
arrays = [("Points", "Float64", 3, b.points.astype("<f8").tobytes(), "Points"),
          ("connectivity", "Int64", 1, tets.tobytes(), "Cells"),
          ("offsets", "Int64", 1, (4 * np.arange(1, len(tets) + 1)).astype("<i8").tobytes(), "Cells"),
          ("types", "UInt8", 1, np.full(len(tets), 10, dtype="u1").tobytes(), "Cells"),
          ("region", "Int32", 1, tags.tobytes(), "CellData")]
xml, blob, off = [], b"", 0
for name, typ, nc, data, sec in arrays:
    xml.append((sec, '<DataArray type="%s" Name="%s" NumberOfComponents="%d" format="appended" offset="%d"/>'
                % (typ, name, nc, off)))
    chunk = struct.pack("<I", len(data)) + data
    blob += chunk
    off += len(chunk)
with open("two_boxes_raw.vtu", "wb") as f:
    f.write(b'<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" '
            b'header_type="UInt32">\n<UnstructuredGrid>\n<Piece NumberOfPoints="%d" NumberOfCells="%d">\n'
            % (len(b.points), len(tets)))
    for sec in ("Points", "Cells", "CellData"):
        f.write(("<%s>\n" % sec).encode())
        for s, x in xml:
            if s == sec:
                f.write((x + "\n").encode())
        f.write(("</%s>\n" % sec).encode())
    f.write(b'</Piece>\n</UnstructuredGrid>\n<AppendedData encoding="raw">\n_')
    f.write(blob)
    f.write(b"\n</AppendedData>\n</VTKFile>\n")
