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
