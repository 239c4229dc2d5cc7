#!/usr/bin/env python3
"""Writes the malformed surface files of this folder: one per defect class (issue 2, "Bad input").
Run from this folder; the files are committed, this script documents how each was made."""
import random
import struct

def w(name, data):
    with open(name, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())

tri = " facet normal 0 0 1\n  outer loop\n   vertex {}\n   vertex {}\n   vertex {}\n  endloop\n endfacet\n"
def stl_bin(count, ntris):
    body = b"".join(struct.pack("<12fH", *([0.0] * 3 + [0, 0, 0, 1, 0, 0, 0, 1, 0]), 0) for _ in range(ntris))
    return b"solid but binary".ljust(80, b" ") + struct.pack("<I", count) + body

for ext in ("stl", "obj", "off", "ply"):
    w("empty." + ext, b"")
w("truncated_binary.stl", stl_bin(10, 3))                      # declares 10, holds 3
w("count_wraps_32bit.stl", stl_bin(85899346, 0) + b"\0" * 4)   # 50 * 85899346 = 2^32 + 4
random.seed(7)
garbage = bytes(random.randrange(256) for _ in range(1000))
for ext in ("stl", "obj", "off", "ply"):
    w("garbage." + ext, garbage)
w("nan.stl", "solid s\n" + tri.format("0 0 0", "nan 0 0", "0 1 0") + "endsolid s\n")
w("truncated_ascii.stl", "solid s\n" + tri.format("0 0 0", "1 0 0", "0 1 0")[:60])
obj_head = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
w("index_zero.obj", obj_head + "f 0 1 2\n")
w("relative_out_of_range.obj", obj_head + "f -1 -2 -5\n")
w("index_out_of_range.obj", obj_head + "f 1 2 9\n")
w("inf.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n")
w("non_numeric.obj", "v 0 0 0\nv 1 O 0\nv 0 1 0\nf 1 2 3\n")
w("huge_counts.off", "OFF\n4000000000 1 0\n0 0 0\n")
w("index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
w("out_of_range_literal.off", "OFF\n3 1 0\n0 0 0\n1e400 0 0\n0 1 0\n3 0 1 2\n")
w("non_numeric.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n")
w("truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
ply_ascii = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n" \
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
w("index_out_of_range.ply", ply_ascii + "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n")
w("nan.ply", ply_ascii + "0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n")
w("unsupported_version.ply", ply_ascii.replace("ascii 1.0", "ascii 2.0") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
w("unsupported_format.ply", ply_ascii.replace("ascii 1.0", "binary_middle_endian 1.0"))
w("huge_counts.ply", ply_ascii.replace("vertex 3", "vertex 4000000000") + "0 0 0\n")
ply_bin = ply_ascii.replace("ascii", "binary_little_endian").replace("uchar int", "uint int").encode()
verts = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
w("list_count_2pow32.ply", ply_bin + verts + struct.pack("<I", 0xFFFFFFFF) + struct.pack("<3i", 0, 1, 2))
w("truncated_binary.ply", ply_bin + verts[:20])
