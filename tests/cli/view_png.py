#!/usr/bin/env python3
"""`meshbrep extract --png F [--view DIR]` end to end, read back by a PNG reader written here
(zlib + the filters None/Sub/Up/Average/Paeth, every chunk's CRC checked):
- examples/three_blocks.msh: 800x600 RGB, the same bytes with --threads 1 and 2, a white
  background at the corners, dark TE pixels, and many more shaded colours than grey ones;
- each view gives a picture; looking from x and from -x differ;
- a PNG into a folder that does not exist: status 1, one error line, nothing left (no .part);
- an unknown --view: status 2, nothing written.

Usage: view_png.py MESHBREP_CLI EXAMPLES_DIR WORK_DIR
"""
import os
import struct
import sys
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402

CLI, EXAMPLES, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
checks = Checks(verbose=True)
blocks = os.path.join(EXAMPLES, "three_blocks.msh")


def read_png(path):
    """(width, height, rows of bytes RGB)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "PNG signature"
    at, idat, width, height = 8, b"", 0, 0
    while at < len(data):
        size, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + size]
        crc, = struct.unpack(">I", data[at + 8 + size:at + 12 + size])
        assert crc == zlib.crc32(kind + body), f"CRC of {kind}"
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert (depth, colour) == (8, 2), "8-bit RGB"
        elif kind == b"IDAT":
            idat += body
        at += 12 + size
    raw = zlib.decompress(idat)
    stride, rows, prev = width * 3, [], bytearray(width * 3)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 3] if i >= 3 else 0
            b, c = prev[i], prev[i - 3] if i >= 3 else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pr = min((abs(p - a), a), (abs(p - b), b), (abs(p - c), c), key=lambda t: t[0])[1]
                line[i] = (line[i] + pr) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, rows


def pixel(rows, x, y):
    return tuple(rows[y][3 * x:3 * x + 3])


one, two = os.path.join(WORK, "blocks_1.png"), os.path.join(WORK, "blocks_2.png")
r1, dt = run_cli(CLI, "extract", blocks, "--png", one, "--threads", 1)
r2, _ = run_cli(CLI, "extract", blocks, "--png", two, "--threads", 2)
checks.that(r1.returncode == 0 and r2.returncode == 0, f"extract --png three_blocks.msh ({dt:.2f} s)",
            r1.stderr + r2.stderr)
checks.that(open(one, "rb").read() == open(two, "rb").read(), "the same PNG bytes with 1 and 2 threads")
w, h, rows = read_png(one)
checks.that((w, h) == (800, 600), "800x600", f"{w}x{h}")
corners = {pixel(rows, 0, 0), pixel(rows, w - 1, 0), pixel(rows, 0, h - 1), pixel(rows, w - 1, h - 1)}
checks.that(corners == {(255, 255, 255)}, "white at the corners", str(corners))
colours = {}
for y in range(0, h, 2):
    for x in range(0, w, 2):
        c = pixel(rows, x, y)
        colours[c] = colours.get(c, 0) + 1
dark = sum(n for c, n in colours.items() if max(c) < 80)
tinted = {c for c, n in colours.items() if n > 50 and max(c) - min(c) > 40}
checks.that(dark > 200, "TE lines: dark pixels", str(dark))
checks.that(len(tinted) >= 6, "at least 6 TF colours seen from iso", str(len(tinted)))

pictures = {}
for view in ["iso", "x", "y", "z", "-x", "-y", "-z"]:
    out = os.path.join(WORK, f"blocks_{view}.png")
    r, _ = run_cli(CLI, "extract", blocks, "--png", out, f"--view={view}")
    ok = r.returncode == 0 and os.path.exists(out)
    if ok:
        pictures[view] = open(out, "rb").read()
        read_png(out)
    checks.that(ok, f"--view {view}", r.stderr.strip())
checks.that(pictures.get("x") != pictures.get("-x"), "from x and from -x: different pictures")

bad = os.path.join(WORK, "no", "such", "dir", "b.png")
r, _ = run_cli(CLI, "extract", blocks, "--png", bad)
lines = r.stderr.strip().splitlines()
checks.that(r.returncode == 1 and len(lines) == 1 and not os.path.exists(bad + ".part"),
            "a PNG into a missing folder: status 1, one line, nothing left", r.stderr.strip())
up = os.path.join(WORK, "up.png")
r, _ = run_cli(CLI, "extract", blocks, "--png", up, "--view", "up")
checks.that(r.returncode == 2 and not os.path.exists(up), "--view up: status 2, nothing written", r.stderr.strip())
checks.finish("all --png checks passed")
