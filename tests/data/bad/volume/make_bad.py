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
