#!/usr/bin/env python3
"""`meshbrep remesh IN -o OUT --png F [--view DIR]` end to end, read back by tests/tools/png_read.py:
- examples/three_blocks.msh: status 0, an 800x600 PNG that decodes, white corners, dark TE
  pixels and at least 6 TF colours; the same bytes with --threads 1 and 2;
- with the surface remeshed (--size) and --view x: a picture too;
- a PNG into a folder that does not exist: status 1, one error line, and nothing left: neither
  the PNG (nor its .part) nor the output mesh;
- --png without -o (only --poly): status 2, nothing written.

Usage: remesh_png.py MESHBREP_CLI EXAMPLES_DIR WORK_DIR
"""
import glob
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
r1, dt = run_cli(CLI, "remesh", blocks, "-o", os.path.join(WORK, "out_1.msh"), "--png", one, "--threads", 1)
r2, _ = run_cli(CLI, "remesh", blocks, "-o", os.path.join(WORK, "out_2.msh"), "--png", two, "--threads", 2)
checks.that(r1.returncode == 0 and r2.returncode == 0, f"remesh --png three_blocks.msh ({dt:.2f} s)", r1.stderr + r2.stderr)
checks.that(f"png: {one}" in r1.stdout, "the report names the PNG")
checks.that(open(one, "rb").read() == open(two, "rb").read(), "the same PNG bytes with 1 and 2 threads")
check_brep_picture(checks, one)

sized = os.path.join(WORK, "sized_x.png")
r, dt = run_cli(CLI, "remesh", blocks, "-o", os.path.join(WORK, "sized.msh"), "--size", "auto", "--png", sized,
                "--view", "x")
ok = r.returncode == 0 and os.path.exists(sized)
if ok:
    read_png(sized)
checks.that(ok, f"--size auto --png --view x: a picture of the remeshed boundary ({dt:.2f} s)", r.stderr.strip())

bad = os.path.join(WORK, "no", "such", "dir", "b.png")
out = os.path.join(WORK, "bad.msh")
r, _ = run_cli(CLI, "remesh", blocks, "-o", out, "--png", bad)
lines = r.stderr.strip().splitlines()
left = glob.glob(os.path.join(WORK, ".bad.*")) + [p for p in (out, bad + ".part") if os.path.exists(p)]
checks.that(r.returncode == 1 and len(lines) == 1 and not left,
            "a PNG into a missing folder: status 1, one line, nothing left (no mesh either)", r.stderr.strip() + str(left))
poly, png = os.path.join(WORK, "only.poly"), os.path.join(WORK, "only.png")
r, _ = run_cli(CLI, "remesh", blocks, "--poly", poly, "--png", png)
checks.that(r.returncode == 2 and not os.path.exists(png) and not os.path.exists(poly),
            "--png without -o: status 2, nothing written", r.stderr.strip())
checks.finish("all remesh --png checks passed")
