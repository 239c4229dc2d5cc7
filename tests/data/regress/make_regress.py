#!/usr/bin/env python3
"""Writes the hand-made nasty inputs of tests/data/regress/ (see SOURCES.md). Run from anywhere."""
import base64
import os
import struct
import zlib

here = os.path.dirname(os.path.abspath(__file__))


def put(harness, name, data):
    os.makedirs(os.path.join(here, harness), exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(here, harness, name), "wb") as f:
        f.write(data)


# STL
put("stl", "hand_binary_count_max.stl", b"\0" * 80 + struct.pack("<I", 0xFFFFFFFF) + b"\0" * 50)
put("stl", "hand_ascii_four_vertices.stl",
    "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n"
    "endloop\nendfacet\nendsolid a\n")
put("stl", "hand_ascii_no_endloop.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n")
put("stl", "hand_ascii_1e309.stl",
    "solid a\nfacet normal 0 0 1\nouter loop\nvertex 1e309 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
    "endsolid a\n")
# OBJ
put("obj", "hand_face_two_corners.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n")
put("obj", "hand_vertex_two_coords.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
# -INT64_MIN overflowed the relative-index check and left node 3 of 3 points (fixed in obj.cpp)
put("obj", "hand_index_int64_min.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9223372036854775808\n")
put("obj", "hand_slashes_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf // / ///\n")
put("obj", "hand_empty_f.obj", "v 0 0 0\nf\n")
# OFF
put("off", "hand_header_one_line.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
put("off", "hand_face_count_2pow31.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2147483648 0 1 2\n")
put("off", "hand_negative_counts.off", "OFF\n-3 -1 0\n")
put("off", "hand_no_counts.off", "OFF\n")
# PLY
put("ply", "hand_element_without_properties.ply",
    "ply\nformat binary_little_endian 1.0\nelement nothing 1099511627776\nelement vertex 0\n"
    "property float x\nproperty float y\nproperty float z\nend_header\n")
put("ply", "hand_list_truncated.ply",
    b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\xff\0\0\0\0")
put("ply", "hand_list_count_type_double.ply",
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list double int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3.5 0 1 2\n")
put("ply", "hand_no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n")
# MSH
put("msh", "hand_41_entity_blocks_huge.msh",
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n18446744073709551615 4 1 4\n$EndNodes\n")
put("msh", "hand_41_binary_truncated_header.msh", b"$MeshFormat\n4.1 1 8\n\x01\x00")
put("msh", "hand_22_element_type_999.msh",
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 999 2 1 1 1\n$EndElements\n")
put("msh", "hand_22_tags_huge.msh",
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n"
    "$Elements\n1\n1 4 4294967295 1 1 2 3 4\n$EndElements\n")
put("msh", "hand_physical_names_huge.msh",
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n999999999999\n3 1 \"a\"\n$EndPhysicalNames\n")
# Medit
put("medit", "hand_negative_count.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n-1\n")
put("medit", "hand_dimension_2.mesh", "MeshVersionFormatted 2\nDimension 2\nVertices\n3\n0 0 0\n1 0 0\n0 1 0\nEnd\n")
put("medit", "hand_missing_ref.mesh",
    "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n1\n1 2 3 4\nEnd\n")
put("medit", "hand_no_count.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n")
# Medit binary: a word 1, the version, then per keyword its code, the next keyword's position, data
put("meshb", "hand_header_cut.meshb", struct.pack("<i", 1))
put("meshb", "hand_version_9.meshb", struct.pack("<ii", 1, 9))
put("meshb", "hand_vertices_huge.meshb", struct.pack("<iiiii", 1, 2, 4, 0, 2000000000))
put("meshb", "hand_next_backwards.meshb", struct.pack("<iiiii", 1, 2, 3, 4, 3) + struct.pack("<iii", 54, 0, 0))
put("meshb", "hand_big_endian_index.meshb",
    struct.pack(">iiii", 1, 1, 4, 32) + struct.pack(">ifffi", 1, 0, 0, 0, 0) +
    struct.pack(">iiiiiiiii", 8, 60, 1, 1, 1, 1, 7, 0, 54)[:28])
# MFEM
put("mfem", "hand_vertex_dim_2.mesh",
    "MFEM mesh v1.0\ndimension\n3\nelements\n1\n1 4 0 1 2 3\nboundary\n0\nvertices\n4\n2\n0 0\n1 0\n0 1\n1 1\n")
put("mfem", "hand_elements_huge.mesh", "MFEM mesh v1.0\ndimension\n3\nelements\n4294967296\n1 4 0 1 2 3\n")
put("mfem", "hand_no_vertices.mesh", "MFEM mesh v1.0\ndimension\n3\nelements\n1\n1 4 0 1 2 3\nboundary\n0\n")
put("mfem", "hand_geometry_negative.mesh",
    "MFEM mesh v1.0\ndimension\n3\nelements\n1\n1 -4 0 1 2 3\nboundary\n0\nvertices\n4\n3\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n")
# VTK legacy
vtk_head = "# vtk DataFile Version 3.0\nx\n"
put("vtk", "hand_binary_cells_truncated.vtk",
    vtk_head + "BINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n" + "\0" * 48 + "\nCELLS 1 5\n\0\0\0\4")
put("vtk", "hand_cell_data_huge_lookup.vtk",
    vtk_head + "ASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\n"
    "CELL_TYPES 1\n10\nCELL_DATA 1\nSCALARS region int 1\nLOOKUP_TABLE default\n")
put("vtk", "hand_field_arrays_huge.vtk",
    vtk_head + "ASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\n"
    "CELL_TYPES 1\n10\nCELL_DATA 1\nFIELD f 2147483647\nregion 1 1 int\n1\n")
put("vtk", "hand_cell_size_zero.vtk",
    vtk_head + "ASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 2 2\n0\n0\n"
    "CELL_TYPES 2\n10\n10\n")
# VTU
vtu_pts = ('<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64"%s>\n'
           '<UnstructuredGrid><Piece NumberOfPoints="4" NumberOfCells="1">\n')
put("vtu", "hand_cells_negative.vtu",
    '<VTKFile type="UnstructuredGrid" version="1.0"><UnstructuredGrid><Piece NumberOfPoints="4" NumberOfCells="-1">'
    '</Piece></UnstructuredGrid></VTKFile>\n')
put("vtu", "hand_base64_block_huge.vtu",
    vtu_pts % ' compressor="vtkZLibDataCompressor"' +
    '<Points><DataArray type="Float32" NumberOfComponents="3" format="binary">'
    'AQAAAAAAAAAAAAAAAAEAAAAAAAAAAAAAAAAAAA==</DataArray></Points>\n</Piece></UnstructuredGrid></VTKFile>\n')
put("vtu", "hand_appended_offset_past_end.vtu",
    vtu_pts % '' +
    '<Points><DataArray type="Float32" NumberOfComponents="3" format="appended" offset="99999999"/></Points>\n'
    '</Piece></UnstructuredGrid>\n<AppendedData encoding="raw">_\x10\0\0\0\0\0\0\0</AppendedData></VTKFile>\n')
put("vtu", "hand_unclosed_tag.vtu", '<VTKFile type="UnstructuredGrid"><UnstructuredGrid><Piece NumberOfPoints="4"')
# UInt64 zlib header: 2 blocks of 4096, last = 2^64 - 4000, so (2-1)*4096 + last wrapped to 96 bytes
# and the reader inflated 4096 bytes into a 96-byte buffer (heap overflow inside zlib: not seen by
# ASan, "free(): invalid pointer" in the plain build). Fixed: last <= block size, bounded packed sum.
z0, z1 = zlib.compress(bytes(4096)), zlib.compress(bytes(16))
put("vtu", "hand_zlib_uint64_sizes_wrap.vtu",
    '<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64" '
    'compressor="vtkZLibDataCompressor">\n<UnstructuredGrid>\n<Piece NumberOfPoints="4" NumberOfCells="1">\n'
    '<Points><DataArray type="Float64" Name="Points" NumberOfComponents="3" format="binary">\n' +
    base64.b64encode(struct.pack("<5Q", 2, 4096, 2**64 - 4000, len(z0), len(z1))).decode() +
    base64.b64encode(z0 + z1).decode() + '\n</DataArray></Points>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n')
# Abaqus
put("abaqus", "hand_generate_huge_range.inp",
    "*NODE\n1,0,0,0\n2,1,0,0\n3,0,1,0\n4,0,0,1\n*ELEMENT, TYPE=C3D4, ELSET=A\n1,1,2,3,4\n"
    "*ELSET, ELSET=B, GENERATE\n1, 9223372036854775807, 1\n")
put("abaqus", "hand_element_continued_eof.inp",
    "*NODE\n1,0,0,0\n2,1,0,0\n3,0,1,0\n4,0,0,1\n*ELEMENT, TYPE=C3D10\n1,1,2,3,4,\n")
put("abaqus", "hand_type_digits_overflow.inp",
    "*NODE\n1,0,0,0\n*ELEMENT, TYPE=C3D99999999999\n1,1\n")
put("abaqus", "hand_star_only.inp", "*\n*\n**\n*NODE\n")
# TetGen (X.node, then "#@ele" X.ele and "#@face" X.face: see fuzz/harness.hpp)
put("tetgen", "hand_ele_10_nodes_short.node",
    "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n#@ele\n1 10 0\n1 1 2 3 4\n")
put("tetgen", "hand_face_marker_huge.node",
    "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n#@face\n1 1\n1 1 2 3 99999999999999999999\n")
put("tetgen", "hand_dim_2.node", "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n#@ele\n1 4 0\n0 0 1 2 2\n")
put("tetgen", "hand_attribute_huge.node",
    "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n#@ele\n1 4 1\n0 0 1 2 3 1e300\n")
# extract (small surfaces)
put("extract", "hand_all_points_equal.off", "OFF\n4 2 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n3 0 1 2\n3 1 2 3\n")
put("extract", "hand_bowtie_polygon.obj", "v 0 0 0\nv 1 1 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n")
put("extract", "hand_collinear_polygon.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 1 1 0\nf 1 2 3 4 5\n")
put("extract", "hand_huge_tiny_coords.off",
    "OFF\n4 4 0\n1e300 0 0\n0 1e-300 0\n0 0 1e300\n-1e300 -1e-300 -1e300\n3 0 1 2\n3 0 3 1\n3 1 3 2\n3 2 3 0\n")
put("extract", "hand_three_sheets_on_edge.off",
    "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 1 4\n")
put("extract", "hand_same_triangle_both_ways.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n")
