#!/usr/bin/env python3
"""`meshbrep transfer` and remesh's field options through the CLI, read from the printed report.

On the deformed two cubes of the loop (tests/data/loop/two_cubes_twisted: T linear in space,
eps = 0.1 x region tag, sig = 100 x centroid x, integrals per region in meta.json):
- remesh carries every field by default and prints a transfer row per field and region; --no-fields
  prints none; --fields eps carries only eps;
- `transfer input.msh remeshed.msh -o OUT`: eps's range in each region is meta's value, sig's
  integral per region within 1% of meta's (average) and within 1e-9 of the old one (conservative),
  T's range matches the linear field's on the new nodes' range (min <= max, finite);
- a VTU without region tags: remesh's output tags are TR id + 1, and the fields follow them;
- errors, one line: --fields nosuch (status 1, names it), a mesh of other region tags (status 1,
  names the tag), --transfer bogus (status 2).

Usage: transfer_cli.py MESHBREP_CLI TESTS_DATA_DIR WORK_DIR
"""
import json
import os
import subprocess
import sys

CLI, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
failures = []
CASE = os.path.join(DATA, "loop", "two_cubes_twisted")
meta = json.load(open(os.path.join(CASE, "meta.json")))


def check(what, ok, detail=""):
    print(("ok  " if ok else "FAIL") + f" {what}" + (f": {detail}" if detail else ""))
    if not ok:
        failures.append(what)


def run(*args):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=600)


def rows(stdout):
    """The report's rows: {(field, region): dict}, component 0."""
    out = {}
    head = None
    for line in stdout.splitlines():
        f = line.split()
        if f[:2] == ["field", "kind"]:
            head = True
            continue
        if head and len(f) >= 11 and f[1] in ("node", "cell"):
            kind = f[1] + (" int" if f[2] == "int" else "")
            f = f[:2] + f[3:] if f[2] == "int" else f
            if int(f[2]) == 0:
                out[(f[0], int(f[3]))] = dict(kind=kind, min_before=float(f[4]), max_before=float(f[5]),
                                              min_after=float(f[6]), max_after=float(f[7]),
                                              before=float(f[8]), after=float(f[9]), nan_after=int(f[11]))
    return out


inp, ref = os.path.join(CASE, "input.msh"), os.path.join(CASE, "reference.msh")
remeshed = os.path.join(WORK, "remeshed.msh")
r = run("remesh", inp, "-o", remeshed, "--features-from", ref, "--size", meta["size"], "--quality", 1.4)
check("remesh carries the fields", r.returncode == 0 and ("sig", 100) in rows(r.stdout), r.stderr.strip())
r = run("remesh", inp, "-o", os.path.join(WORK, "no_fields.msh"), "--features-from", ref, "--size", meta["size"], "--no-fields")
check("remesh --no-fields carries none", r.returncode == 0 and not rows(r.stdout), r.stderr.strip())
r = run("remesh", inp, "-o", os.path.join(WORK, "eps_only.msh"), "--features-from", ref, "--size", meta["size"], "--fields", "eps")
got = rows(r.stdout)
check("remesh --fields eps carries only eps", r.returncode == 0 and got and all(k[0] == "eps" for k in got), r.stderr.strip())

for mode in ("average", "conservative"):
    out = os.path.join(WORK, f"transferred_{mode}.msh")
    r = run("transfer", inp, remeshed, "-o", out, "--transfer", mode)
    check(f"transfer --transfer {mode}", r.returncode == 0, r.stderr.strip())
    got = rows(r.stdout)
    for tag, eps in meta["eps"].items():
        e = got.get(("eps", int(tag)))
        check(f"{mode}: eps unchanged in region {tag}", e is not None and abs(e["min_after"] / eps - 1) < 1e-6 * (1 if mode == "average" else 10)
              and abs(e["max_after"] / eps - 1) < 1e-6 * (1 if mode == "average" else 10), str(e))
    for tag, want in meta["sig_integral"].items():
        s = got.get(("sig", int(tag)))
        bound = 0.01 if mode == "average" else 1e-9
        ok = s is not None and abs(s["before"] / want - 1) < 1e-9 and abs(s["after"] / s["before"] - 1) < bound
        check(f"{mode}: sig's integral in region {tag} within {bound}", ok, str(s))
    t = got.get(("T", 100))
    check(f"{mode}: T carried", t is not None and t["nan_after"] == 0 and t["min_after"] < t["max_after"], str(t))

import meshio  # noqa: E402

m = meshio.read(inp)
untagged = os.path.join(WORK, "untagged.vtu")
meshio.write(untagged, meshio.Mesh(m.points, m.cells, point_data={"T": m.point_data["T"]},
                                   cell_data={"sig": m.cell_data["sig"]}))
r = run("remesh", untagged, "-o", os.path.join(WORK, "untagged_out.msh"))
got = rows(r.stdout)
check("untagged input: the fields follow the TRs' tags", r.returncode == 0 and ("T", 1) in got and ("sig", 1) in got
      and got[("T", 1)]["nan_after"] == 0, r.stderr.strip() + str(got))

r = run("transfer", inp, remeshed, "-o", os.path.join(WORK, "bad.msh"), "--fields", "T,nosuch")
lines = r.stderr.strip().splitlines()
check("--fields nosuch: status 1, one line naming it", r.returncode == 1 and len(lines) == 1 and "nosuch" in lines[0], r.stderr)
other = os.path.join(DATA, "loop", "bar_twisted_bent", "input.msh")
r = run("transfer", inp, other, "-o", os.path.join(WORK, "bad.msh"))
lines = r.stderr.strip().splitlines()
check("other region tags: status 1, one line naming the tag", r.returncode == 1 and len(lines) == 1 and "region tag" in lines[0], r.stderr)
r = run("transfer", inp, remeshed, "-o", os.path.join(WORK, "bad.msh"), "--transfer", "bogus")
check("--transfer bogus: status 2", r.returncode == 2, r.stderr)

print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
