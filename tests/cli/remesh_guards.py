#!/usr/bin/env python3
"""`meshbrep remesh`'s guards through the CLI: option values TetGen cannot meet are status 2 before
anything runs; the tet limit --max-tets is enforced before TetGen (volume bounds), during it (the
child's memory) and after it (the count), status 1; unknown region tags are named with the tags
the input has; a void a surface encloses is named in the report; and a run that fails after TetGen
(here a verification failure) leaves no output file. Each failure is one line on stderr.

Usage: remesh_guards.py MESHBREP_CLI TESTS_DATA_DIR WORK_DIR
"""
import os
import subprocess
import sys
import time

CLI, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
failures = []
CUBE = os.path.join(DATA, "cad-truth", "cube", "surface.stl")
VOID = os.path.join(DATA, "cad-truth", "box_with_void", "surface.stl")
T5 = os.path.join(DATA, "volume", "t5.msh")


def leftovers(out):
    """Files in WORK named after OUT's stem (the output, its companions, temporaries)."""
    stem = os.path.splitext(os.path.basename(out))[0]
    return sorted(f for f in os.listdir(WORK) if stem in f)


def expect_error(what, args, status, words, out=None, seconds=60):
    if out:
        for f in leftovers(out):
            os.remove(os.path.join(WORK, f))
    t0 = time.monotonic()
    r = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=seconds)
    took = time.monotonic() - t0
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    left = leftovers(out) if out else []
    ok = (r.returncode == status and len(lines) == 1 and lines[0].startswith("meshbrep: error: ")
          and all(w in lines[0] for w in words) and not left)
    print(("ok  " if ok else "FAIL") + f" {what}: rc={r.returncode} ({took:.1f} s) {r.stderr.strip()}"
          + (f" left: {left}" if left else ""))
    if not ok:
        failures.append(what)
    return r


out = os.path.join(WORK, "guard.msh")
# Bad option values: status 2, refused at once (TetGen at --quality 0.5 runs for minutes).
for q in ("0.5", "0.99", "-1", "nan"):
    expect_error(f"--quality {q}", ["remesh", CUBE, "-o", out, "--quality", q], 2,
                 ["--quality", "at least 1.0"], out, seconds=20)
for v in ("-1", "nan"):
    expect_error(f"--max-volume {v}", ["remesh", CUBE, "-o", out, "--max-volume", v], 2,
                 ["--max-volume", "positive and finite"], out)
expect_error("--region-max-volume 1=0", ["remesh", CUBE, "-o", out, "--region-max-volume", "1=0"], 2,
             ["--region-max-volume", "1=0"], out)
expect_error("--max-tets 0", ["remesh", CUBE, "-o", out, "--max-tets", "0"], 2, ["--max-tets"], out)
expect_error("--tetgen refused switch", ["remesh", CUBE, "-o", out, "--tetgen", "r"], 2, ["--tetgen"], out)
# Unknown region tags: named, with the tags the input has.
expect_error("--only-regions 9", ["remesh", CUBE, "-o", out, "--only-regions", "9"], 2,
             ["cube/surface.stl", "--only-regions: no region has tag 9", "the regions' tags: 1"], out)
expect_error("--skip-regions 1,7", ["remesh", T5, "-o", out, "--skip-regions", "1,7"], 2,
             ["t5.msh", "--skip-regions: no region has tag 7"], out)
expect_error("--region-max-volume 8=0.1", ["remesh", CUBE, "-o", out, "--region-max-volume", "8=0.1"], 2,
             ["--region-max-volume: no region has tag 8"], out)

# --max-tets (a) before TetGen: the unit cube at volume 1e-6 needs 1e6 tets at least.
expect_error("--max-tets before TetGen", ["remesh", CUBE, "-o", out, "--max-volume", "1e-6", "--max-tets", "1000"],
             1, ["cube/surface.stl", "at least 1000000 tets", "--max-tets 1000 allows", "raise --max-tets"], out,
             seconds=20)
# (b) during TetGen: the bound hidden from the estimate in a raw switch; TetGen would take GBs.
# Not with the AddressSanitizer build: its shadow memory is address space the child's RLIMIT_AS
# budget cannot account for, so the limit does not stop TetGen there.
if os.environ.get("MESHBREP_SANITIZED") == "1":
    print("skip --max-tets during TetGen: RLIMIT_AS does not bound an AddressSanitizer process")
else:
    expect_error("--max-tets during TetGen", ["remesh", CUBE, "-o", out, "--tetgen", "a1e-7", "--max-tets", "1000"], 1,
                 ["cube/surface.stl", "TetGen needed more memory than --max-tets 1000 allows (about ",
                  "raise --max-tets or coarsen the sizes"], out, seconds=120)
# (c) after TetGen: more tets than allowed, though within the memory.
expect_error("--max-tets after TetGen", ["remesh", CUBE, "-o", out, "--tetgen", "a0.0001", "--max-tets", "1000"], 1,
             ["cube/surface.stl", "tets, more than --max-tets 1000 allows"], out)
# Within the limit: fine, and the report gives TetGen's memory.
r = subprocess.run([CLI, "remesh", CUBE, "-o", out, "--max-volume", "0.01", "--max-tets", "100000"],
                   capture_output=True, text=True)
ok = r.returncode == 0 and os.path.exists(out) and "\nmemory: TetGen " in r.stdout and "--max-tets 100000)" in r.stdout
print(("ok  " if ok else "FAIL") + f" within --max-tets: rc={r.returncode} {r.stderr.strip()}")
if not ok:
    failures.append("within --max-tets")

# A void a surface encloses: the report names the region and the tag to skip; skipping it works.
r = subprocess.run([CLI, "remesh", VOID, "-o", out], capture_output=True, text=True)
notes = [l for l in r.stdout.splitlines() if "--skip-regions" in l]
ok = r.returncode == 0 and len(notes) == 1 and notes[0].startswith("note: region ") and "void" in notes[0]
print(("ok  " if ok else "FAIL") + f" void named: rc={r.returncode} {notes}")
if not ok:
    failures.append("void named")
else:
    tag = notes[0].rsplit(" ", 1)[1]
    r = subprocess.run([CLI, "remesh", VOID, "-o", out, "--skip-regions", tag], capture_output=True, text=True)
    ok = r.returncode == 0 and "--skip-regions" not in r.stdout
    print(("ok  " if ok else "FAIL") + f" void skipped (--skip-regions {tag}): rc={r.returncode} {r.stderr.strip()}")
    if not ok:
        failures.append("void skipped")

# t5 with the surface refined to quality 1.5 passes the verification (TetGen splits the curved
# interfaces' triangles but merges none of them) and its output appears under its name.
r = subprocess.run([CLI, "remesh", T5, "-o", os.path.join(WORK, "t5_refined.msh"), "--refine-surface", "--quality", "1.5"],
                   capture_output=True, text=True)
ok = r.returncode == 0 and os.path.exists(os.path.join(WORK, "t5_refined.msh")) and "-pzQAMq1.5" in r.stdout
print(("ok  " if ok else "FAIL") + f" t5 refined: rc={r.returncode} {r.stderr.strip()}")
if not ok:
    failures.append("t5 refined")
# The same output with the boundary kept passes, and only then appears (with --poly).
r = subprocess.run([CLI, "remesh", T5, "-o", os.path.join(WORK, "t5_fail.node"), "--poly",
                    os.path.join(WORK, "t5_fail.poly")], capture_output=True, text=True)
left = leftovers(os.path.join(WORK, "t5_fail.node"))
ok = r.returncode == 0 and left == ["t5_fail.ele", "t5_fail.face", "t5_fail.node", "t5_fail.poly"]
print(("ok  " if ok else "FAIL") + f" verified output renamed into place: rc={r.returncode} {left} {r.stderr.strip()}")
if not ok:
    failures.append("verified output renamed into place")

if failures:
    sys.exit(f"{len(failures)} failures: {failures}")
