#!/usr/bin/env python3
"""`meshbrep extract --png F [--view DIR]` end to end, read back by tests/tools/png_read.py:
- examples/three_blocks.msh: 800x600 RGB, the same bytes with --threads 1 and 2, a white
  background at the corners, dark TE pixels, and many more shaded colours than grey ones;
- each view gives a picture; looking from x and from -x differ;
- a PNG into a folder that does not exist: status 1, one error line, nothing left (no .part);
- an unknown --view: status 2, nothing written.

Usage: view_png.py MESHBREP_CLI EXAMPLES_DIR WORK_DIR
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402
from png_read import check_brep_picture, read_png  # noqa: E402

CLI, EXAMPLES, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
checks = Checks(verbose=True)
blocks = os.path.join(EXAMPLES, "three_blocks.msh")


one, two = os.path.join(WORK, "blocks_1.png"), os.path.join(WORK, "blocks_2.png")
r1, dt = run_cli(CLI, "extract", blocks, "--png", one, "--threads", 1)
r2, _ = run_cli(CLI, "extract", blocks, "--png", two, "--threads", 2)
checks.that(r1.returncode == 0 and r2.returncode == 0, f"extract --png three_blocks.msh ({dt:.2f} s)",
            r1.stderr + r2.stderr)
checks.that(open(one, "rb").read() == open(two, "rb").read(), "the same PNG bytes with 1 and 2 threads")
check_brep_picture(checks, one)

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
