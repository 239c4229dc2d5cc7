# Generates the malformed volume-mesh fixtures of this folder (one per defect class per format
# family). Hand-made on purpose; run with any python3: python3 make_bad.py
import struct

def w(name, text):
    with open(name, "w" if isinstance(text, str) else "wb") as f:
        f.write(text)

HDR22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
NODES = "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n"
ELEMS = "$Elements\n1\n1 4 2 1 1 1 2 3 4\n$EndElements\n"

# --- MSH ---
w("msh_empty.msh", "")
w("msh_truncated.msh", HDR22 + NODES + "$Elements\n2\n1 4 2 1 1 1 2 3 4\n2 4 2 1 1 1 2")  # line 14
w("msh_garbage.msh", bytes(range(256)) * 4)
w("msh_huge_count.msh", HDR22 + "$Nodes\n4000000000\n1 0 0 0\n$EndNodes\n")     # line 5
w("msh_undefined_node.msh", HDR22 + NODES + "$Elements\n1\n1 4 2 1 1 1 2 3 9\n$EndElements\n")  # line 13
w("msh_node_zero.msh", HDR22 + NODES + "$Elements\n1\n1 4 2 1 1 0 2 3 4\n$EndElements\n")      # line 13
w("msh_nan.msh", HDR22 + "$Nodes\n4\n1 0 0 0\n2 nan 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n" + ELEMS)  # line 7
w("msh_inf.msh", HDR22 + "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 inf 0\n4 0 0 1\n$EndNodes\n" + ELEMS)  # line 8
w("msh_1e400.msh", HDR22 + "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1e400\n$EndNodes\n" + ELEMS)  # line 9
w("msh_token.msh", HDR22 + NODES + "$Elements\n1\n1 4 2 1 1 1 2 three 4\n$EndElements\n")  # line 13
w("msh_version3.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n")                 # line 2
w("msh_version1.msh", "$NOD\n1\n1 0 0 0\n$ENDNOD\n")                             # line 1
w("msh_dup_node.msh", HDR22 + "$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n")        # line 4 ($Nodes)
w("msh_no_end.msh", HDR22 + "$Nodes\n1\n1 0 0 0\n$Elements\n0\n$EndElements\n")  # line 7
# binary 2.2 truncated inside the nodes
b = b"$MeshFormat\n2.2 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n$Nodes\n4\n"
b += struct.pack("<iddd", 1, 0, 0, 0) + struct.pack("<iddd", 2, 1, 0, 0)[:10]
w("msh_bin_truncated.msh", b)                                                    # line 5 ($Nodes)
# binary 4.1: numEntityBlocks far beyond the file
b = b"$MeshFormat\n4.1 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n$Nodes\n"
b += struct.pack("<QQQQ", 2**40, 4000000000, 1, 4000000000) + b"\n$EndNodes\n"
w("msh_bin_huge_blocks.msh", b)                                                  # line 5
# binary 2.2 with a NaN coordinate (big endian, to cover the endianness check too)
b = b"$MeshFormat\n2.2 1 8\n" + struct.pack(">i", 1) + b"\n$EndMeshFormat\n$Nodes\n1\n"
b += struct.pack(">iddd", 1, 0, float("nan"), 0) + b"\n$EndNodes\n"
w("msh_bin_nan.msh", b)                                                          # line 5
# $NodeData / $ElementData ("T": one value per node)
def nodedata(entries, count="4", name='"T"', components="1"):
    return "$NodeData\n1\n" + name + "\n1\n0.0\n3\n0\n" + components + "\n" + count + "\n" + entries
MSH = HDR22 + NODES + ELEMS                                                      # lines 1-14
w("msh_data_truncated.msh", MSH + nodedata("1 300\n2 301"))                       # line 25
w("msh_data_unknown_node.msh", MSH + nodedata("1 300\n9 301\n3 302\n4 303\n$EndNodeData\n"))  # line 25
w("msh_data_nan_count.msh", MSH + nodedata("1 300\n$EndNodeData\n", count="nan"))  # line 23
w("msh_data_huge_count.msh", MSH + nodedata("1 300\n$EndNodeData\n", count="4000000000"))  # line 23
w("msh_data_components.msh", MSH + nodedata("1 300\n$EndNodeData\n", count="1") +
  nodedata("1 1 2 3\n$EndNodeData\n", count="1", components="3"))              # line 34
w("msh_data_unknown_element.msh", MSH + "$ElementData\n1\n\"e\"\n0\n3\n0\n1\n1\n7 0.5\n$EndElementData\n")  # line 23
# binary 2.2: $NodeData announcing 4 entries, holding 1
b = b"$MeshFormat\n2.2 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n$Nodes\n4\n"
for i, x in enumerate([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]):
    b += struct.pack("<iddd", i + 1, *x)
b += b"\n$EndNodes\n$Elements\n1\n" + struct.pack("<10i", 4, 1, 2, 1, 1, 1, 1, 2, 3, 4) + b"\n$EndElements\n"
b += b'$NodeData\n1\n"T"\n1\n0.0\n3\n0\n1\n4\n' + struct.pack("<id", 1, 300.0) + b"\n$EndNodeData\n"
w("msh_data_bin_truncated.msh", b)                                               # line 13 ($NodeData)

# --- Medit ---
MH = "MeshVersionFormatted 2\nDimension 3\n"
MV = "Vertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
w("medit_empty.mesh", "")
w("medit_truncated.mesh", MH + MV + "Tetrahedra\n2\n1 2 3 4 1\n1 2 3")               # line 10
w("medit_index_zero.mesh", MH + MV + "Tetrahedra\n1\n0 2 3 4 1\nEnd\n")              # line 9
w("medit_index_range.mesh", MH + MV + "Triangles\n1\n1 2 5 3\nEnd\n")               # line 9
w("medit_huge_count.mesh", MH + "Vertices\n4000000000\n0 0 0 1\nEnd\n")            # line 4
w("medit_nan.mesh", MH + "Vertices\n4\n0 0 0 1\n1 NaN 0 1\n0 1 0 1\n0 0 1 1\nEnd\n")  # line 6
w("medit_token.mesh", MH + MV + "Tetrahedra\n1\n1 2 x 4 1\nEnd\n")                   # line 9
w("medit_unknown_keyword.mesh", MH + MV + "FancyStuff\n2\n1 2\n3 4\nEnd\n")        # line 8
w("medit_version.mesh", "MeshVersionFormatted 9\nDimension 3\n")                  # line 1
w("medit_garbage.mesh", bytes(range(1, 256)) * 3)
w("medit_overlong_block.mesh", MH + MV + "Tetrahedra\n1\n1 2 3 4 1\n1 2 3 4 1\nEnd\n")  # line 10

# --- MFEM ---
FH = "MFEM mesh v1.0\n\ndimension\n3\n\n"
FV = "vertices\n4\n3\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
w("mfem_version.mesh", "MFEM mesh v1.3\n\ndimension\n3\n")                         # line 1
w("mfem_nc.mesh", "MFEM NC mesh v1.0\n\ndimension\n3\n")                           # line 1
w("mfem_index_range.mesh", FH + "elements\n1\n1 4 0 1 2 4\n\n" + FV)               # line 8
w("mfem_huge_count.mesh", FH + "elements\n4000000000\n1 4 0 1 2 3\n")              # line 7
w("mfem_truncated.mesh", FH + "elements\n1\n1 4 0 1 2 3\n\nvertices\n4\n3\n0 0 0\n1 0")  # line 13
w("mfem_geometry.mesh", FH + "elements\n1\n1 9 0 1 2 3\n\n" + FV)                 # line 8
w("mfem_curved.mesh", FH + "elements\n1\n1 4 0 1 2 3\n\nvertices\n4\n\nnodes\nFiniteElementSpace\n")  # line 11
w("mfem_inf.mesh", FH + "elements\n1\n1 4 0 1 2 3\n\nvertices\n4\n3\n0 0 0\n1 0 0\n0 -inf 0\n0 0 1\n")  # line 15

# --- VTK legacy ---
VH = "# vtk DataFile Version 3.0\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n"
VP = "POINTS 4 double\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
w("vtk_empty.vtk", "")
w("vtk_garbage.vtk", b"# vtk DataFile Version 3.0\n" + bytes(range(256)) * 2)
w("vtk_truncated.vtk", VH + VP + "CELLS 1 5\n4 0 1")                                   # line 11
w("vtk_huge_count.vtk", VH + "POINTS 4000000000 double\n0 0 0\n")                     # line 5
w("vtk_index_range.vtk", VH + VP + "CELLS 1 5\n4 0 1 2 7\nCELL_TYPES 1\n10\n")        # line 10
w("vtk_nan.vtk", VH + "POINTS 4 double\n0 0 0\n1 nan 0\n0 1 0\n0 0 1\n")              # line 7
w("vtk_1e400.vtk", VH + "POINTS 4 double\n0 0 0\n1 0 0\n0 1e400 0\n0 0 1\n")          # line 8
w("vtk_token.vtk", VH + VP + "CELLS 1 5\n4 0 1 two 3\n")                              # line 11
w("vtk_version.vtk", "# vtk DataFile Version 9.9\ntitle\nASCII\n")                    # line 1
w("vtk_structured.vtk", "# vtk DataFile Version 3.0\ntitle\nASCII\nDATASET STRUCTURED_POINTS\n")  # line 4
w("vtk_type_count.vtk", VH + VP + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n12\n")         # line 10: hex with 4 nodes
w("vtk_bin_truncated.vtk", b"# vtk DataFile Version 3.0\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
  + struct.pack(">3d", 0, 0, 0))                                                       # line 5
w("vtk_cells_size.vtk", VH + VP + "CELLS 1 4000000000\n4 0 1 2 3\n")                  # line 10

# --- VTU ---
XH = '<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">\n<UnstructuredGrid>\n'
def vtu(points, conn, offsets, types, fmt="ascii", extra="", npts=4, ncells=1):
    return (XH + '<Piece NumberOfPoints="%d" NumberOfCells="%d">\n<Points>\n'
            '<DataArray type="Float64" NumberOfComponents="3" format="%s">\n%s\n</DataArray>\n</Points>\n<Cells>\n'
            '<DataArray type="Int64" Name="connectivity" format="ascii">\n%s\n</DataArray>\n'
            '<DataArray type="Int64" Name="offsets" format="ascii">\n%s\n</DataArray>\n'
            '<DataArray type="UInt8" Name="types" format="ascii">\n%s\n</DataArray>\n</Cells>\n%s'
            '</Piece>\n</UnstructuredGrid>\n</VTKFile>\n' % (npts, ncells, fmt, points, conn, offsets, types, extra))
P = "0 0 0 1 0 0 0 1 0 0 0 1"
w("vtu_empty.vtu", "")
w("vtu_garbage.vtu", b"<VTKFile UnstructuredGrid " + bytes(range(256)) * 2)
w("vtu_truncated.vtu", vtu(P, "0 1 2 3", "4", "10")[:400])
w("vtu_index_range.vtu", vtu(P, "0 1 2 9", "4", "10"))                    # line 11 (connectivity)
w("vtu_nan.vtu", vtu("0 0 0 1 0 0 0 NaN 0 0 0 1", "0 1 2 3", "4", "10"))  # line 8
w("vtu_token.vtu", vtu(P, "0 1 x 3", "4", "10"))                          # line 12
w("vtu_count.vtu", vtu(P, "0 1 2 3", "4", "10", npts=4000000000))         # line 7: points mismatch
w("vtu_base64.vtu", vtu("AAAA*AAA", "0 1 2 3", "4", "10", fmt="binary"))  # line 7
w("vtu_header.vtu", vtu("/////wAAAAA=", "0 1 2 3", "4", "10", fmt="binary"))  # line 7: header 4294967295 bytes
w("vtu_compressor.vtu", vtu(P, "0 1 2 3", "4", "10").replace('byte_order="LittleEndian"',
  'byte_order="LittleEndian" compressor="vtkLZ4DataCompressor"'))         # line 2
w("vtu_type.vtu", vtu(P, "0 1 2 3", "4", "10").replace('"Float64"', '"Float128"'))  # line 7

# --- TetGen ---
w("tg_empty.node", "")
w("tg_range.node", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n")
w("tg_range.ele", "1 4 0\n1 1 2 3 5\n")                                  # line 2: index 5
w("tg_zero.node", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n")
w("tg_zero.ele", "1 4 0\n1 0 1 2 3\n")                                   # line 2: index 0 in 1-based
w("tg_huge.node", "4000000000 3 0 0\n1 0 0 0\n")                        # line 1
w("tg_nan.node", "2 3 0 0\n1 0 0 0\n2 inf 0 0\n")                        # line 3
w("tg_token.node", "2 3 0 0\n1 0 0 0\n2 1 zero 0\n")                     # line 3
w("tg_orphan.ele", "1 4 0\n1 1 2 3 4\n")                                 # no tg_orphan.node
w("tg_npt.node", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n")
w("tg_npt.ele", "1 7 0\n1 1 2 3 4 1 1 1\n")                              # line 1
w("tg_face.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n")
w("tg_face.face", "1 1\n0 0 1 4 7\n")                                    # line 2: index 4 in 0-based

# --- Abaqus ---
AN = "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n4, 0, 0, 1\n"
w("abq_empty.inp", "")
w("abq_undefined_node.inp", AN + "*ELEMENT, TYPE=C3D4, ELSET=A\n1, 1, 2, 3, 9\n")   # line 7
w("abq_nan.inp", "*NODE\n1, 0, 0, 0\n2, nan, 0, 0\n")                             # line 3
w("abq_1e400.inp", "*NODE\n1, 0, 0, 0\n2, 1e400, 0, 0\n")                         # line 3
w("abq_token.inp", AN + "*ELEMENT, TYPE=C3D4\n1, 1, 2, x, 4\n")                   # line 7
w("abq_no_type.inp", AN + "*ELEMENT, ELSET=A\n1, 1, 2, 3, 4\n")                   # line 6
w("abq_node_count.inp", AN + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4\n")              # line 7
w("abq_unknown_set.inp", AN + "*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 4\n*ELSET, ELSET=B\nNOSUCH\n")  # line 9
w("abq_include.inp", AN + "*INCLUDE, INPUT=other.inp\n")                          # line 6
w("abq_garbage.inp", bytes(range(1, 256)) * 3)
w("abq_continued.inp", AN + "*ELEMENT, TYPE=C3D4\n1, 1, 2,\n")                    # line 7
