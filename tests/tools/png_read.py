"""A PNG reader for the tests (8-bit RGB or RGBA, zlib + the filters None/Sub/Up/Average/Paeth,
every chunk's CRC checked): what extract --png and Chromium's screenshots write."""
import struct
import zlib


def read_png(path):
    """(width, height, rows of bytes RGB: an alpha channel is dropped)."""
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
            assert depth == 8 and colour in (2, 6), "8-bit RGB or RGBA"
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        at += 12 + size
    raw = zlib.decompress(idat)
    stride, rows, prev = width * bpp, [], bytearray(width * bpp)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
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
        rows.append(bytes(line) if bpp == 3 else bytes(v for i, v in enumerate(line) if i % 4 != 3))
        prev = line
    return width, height, rows


def pixel(rows, x, y):
    """The (r, g, b) at column x, row y."""
    return tuple(rows[y][3 * x:3 * x + 3])


def check_brep_picture(checks, path, what=""):
    """The checks a picture of a BRep by meshbrep's rasterizer passes: 800x600, white corners, dark
    TE pixels, at least 6 TF colours (every other pixel counted); the (width, height, rows)."""
    w, h, rows = read_png(path)
    checks.that((w, h) == (800, 600), what + "800x600", f"{w}x{h}")
    corners = {pixel(rows, 0, 0), pixel(rows, w - 1, 0), pixel(rows, 0, h - 1), pixel(rows, w - 1, h - 1)}
    checks.that(corners == {(255, 255, 255)}, what + "white at the corners", str(corners))
    colours = {}
    for y in range(0, h, 2):
        for x in range(0, w, 2):
            c = pixel(rows, x, y)
            colours[c] = colours.get(c, 0) + 1
    dark = sum(n for c, n in colours.items() if max(c) < 80)
    tinted = {c for c, n in colours.items() if n > 50 and max(c) - min(c) > 40}
    checks.that(dark > 200, what + "TE lines: dark pixels", str(dark))
    checks.that(len(tinted) >= 6, what + "at least 6 TF colours seen from iso", str(len(tinted)))
    return w, h, rows
