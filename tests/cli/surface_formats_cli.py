#!/usr/bin/env python3
"""`meshbrep info` on surface files: counts of SOURCES.md on the real ones; on every malformed file
of tests/data/bad/surface one line `meshbrep: error: FILE...` on stderr, exit status 1, within seconds.
Usage: test_surface_formats_cli.py MESHBREP_CLI TESTS_DATA_DIR"""
import os
import subprocess
import sys

cli, data = sys.argv[1], sys.argv[2]
failures = []

def run(*args):
    return subprocess.run([cli, "info", *args], capture_output=True, text=True, timeout=20)

expected = {  # file: (vertices, triangles) after welding, from SOURCES.md
    "hinge.stl": (598, 1212), "t13_data.stl": (788, 1580), "abc5.stl": (2560, 5080),
    "fandisk.off": (6475, 12946), "anchor.off.gz": (519, 1050), "spot.obj": (2930, 5856),
    "kleine.ply": (255, 520), "nonmanifold.ply": (11, 5),
}
for name, (v, t) in expected.items():
    r = run(os.path.join(data, "surface", name))
    want = f"surface: {v} vertices, {t} triangles"
    if r.returncode != 0 or want not in r.stdout:
        failures.append(f"{name}: expected '{want}', got status {r.returncode}:\n{r.stdout}{r.stderr}")

r = run(os.path.join(data, "surface", "hinge.stl"), "--weld-tolerance", "1e-6")
if r.returncode != 0 or "surface: 598 vertices" not in r.stdout:
    failures.append(f"--weld-tolerance: {r.stdout}{r.stderr}")

bad_dir = os.path.join(data, "bad", "surface")
bad = sorted(f for f in os.listdir(bad_dir) if not f.endswith((".py", ".md")))
for name in bad + ["", "no_such_file.stl"]:
    path = os.path.join(bad_dir, name) if name else bad_dir
    r = run(path)
    lines = r.stderr.splitlines()
    if r.returncode != 1 or len(lines) != 1 or not lines[0].startswith("meshbrep: error: " + path.rstrip("/")):
        failures.append(f"{name or 'directory'}: status {r.returncode}, stderr {r.stderr!r}")

for f in failures:
    print("FAIL", f)
print(f"{len(expected) + 1 + len(bad) + 2 - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
