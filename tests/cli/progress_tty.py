#!/usr/bin/env python3
"""Progress on a terminal, none in a pipe: `remesh` and `extract` with stderr on a pseudo-terminal
print "meshbrep: <stage> ..." lines there (rewritten in place with a carriage return and cleared at
the end); with stderr a pipe, or with -q, stderr has none of it.

Usage: progress_tty.py MESHBREP_CLI TESTS_DATA_DIR WORK_DIR
"""
import os
import pty
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks  # noqa: E402

CLI, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
checks = Checks(verbose=True)
t5 = os.path.join(DATA, "volume", "t5.msh")


def on_tty(args):
    """stderr on a pseudo-terminal: what the terminal got, and the status."""
    master, slave = pty.openpty()
    p = subprocess.Popen([CLI, *args], stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    out = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:
            break
        if not chunk:
            break
        out += chunk
    os.close(master)
    return p.wait(), out.decode(errors="replace")


for name, args, stages in (
        ("remesh", ["remesh", t5, "-o", os.path.join(WORK, "t5.msh")], ["reading", "building the BRep", "TetGen"]),
        ("extract", ["extract", t5, "--json", os.path.join(WORK, "t5.json")], ["reading", "building the BRep"])):
    rc, tty = on_tty(args)
    last = tty.rfind(" ...")
    checks.that(rc == 0 and all(f"meshbrep: {s}" in tty for s in stages) and tty[last + 4:].startswith("\r\033[K"),
                f"{name}: the stages on a terminal, the line cleared at the end", repr(tty[-300:]))
    r = subprocess.run([CLI, *args], capture_output=True, text=True)
    checks.that(r.returncode == 0 and "meshbrep: reading" not in r.stderr, f"{name}: no progress in a pipe", r.stderr[:200])
    rc, tty = on_tty(["-q", *args])
    checks.that(rc == 0 and "meshbrep: reading" not in tty, f"{name} -q: no progress on a terminal either", repr(tty[:200]))
rc, tty = on_tty(["remesh", os.path.join(DATA, "bad", "volume", "vtu_nan.vtu"), "-o", os.path.join(WORK, "x.msh")])
lines = [l for l in tty.replace("\r\033[K", "\n").splitlines() if l.strip()]
checks.that(rc == 1 and lines and lines[-1].startswith("meshbrep: error: "), "an error lands on a line of its own",
            repr(tty[-200:]))
checks.finish("progress on terminals only")
