#!/usr/bin/env python3
"""`meshbrep remesh IN -o OUT --report F.html` in headless Chromium (SwiftShader WebGL, every host
name unresolvable: no network), for examples/three_blocks.msh (a volume input) and the cad-truth
two_cubes surface (no tets before):
- status 0, the report line names the page; the file is self-contained (no address, no external
  script or style sheet);
- the page loads without an error (body data-status="ok", #errors empty, read with --dump-dom);
- the bars of each SVG histogram (smallest dihedral, radius-edge), read from the DOM, sum to the
  input's tet count (read here with meshio from IN; none for a surface) and to the output's
  (read with meshio from OUT);
- the region table (window.meshbrep.report.regions, and the rows drawn): per tag, the tets and
  volume after equal those computed here with numpy from OUT, and before those from IN;
- the worst tets (window.meshbrep.worstTets): 50, their smallest dihedral angles the 50 smallest
  of OUT's (tests/tools/tet_measures.py); each one drawn (the page's meshbrep-worst block) is a
  tet of OUT, found by its corners, with the angle the page gives;
- the checks are those remesh printed ("check: ...: ok"); the "worst tets" toggle is there;
- a screenshot with the worst tets shown has red pixels, and one without them (#noworst) none;
- with everything cut away nothing is picked (#selftest), and cut at half along x (#cut=500) the
  screenshot has fewer coloured pixels.
Exit 77 (skipped) without chromium.

Usage: remesh_report.py MESHBREP_CLI EXAMPLES_DIR TESTS_DATA_DIR WORK_DIR
"""
import base64
import json
import os
import re
import sys

import meshio
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402
from headless import Browser, block, self_contained  # noqa: E402
from png_read import read_png  # noqa: E402
from tet_measures import min_dihedral_deg, tet_volumes  # noqa: E402

CLI, EXAMPLES, DATA, WORK = sys.argv[1:5]
os.makedirs(WORK, exist_ok=True)
browser = Browser(WORK)
checks = Checks(verbose=True)


def tets_of(path):
    """Points, tets and the tag of each tet of a mesh file."""
    m = meshio.read(path)
    tets, tags = [], []
    for k, block in enumerate(m.cells):
        if block.type == "tetra":
            tets.append(block.data)
            tags.append(m.cell_data["gmsh:physical"][k] if "gmsh:physical" in m.cell_data else np.zeros(len(block.data)))
    if not tets:
        return m.points, np.zeros((0, 4), dtype=int), np.zeros(0, dtype=int)
    return m.points, np.concatenate(tets), np.concatenate(tags).astype(int)


def per_tag(p, tets, tags):
    vol = np.abs(tet_volumes(p, tets))
    return {int(t): (int((tags == t).sum()), float(vol[tags == t].sum())) for t in np.unique(tags)}


def close(a, b):
    return a is not None and abs(a - b) <= 1e-9 * max(1.0, abs(b))


def check(name, mesh, volume_input):
    out, html = os.path.join(WORK, name + ".msh"), os.path.join(WORK, name + ".html")
    r, dt = run_cli(CLI, "remesh", mesh, "-o", out, "--report", html)
    if not checks.that(r.returncode == 0 and os.path.exists(html),
                       f"{name}: remesh --report ({dt:.2f} s, {os.path.getsize(html) if os.path.exists(html) else 0} bytes)",
                       r.stderr.strip()):
        return
    checks.that(f"report: {html}" in r.stdout, f"{name}: the report names the page")
    page = open(html).read()
    self_contained(checks, name, page)

    url = "file://" + os.path.abspath(html) + "#selftest"
    dom, attrs = browser.load(checks, name, url)
    seen = re.search(r'<pre id="selftest-report" hidden="">(.*?)</pre>', dom, re.S)
    if not checks.that(seen is not None, f"{name}: window.meshbrep.report in the page"):
        return
    got = json.loads(seen.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&"))
    report, worst = got["report"], got["worstTets"]

    p, tets, tags = tets_of(out)
    n_after = len(tets)
    p_in, tets_in, tags_in = tets_of(mesh) if volume_input else (None, np.zeros((0, 4)), None)
    n_before = len(tets_in) if volume_input else None
    for hist in ("dihedral", "radiusEdge"):
        svg = re.search(f'<svg[^>]*data-histogram="{hist}"[^>]*>(.*?)</svg>', dom, re.S)
        if not checks.that(svg is not None, f"{name}: the {hist} histogram drawn"):
            continue
        sums = {}
        for which, count in re.findall(r'data-which="(\w+)" data-count="(\d+)"', svg.group(1)):
            sums[which] = sums.get(which, 0) + int(count)
        checks.that(sums.get("after") == n_after, f"{name}: {hist}: the bars after sum to OUT's {n_after} tets", str(sums))
        checks.that(sums.get("before") == n_before, f"{name}: {hist}: the bars before sum to "
                    + (f"IN's {n_before} tets" if volume_input else "nothing (a surface input)"), str(sums))
        checks.that(sum(report["histograms"][hist]["after"]) == n_after, f"{name}: {hist}: report.histograms after")

    after = per_tag(p, tets, tags)
    before = per_tag(p_in, tets_in, tags_in) if volume_input else {}
    rows = {int(g["tag"]): g for g in report["regions"]}
    checks.that(set(rows) == set(after) | set(before), f"{name}: a region row per tag", f"{sorted(rows)} vs {sorted(after)}")
    for t, (n, v) in after.items():
        g = rows.get(t, {})
        checks.that(g.get("tetsAfter") == n and close(g.get("volumeAfter"), v),
                    f"{name}: region {t}: {n} tets, volume {v:.10g} after (numpy on OUT)", str(g))
    for t, (n, v) in before.items():
        g = rows.get(t, {})
        checks.that(g.get("tetsBefore") == n and close(g.get("volumeBefore"), v),
                    f"{name}: region {t}: {n} tets, volume {v:.10g} before (numpy on IN)", str(g))
    if not volume_input:
        checks.that(all(g["tetsBefore"] is None for g in report["regions"]), f"{name}: no tets before")
    table = re.search(r'<table id="regiontable">(.*?)</table>', dom, re.S)
    checks.that(table is not None and table.group(1).count("<tr>") == len(rows) + 1, f"{name}: the region table drawn")

    dih = min_dihedral_deg(p, tets)
    smallest = np.sort(dih)[:50]
    mine = np.array([w["minDihedral"] for w in worst])
    # Each worst tet drawn (the meshbrep-worst block: 4 faces of 3 corners a tet) is a tet of OUT
    # with the angle given, its corners found among OUT's points.
    drawn = np.frombuffer(base64.b64decode(block(page, "worst")), dtype="<f4").astype(float).reshape(-1, 12, 3)
    cells = []
    index = {tuple(sorted(t)): k for k, t in enumerate(tets.tolist())}
    for faces in drawn:
        corners = np.unique(faces, axis=0)
        nodes = tuple(sorted(int(np.argmin(np.linalg.norm(p - c, axis=1))) for c in corners))
        cells.append(index.get(nodes, -1))
    cells = np.array(cells, dtype=int)
    checks.that(len(worst) == 50 and np.allclose(mine, smallest, atol=1e-6),
                f"{name}: the 50 worst tets are the 50 smallest dihedral angles ({smallest[0]:.2f} to {smallest[-1]:.2f} deg)",
                f"{mine[:5]} vs {smallest[:5]}")
    checks.that(len(cells) == 50 and (cells >= 0).all() and np.allclose(dih[cells], mine, atol=1e-6),
                f"{name}: each worst tet drawn is a tet of OUT with the angle given", str(cells[:10]))

    printed = re.findall(r"^check: (.*): ok$", r.stdout, re.M)
    checks.that(printed and report["checks"] == printed, f"{name}: the {len(printed)} checks remesh printed",
                f"{report['checks']} vs {printed}")
    checks.that('id="worst"' in dom, f"{name}: the worst-tets toggle")

    checks.that(attrs.get("data-cut-centre-face") == "-1", f"{name}: everything cut away: nothing picked",
                attrs.get("data-cut-centre-face"))

    def count(shot, red):  # red pixels, or coloured ones (the TFs' palette hues, the histograms' bars)
        w, h, px = read_png(shot)
        return sum(1 for y in range(0, h, 2) for x in range(0, w, 2)
                   if (px[y][3 * x] > 150 and px[y][3 * x + 1] < 40 and px[y][3 * x + 2] < 40 if red
                       else max(px[y][3 * x:3 * x + 3]) - min(px[y][3 * x:3 * x + 3]) > 40))
    shots = {}
    for tag, hash_, red in (("worst", "", True), ("noworst", "#noworst", True), ("whole", "#noworst", False),
                            ("cut", "#noworst&cut=500", False)):
        shot = os.path.join(WORK, f"{name}_{tag}.png")
        browser.run("--screenshot=" + shot, "file://" + os.path.abspath(html) + hash_)
        shots[tag] = count(shot, red) if os.path.exists(shot) else -1
    checks.that(shots["worst"] > 20 and shots["noworst"] == 0, f"{name}: red worst tets on screen, none when hidden",
                str(shots))
    checks.that(0 < shots["cut"] < 0.8 * shots["whole"], f"{name}: cut at half along x: less of the BRep shown",
                str(shots))


check("three_blocks", os.path.join(EXAMPLES, "three_blocks.msh"), True)
check("two_cubes", os.path.join(DATA, "cad-truth", "two_cubes", "surface.stl"), False)
bad = os.path.join(WORK, "no", "such", "dir", "b.html")
out = os.path.join(WORK, "bad.msh")
r, _ = run_cli(CLI, "remesh", os.path.join(EXAMPLES, "three_blocks.msh"), "-o", out, "--report", bad)
checks.that(r.returncode == 1 and len(r.stderr.strip().splitlines()) == 1 and not os.path.exists(out),
            "a report into a missing folder: status 1, one line, nothing left", r.stderr.strip())
checks.finish("all remesh --report checks passed")
