#!/usr/bin/env python3
"""`meshbrep extract --html F` in headless Chromium (SwiftShader WebGL, every host name unresolvable:
no network), for examples/three_blocks.msh and the cad-truth case two_cubes:
- the file is self-contained: no http(s) address, no external script or style sheet;
- the page loads without an error (body data-status="ok", #errors empty, read with --dump-dom);
- at a pixel near the canvas centre well inside one TF (rays 1.5 pixels around it all hit it),
  the TF the page picks (faceAt, a ray cast in the page on the exact triangles) is the one a ray cast here
  along the initial view (from +x+y+z, the box's centre in the middle) hits first, on the
  triangles decoded from the page's own base64 blocks (Float32 positions, Uint32 indices, every
  position used), and the picked-face box shows its id, the tags in front and behind, its loop
  count and area; the same bytes with --threads 1 and 2;
- drawn decimated (#decimate=150: a vertex clustering of about 150 triangles), the page still
  picks exactly: at every pixel of a 20-pixel grid where the rays 1.5 pixels around it agree, the
  TF (or -1) faceAt gives is the one a ray hits on the exact triangles, though the drawn TFs'
  borders have moved by a good many pixels;
- the screenshot's pixel there has that TF's palette hue (the shading only scales brightness), and
  the palette hues of at least 3 TFs are in the picture;
- "interfaces only" shows exactly the TFs with a region on both sides, and with every shell hidden
  nothing is picked, nor with everything cut away (the page's #selftest);
- an HTML into a folder that does not exist: status 1, one line, nothing left.
Exit 77 (skipped) without chromium.

Usage: view_html.py MESHBREP_CLI EXAMPLES_DIR TESTS_DATA_DIR WORK_DIR
"""
import base64
import colorsys
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402
from headless import Browser, block, self_contained  # noqa: E402
from png_read import read_png  # noqa: E402

CLI, EXAMPLES, DATA, WORK = sys.argv[1:5]
os.makedirs(WORK, exist_ok=True)
browser = Browser(WORK)
checks = Checks(verbose=True)


def hue(c):
    h, s, v = colorsys.rgb_to_hsv(*(x / 255 for x in c))
    return h * 360 if s > 0.15 and v > 0.1 else None


def hue_distance(a, b):
    d = abs(a - b)
    return min(d, 360 - d)


def first_hit(tris, origin, direction):
    """Index of the triangle the ray hits first (Moller-Trumbore), or -1."""
    a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
    e1, e2 = b - a, c - a
    p = np.cross(direction, e2)
    det = (e1 * p).sum(1)
    ok = np.abs(det) > 1e-14
    inv = np.where(ok, 1 / np.where(ok, det, 1), 0)
    s = origin - a
    u = (s * p).sum(1) * inv
    q = np.cross(s, e1)
    v = (q @ direction) * inv
    t = (e2 * q).sum(1) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
    if not hit.any():
        return -1
    return int(np.argmin(np.where(hit, t, np.inf)))


def check(name, mesh):
    html = os.path.join(WORK, name + ".html")
    r, dt = run_cli(CLI, "extract", mesh, "--html", html, "--threads", 1)
    if not checks.that(r.returncode == 0, f"{name}: extract --html ({dt:.2f} s, {os.path.getsize(html)} bytes)"
                       if r.returncode == 0 else f"{name}: extract --html", r.stderr.strip()):
        return
    page = open(html).read()
    r2, _ = run_cli(CLI, "extract", mesh, "--html", html + ".2.html", "--threads", 2)
    checks.that(r2.returncode == 0 and open(html + ".2.html").read() == page,
                f"{name}: the same HTML bytes with --threads 1 and 2")
    self_contained(checks, name, page)

    url = "file://" + os.path.abspath(html) + "#selftest"
    dom, attrs = browser.load(checks, name, url)
    if attrs.get("data-status") != "ok":
        return

    data = json.loads(block(page, "data"))
    pos = np.frombuffer(base64.b64decode(block(page, "positions")), dtype="<f4").astype(float).reshape(-1, 3)
    idx = np.frombuffer(base64.b64decode(block(page, "indices")), dtype="<u4").reshape(-1, 3)
    checks.that(len(idx) and np.array_equal(np.unique(idx), np.arange(len(pos))),
                f"{name}: {len(idx)} triangles indexed into {len(pos)} positions, each used",
                f"{np.unique(idx)[:5]} of {len(pos)}")
    tri = pos[idx]
    checks.that(attrs.get("data-triangles") == str(len(tri)) and attrs.get("data-display-triangles") == str(len(tri)),
                f"{name}: all {len(tri)} triangles drawn (not decimated)", str(attrs))
    owner = np.zeros(len(tri), dtype=int)
    for f in data["faces"]:
        owner[f["first"]:f["first"] + f["count"]] = f["id"]
    pts = tri.reshape(-1, 3)
    lo, hi = pts.min(0), pts.max(0)
    centre, radius = (lo + hi) / 2, np.linalg.norm(hi - lo) / 2
    w, h = (int(x) for x in attrs["data-canvas"].split("x"))
    eye = np.ones(3) / np.sqrt(3)
    right = np.array([-eye[1], eye[0], 0]) / np.hypot(eye[0], eye[1])
    up = np.cross(right, -eye)
    px = 2 * 1.1 * radius / min(w, h)  # world length of a pixel

    def ray(x, y):  # the TF seen at (x, y) pixels from the canvas's top left, -1 for none
        o = centre + right * (x - w / 2) * px - up * (y - h / 2) * px + eye * 4 * radius
        k = first_hit(tri, o, -eye)
        return int(owner[k]) if k >= 0 else -1

    def uniform(x, y):  # the TF (or -1) every ray within 1.5 pixels of pixel (x, y)'s centre sees, or None
        hits = {ray(x + 0.5 + ox, y + 0.5 + oy) for ox in (-1.5, 0, 1.5) for oy in (-1.5, 0, 1.5)}
        return hits.pop() if len(hits) == 1 else None

    # Decimated display, exact picking: a grid of pixels, each well inside one TF (or the background).
    grid = [(x, y, uniform(x, y)) for y in range(10, h, 20) for x in range(10, w, 20)]
    grid = [g for g in grid if g[2] is not None]
    dec = browser.run("--dump-dom", url + "&decimate=150&probes=" + ",".join(f"{x},{y}" for x, y, _ in grid)).stdout
    shown = re.search(r'data-display-triangles="(\d+)"', dec)
    checks.that(shown is not None and 0 < int(shown.group(1)) < min(300, len(tri)),
                f"{name}: #decimate=150 draws {shown.group(1) if shown else '?'} of {len(tri)} triangles")
    got = re.search(r'data-probe-faces="([-\d,]*)"', dec)
    got = [int(v) for v in got.group(1).split(",")] if got else []
    wrong = [(x, y, g, f) for (x, y, f), g in zip(grid, got) if g != f]
    checks.that(len(got) == len(grid) and not wrong and sum(f >= 0 for _, _, f in grid) > 50,
                f"{name}: decimated, faceAt at {len(grid)} grid pixels is the TF a ray hits on the exact triangles",
                f"{len(got)} answers, wrong (x, y, page, ray): {wrong[:8]}")

    # A pixel near the centre inside one TF: every ray within 1.5 pixels of its centre hits it.
    probe = None
    for r in range(0, 40, 3):
        for x, y in [(w // 2 + r, h // 2), (w // 2 - r, h // 2), (w // 2, h // 2 + r), (w // 2, h // 2 - r)]:
            hits = {ray(x + 0.5 + ox, y + 0.5 + oy) for ox in (-1.5, 0, 1.5) for oy in (-1.5, 0, 1.5)}
            if len(hits) == 1 and -1 not in hits:
                probe = (x, y, hits.pop())
                break
        if probe:
            break
    if not checks.that(probe is not None, f"{name}: a pixel near the centre inside one TF"):
        return
    x, y, want = probe
    dom = browser.run("--dump-dom", url + f"&probe={x},{y}").stdout
    got = re.search(r'data-probe-face="(-?\d+)"', dom)
    got = int(got.group(1)) if got else -2
    checks.that(got == want, f"{name}: faceAt({x}, {y}) is the TF a ray hits there", f"page {got}, ray {want}")
    box = re.search(r'<div id="pick">(.*?)</div></div>', dom, re.S) or re.search(r'<div id="pick">(.*)', dom, re.S)
    shown = re.sub(r"<[^>]+>", "|", box.group(1)) if box else ""
    f = data["faces"][want]
    expect = [f"TF {want}", f"in front (normal side): {f['front']}", f"behind: {f['back']}", f"loops: {f['loops']}",
              "area: "]
    checks.that(all(e in shown for e in expect), f"{name}: the picked-face box names TF {want}, its sides, loops, area",
                shown[:300])

    shot = os.path.join(WORK, name + "_shot.png")
    browser.run("--screenshot=" + shot, "file://" + os.path.abspath(html))
    if not checks.that(os.path.exists(shot), f"{name}: screenshot"):
        return
    sw, sh, rows = read_png(shot)
    def pixel(x, y):
        return tuple(rows[y][3 * x:3 * x + 3])
    # The screenshot's viewport is taller than --dump-dom's: the canvas is as high as the picture
    # and ends at the side panel's border; the probe's point is found again in it.
    w2 = next((i for i in range(sw) if pixel(i, sh // 2) == (204, 204, 204)), w)
    px2 = 2 * 1.1 * radius / min(w2, sh)
    x2, y2 = int(w2 / 2 + (x + 0.5 - w / 2) * px / px2), int(sh / 2 + (y + 0.5 - h / 2) * px / px2)
    c, pal = pixel(x2, y2), data["faces"][want]["colour"]
    checks.that(hue(c) is not None and hue_distance(hue(c), hue(pal)) < 4,
                f"{name}: the screenshot at ({x2}, {y2}) has TF {want}'s palette hue", f"{c} vs {pal}")
    seen = [hue(pixel(x, y)) for y in range(0, min(h, sh), 3) for x in range(0, min(w, sw), 3)]
    seen = [x for x in seen if x is not None]
    found = [f["id"] for f in data["faces"] if any(hue_distance(s, hue(f["colour"])) < 1.5 for s in seen)]
    checks.that(len(found) >= 3, f"{name}: palette hues of at least 3 TFs in the picture", str(found))

    interfaces = sum(1 for f in data["faces"] if f["interface"])
    checks.that(attrs.get("data-interfaces-shown") == str(interfaces),
                f"{name}: 'interfaces only' shows the {interfaces} TFs between two regions", attrs.get("data-interfaces-shown"))
    checks.that(attrs.get("data-hidden-centre-face") == "-1", f"{name}: every shell hidden: nothing picked",
                attrs.get("data-hidden-centre-face"))
    checks.that(attrs.get("data-cut-centre-face") == "-1", f"{name}: everything cut away: nothing picked",
                attrs.get("data-cut-centre-face"))


check("three_blocks", os.path.join(EXAMPLES, "three_blocks.msh"))
check("two_cubes", os.path.join(DATA, "cad-truth", "two_cubes", "volume.msh"))
bad = os.path.join(WORK, "no", "such", "dir", "b.html")
r, _ = run_cli(CLI, "extract", os.path.join(EXAMPLES, "three_blocks.msh"), "--html", bad)
checks.that(r.returncode == 1 and len(r.stderr.strip().splitlines()) == 1 and not os.path.exists(bad + ".part"),
            "an HTML into a missing folder: status 1, one line, nothing left", r.stderr.strip())
checks.finish("all --html checks passed")
