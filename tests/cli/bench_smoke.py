#!/usr/bin/env python3
"""Smoke test of scripts/bench: the tiny inputs, one run, no Gmsh (own generator); the JSON
must hold every extract stage of each input, positive totals for extract, floor and remesh, peak
memory, and a verified BRep; the docs page (written into OUT_DIR) the command, machine, date and
tables. (A single stage may print 0.0000 s: the CLI rounds to 0.1 ms.)
Usage: bench_smoke.py SCRIPTS_BENCH BUILD_DIR OUT_DIR"""
import json
import os
import subprocess
import sys

bench, build, out = sys.argv[1:4]
# The package scripts/bench runs (scripts/benchlib): its functions are checked on made-up figures below.
sys.path.insert(0, os.path.dirname(os.path.realpath(bench)))
from benchlib import inputs, report as bench_report, runs  # noqa: E402

doc = os.path.join(out, "benchmarks.md")  # the docs page, here beside the JSON (not docs/ in the sources)
if os.path.exists(doc):
    os.unlink(doc)
# --min-seconds 0.02: runs go on past --runs 1 until their sum reaches it (checked per input below,
# whatever the build's speed)
command = ["--sizes", "tiny", "--runs", "1", "--min-seconds", "0.02", "--no-gmsh", "--build", build, "--out", out,
           "--doc", doc]
p = subprocess.run([sys.executable, bench] + command, capture_output=True, text=True, timeout=120)
if p.returncode != 0:
    sys.exit(f"scripts/bench failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
with open(os.path.join(out, "bench.json")) as f:
    report = json.load(f)
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


results = report["results"]
check(report["generator"] == "own" and not report["gmsh"], "--no-gmsh: own generator, no Gmsh")
check(sorted(r.get("family") or r["name"].split()[0] for r in results) ==
      ["inclusions", "inclusions", "part", "part --order input", "part-morton"],
      f"the STL part (by default and with --order input), its Morton-ordered copy and two MSH inputs: "
      f"{[r['name'] for r in results]}")
check({r.get("msh") for r in results if r["kind"] == "volume"} == {"2.2", "4.1"}, "MSH 2.2 and 4.1")
for r in results:
    name, e = r["name"], r["extract"]
    check(r["elements"] > 1000, f"{name}: elements {r['elements']}")
    # the order stage on polygon input in Morton order, the default: not with --order input, never on a volume
    sorts = r["kind"] == "surface" and "input" not in r.get("args", [])
    stages = [x for x in report["stages"][r["kind"]] if x != "order" or sorts]
    check(set(stages) <= set(e.get("stages", {})), f"{name}: stages {sorted(e.get('stages', {}))}")
    check((e.get("stages", {}).get("order") is not None) == sorts,
          f"{name}: an order stage with --order input or on a volume, or none on a surface by default")
    check(all(e["stages"].get(s) is not None and e["stages"][s] >= 0 for s in stages), f"{name}: a stage without a time")
    check(e.get("total", 0) > 0 and e.get("peak_mb", 0) > 0, f"{name}: extract total {e.get('total')}, peak {e.get('peak_mb')}")
    check(e.get("verify") == "ok" and e["brep"].get("TR", 0) >= 1, f"{name}: verify {e.get('verify')}, brep {e.get('brep')}")
    check(r["floor"]["total"] and r["floor"]["total"] > 0 and r["floor"]["peak_mb"] > 0, f"{name}: floor {r['floor']}")
    check(r.get("ratio_to_floor", 0) > 0, f"{name}: ratio to the floor")
    nf = r["naive_floor"]
    check(nf["total"] and nf["total"] > 0 and nf["program"].endswith("--naive" if r["kind"] == "surface" else "--default-heap"), f"{name}: naive floor {nf}")
    check(r.get("ratio_to_naive_floor", 0) > 0, f"{name}: ratio to the naive floor")
    check("gmsh" not in r, f"{name}: Gmsh ran under --no-gmsh")
# The Morton copy: the same records in another order, so the same BRep counts (ids follow the
# input order, the counts do not).
part = next(r for r in results if r["name"].startswith("part ") and "family" not in r)
morton = next(r for r in results if r["name"].startswith("part-morton"))
ordered = next(r for r in results if r.get("family") == "part --order input")


def records(result):
    """The 50-byte triangle records of RESULT's STL (its path is relative to the repository), sorted."""
    with open(os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(bench))), result["path"]), "rb") as f:
        data = f.read()
    return sorted(data[84 + 50 * i:134 + 50 * i] for i in range(result["elements"]))


check(morton["elements"] == part["elements"] and records(part) == records(morton),
      "the Morton copy holds the part's triangle records")
check(morton["extract"]["brep"] == part["extract"]["brep"],
      f"BRep of the Morton copy {morton['extract']['brep']} against the part's {part['extract']['brep']}")
# --order input on the part's own file: the same counts again
check(ordered["path"] == part["path"] and ordered["extract"]["brep"] == part["extract"]["brep"],
      f"BRep with --order input {ordered['extract']['brep']} against the part's {part['extract']['brep']}")
# (the own generator's part is written in strips, already local: no order between the two is implied)
check(all(0 < x["reuse"]["median"] <= x["reuse"]["p90"] for x in (part, morton)),
      f"reuse distances: Morton {morton.get('reuse')}, part {part.get('reuse')}")
remeshed = [r for r in results if "remesh" in r]
check(len(remeshed) == 2, f"remesh on the STL and the MSH 4.1 input, got {[r['name'] for r in remeshed]}")
for r in remeshed:
    m = r["remesh"]
    check(m.get("tets", 0) > 0 and m.get("wall_tetgen", 0) > 0 and m.get("wall_around", 0) > 0,
          f"{r['name']}: remesh {m}")
for r in results:
    e = r["extract"]
    check(0 < e.get("min_without_write", 0) <= e.get("total_without_write", 0), f"{r['name']}: fastest run {e.get('min_without_write')}")
    # runs past --runs 1 until 0.02 s of timed runs (at most 50): exactly when the sum reached it
    for kind, times in (("extract", [x["stages"]["total"] - x["stages"]["write"] for x in e["runs"]]),
                        ("floor", [x["stages"]["total"] for x in r["floor"]["runs"]])):
        n = len(times)
        check(1 <= n <= 50 and (sum(times) >= 0.02 or n == 50) and (n == 1 or sum(times[:-1]) < 0.02),
              f"{r['name']}: {n} {kind} runs adding up to {sum(times):.4f} s")
check(report["warmup"] == 1 and report["min_seconds"] == 0.02, "warm-up and --min-seconds in the report")
check(report.get("spread") == {}, f"one size per family: no spread, got {report.get('spread')}")
# spreads() on made-up results: 1.0 and 1.5 us per element (medians), 0.8 and 1.0 (fastest runs)
made_up = [{"name": f"part {n}", "kind": "surface", "elements": n,
            "extract": {"total_without_write": n * med * 1e-6, "min_without_write": n * fast * 1e-6}}
           for n, med, fast in ((1000, 1.0, 0.8), (100000, 1.5, 1.0))]
sp = bench_report.spreads(made_up)
check(set(sp) == {"part"} and sp["part"]["sizes"] == 2 and abs(sp["part"]["median"] - 1.5) < 1e-9
      and abs(sp["part"]["fastest"] - 1.25) < 1e-9, f"spreads of made-up results: {sp}")
# Morton order by hand: x in bit 0, y in bit 1, z in bit 2 of each bit triple.
check(inputs.morton_code(1, 0, 0) == 1 and inputs.morton_code(0, 1, 0) == 2 and inputs.morton_code(0, 0, 1) == 4
      and inputs.morton_code(3, 0, 0) == 9 and inputs.morton_code(2 ** 21 - 1, 2 ** 21 - 1, 2 ** 21 - 1) == 2 ** 63 - 1,
      "morton_code bit layout")
check(inputs.morton_order([(0, 0, 0), (1, 1, 1), (1, 0, 0), (0, 1, 0), (0, 0, 0)]) == [0, 4, 2, 3, 1],
      "morton_order of the unit cube's corners (ties in input order)")
# Reuse distances of four triangles: b and c come back after 1, y after 1, a after 3.
a, b, c, d, x, y, z, w = [(float(i), 0.5 * i, 0.0) for i in range(8)]
small = os.path.join(out, "reuse.stl")
inputs.write_stl(small, [(a, b, c), (b, c, d), (x, y, z), (a, y, w)])
check(inputs.reuse_distances(small) == {"median": 1, "p90": 3}, f"reuse_distances: {inputs.reuse_distances(small)}")
# more_runs: --runs first, then until --min-seconds, never past 50
mr = runs.more_runs
check(mr(0, 5.0, 3, 1.0) and mr(2, 5.0, 3, 1.0) and not mr(3, 1.0, 3, 1.0) and mr(3, 0.5, 3, 1.0)
      and not mr(50, 0.5, 3, 1.0) and not mr(3, 0.0, 3, 0.0), "more_runs")
check(os.path.getsize(os.path.join(out, "bench.md")) > 0, "bench.md")
# The docs page: the command that made it, the machine, the date, then bench.md's tables.
with open(os.path.join(out, "bench.md")) as f:
    tables = f.read()
page = open(doc).read() if os.path.exists(doc) else ""
check(page.startswith("# Benchmarks\n") and "\n" + " ".join(["scripts/bench"] + command) + "\n" in page
      and "- Machine: " in page and "nproc " in page and "- Date: " in page and "Gmsh: not run" in page
      and tables.rstrip() in page, f"the docs page {doc}:\n{page[:2000]}")
check(report["command"] == " ".join(["scripts/bench"] + command), f"command {report['command']}")
if failures:
    sys.exit("bench smoke test:\n  " + "\n  ".join(failures) + "\n" + p.stdout)
print(f"bench smoke test: {len(results)} inputs, every stage timed")
