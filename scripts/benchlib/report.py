"""The benchmark's report: the results of scripts/bench as JSON (every run), as Markdown tables
(OUT/bench.md, also printed) and as the docs page (docs/benchmarks.md: the same tables headed by
the command that made them, the date and the machine).
"""
import datetime
import json
import math
import os
import platform

from .runs import MAX_RUNS, PEAK_MEMORY, SURFACE_STAGES, VOLUME_STAGES


def fmt(x, digits=3):
    """X for a table cell: "-" for None, a string as it is, a number with DIGITS decimals."""
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    return f"{x:.{digits}f}"


def growth_families(results):
    """The inputs with an extract time by family (part, part --order input, part-morton; inclusions per
    MSH version), each ascending by size; families of one size are left out."""
    families = {}
    for r in results:
        if r["extract"].get("total_without_write"):
            family = r.get("family") or r["name"].split(" ", 2)[0] + (" " + r["msh"] if "msh" in r else "")
            families.setdefault(family, []).append(r)
    return {k: sorted(v, key=lambda r: r["elements"]) for k, v in families.items() if len(v) > 1}


def spreads(results):
    """Per family: the largest over the smallest microseconds per element across its sizes, of the
    medians and of the fastest runs (the target: time per element flat within 20%, at most 1.2)."""
    out = {}
    for k, v in growth_families(results).items():
        med = [r["extract"]["total_without_write"] / r["elements"] for r in v]
        fast = [r["extract"]["min_without_write"] / r["elements"] for r in v]
        out[k] = {"sizes": len(v), "median": max(med) / min(med), "fastest": max(fast) / min(fast)}
    return out


def tables(report):
    """The report as Markdown tables: extract per stage, the comparison, remesh."""
    res = report["results"]
    failed = lambda x: f"timeout (> {report['timeout_s']:g} s)" if x.get("timeout") else "error (see bench.json)"
    gr = report.get("gmsh_runs", report["runs"])
    lines = [f"Medians of {report['runs']} runs or more (one-thread extract and floors: until "
             f"{report.get('min_seconds', 0):g} s of timed runs, at most {MAX_RUNS}; the runs column) after "
             f"{report.get('warmup', 0)} untimed (Gmsh: {gr} runs); inputs by the {report['generator']} generator; "
             f"seconds; peak = peak resident memory (MB).", ""]
    stage_cols = ["read", "order", "weld/boundary", "adjacency", "orient", "faces", "edges", "loops", "regions", "verify", "write"]
    lines.append("| input | elements | runs | " + " | ".join(stage_cols) + " | total | peak MB | TF | TE |")
    lines.append("|---|---:|---:|" + "---:|" * (len(stage_cols) + 4))
    for r in res:
        e = r["extract"]
        if "stages" not in e:
            lines.append(f"| {r['name']} | {r['elements']} | {len(e['runs'])} | {failed(e)} |")
            continue
        vals = [e["stages"].get(s) for s in (SURFACE_STAGES if r["kind"] == "surface" else VOLUME_STAGES)]
        lines.append(f"| {r['name']} | {r['elements']} | {len(e['runs'])} | " + " | ".join(fmt(v, 4) for v in vals) +
                     f" | {fmt(e['total'])} | {fmt(e['peak_mb'], 0)} | {e['brep'].get('TF', '-')} | {e['brep'].get('TE', '-')} |")
    lines += ["", "Ratios: meshbrep extract's total without its write stage, on one thread, over the floor's (read "
              "with the CLI's heap set-up), the naive program's (glibc's default heap; surfaces a "
              "std::unordered_map weld and std::sort of the edge keys, volumes std::sort of the face keys) and "
              "Gmsh's total; then the same "
              "on more threads and the speedup.", ""]
    lines.append("| input | elements | extract s | extract MB | floor s | floor MB | x floor | naive s | x naive | "
                 "Gmsh s | Gmsh MB | x Gmsh | Gmsh entities (P/C/S/V) | threads | extract s | speedup |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|")
    for r in res:
        e, fl, nf, g = r["extract"], r["floor"], r["naive_floor"], r.get("gmsh")
        gs = "-" if g is None else (failed(g) if g["timeout"] or g["error"] else fmt(g["total"]))
        gmb = "-" if g is None else fmt(g.get("peak_mb"), 0)
        ent = "-" if not g or "entities" not in g else "/".join(map(str, g["entities"]))
        lines.append(f"| {r['name']} | {r['elements']} | {fmt(e.get('total_without_write'))} | {fmt(e.get('peak_mb'), 0)} | "
                     f"{failed(fl) if fl['timeout'] or fl['error'] else fmt(fl['total'])} | {fmt(fl['peak_mb'], 0)} | "
                     f"{fmt(r.get('ratio_to_floor'), 2)} | "
                     f"{failed(nf) if nf['timeout'] or nf['error'] else fmt(nf['total'])} | {fmt(r.get('ratio_to_naive_floor'), 2)} | "
                     f"{gs} | {gmb} | {fmt(r.get('ratio_to_gmsh'), 2)} | {ent} | "
                     + (f"{e['threads']['count']} | {fmt(e['threads']['total_without_write'])} | {fmt(e['threads']['speedup'], 2)} |"
                        if "threads" in e else "- | - | - |"))
    growth = growth_families(res)
    if growth:
        lines += ["", "Growth: exponent b of seconds ~ elements^b between consecutive sizes (1 = linear), "
                  "and microseconds per element (extract without write: median and fastest run; floor). "
                  "Reuse distance (STL inputs): triangles between two uses of one point in the file, "
                  "median and 90th percentile; the larger, the more a run's tables miss the cache.", ""]
        lines.append("| input | elements | extract us/element | b | fastest us/element | floor us/element | b | "
                     "reuse distance (median / p90) |")
        lines.append("|---|---:|---:|---:|---:|---:|---:|---:|")
        for k, v in growth.items():
            prev = None
            for r in v:
                t, f = r["extract"]["total_without_write"], r["floor"]["total"]
                tmin = r["extract"].get("min_without_write")
                be = bf = None
                if prev:
                    ln = math.log(r["elements"] / prev["elements"])
                    be = math.log(t / prev["extract"]["total_without_write"]) / ln
                    bf = math.log(f / prev["floor"]["total"]) / ln if f and prev["floor"]["total"] else None
                lines.append(f"| {r['name']} | {r['elements']} | {fmt(1e6 * t / r['elements'], 2)} | {fmt(be, 2)} | "
                             f"{fmt(1e6 * tmin / r['elements'] if tmin else None, 2)} | "
                             f"{fmt(1e6 * f / r['elements'] if f else None, 2)} | {fmt(bf, 2)} | "
                             + (f"{r['reuse']['median']} / {r['reuse']['p90']} |" if "reuse" in r else "- |"))
                prev = r
        family_spread = report.get("spread", {})
        if family_spread:
            lines += ["", "Spread: the largest over the smallest microseconds per element across the sizes of a "
                      "family (1.2 = within 20%).", ""]
            lines.append("| family | sizes | spread (medians) | spread (fastest runs) |")
            lines.append("|---|---:|---:|---:|")
            for k, sp in family_spread.items():
                lines.append(f"| {k} | {sp['sizes']} | {fmt(sp['median'], 2)} | {fmt(sp['fastest'], 2)} |")
    rem = [r for r in res if "remesh" in r]
    if rem:
        where = ("the mid-size inputs" if report["remesh_level"] == "mid" else
                 f"the {report['remesh_level']} inputs (no mid size in this run)")
        lines += ["", f"meshbrep remesh --quality 1.5 on {where} (volumes: --max-volume = the input's mean tet "
                  "volume): TetGen's wall time and meshbrep's around it (PLC, checks, transfer, verify, write).", ""]
        lines.append("| input | tets out | TetGen s | around s | around / TetGen | cpu TetGen s | cpu around s | peak MB |")
        lines.append("|---|---:|---:|---:|---:|---:|---:|---:|")
        for r in rem:
            m = r["remesh"]
            if "wall_tetgen" not in m:
                lines.append(f"| {r['name']} | {failed(m)} |")
                continue
            lines.append(f"| {r['name']} | {int(m['tets'])} | {fmt(m['wall_tetgen'])} | {fmt(m['wall_around'])} | "
                         f"{fmt(m['ratio_around_to_tetgen'], 2)} | {fmt(m['cpu_tetgen'])} | {fmt(m['cpu_around'])} | "
                         f"{fmt(m['peak_mb'], 0)} |")
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------ the report

def assemble(command, options, levels, generator, gmsh_ok, remesh_level, results):
    """The JSON report: the run's settings (OPTIONS: the parsed command line of scripts/bench),
    every input's results and the spreads."""
    return {"command": command, "sizes": levels, "runs": options.runs,
            "warmup": options.warmup, "min_seconds": options.min_seconds,
            "gmsh_runs": options.gmsh_runs or options.runs, "threads": options.threads,
            "generator": generator, "gmsh": gmsh_ok, "remesh_level": None if options.no_remesh else remesh_level,
            "timeout_s": options.timeout, "nproc": os.cpu_count(),
            "peak_memory": PEAK_MEMORY,
            "stages": {"surface": SURFACE_STAGES, "volume": VOLUME_STAGES}, "results": results,
            "spread": spreads(results)}


def _first_field(path, key):
    """The value of the first "KEY: value" line of PATH (a /proc file), or None."""
    try:
        with open(path) as f:
            for line in f:
                name, _, value = line.partition(":")
                if name.strip() == key:
                    return value.strip()
    except OSError:
        pass
    return None


def load_average():
    """The 1-minute load average, or None where there is none."""
    try:
        return os.getloadavg()[0]
    except OSError:
        return None


def machine():
    """What the docs page says about the machine: CPU model, the CPUs this process may use (as
    nproc counts them) and the machine's, memory, system, the load average now."""
    try:
        nproc = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        nproc = os.cpu_count()
    mem = _first_field("/proc/meminfo", "MemTotal")  # "16384000 kB"
    return {"cpu": _first_field("/proc/cpuinfo", "model name") or platform.processor() or "unknown CPU",
            "nproc": nproc, "cpus": os.cpu_count(),
            "memory_gb": int(mem.split()[0]) / 1024 ** 2 if mem and mem.split()[0].isdigit() else None,
            "system": f"{platform.system()} {platform.release()} {platform.machine()}",
            "python": platform.python_version(), "load": load_average()}


def now_utc():
    return datetime.datetime.now(datetime.timezone.utc)


def _shown_path(path, root):
    """PATH relative to the repository ROOT when it lies inside it."""
    path = os.path.abspath(path)
    return os.path.relpath(path, root) if path.startswith(root + os.sep) else path


def failures(report):
    """Per failed or timed-out measurement (input, what, why): the tables show only that it failed,
    the JSON the whole output; why is the output's last line."""
    what = (("extract", "meshbrep extract"), ("floor", "floor"), ("naive_floor", "naive program"),
            ("gmsh", "Gmsh"), ("remesh", "meshbrep remesh"))
    out = []
    for r in report["results"]:
        for key, name in what:
            m = r.get(key)
            if not m:
                continue
            if m.get("timeout"):
                out.append((r["name"], name, f"timeout (> {report['timeout_s']:g} s)"))
            elif m.get("error"):
                last = [line.strip() for line in m["error"].splitlines() if line.strip()]
                out.append((r["name"], name, last[-1] if last else "failed"))
    return out


def doc_page(report, tables_md, run):
    """The docs page: how and where the tables TABLES_MD of REPORT were measured, then the tables.
    RUN says what the JSON does not: started and ended (datetimes), machine (machine() at the
    start), load_end, gmsh_version, gmsh_python, gmsh_cached (inputs whose Gmsh figures came from
    the cache, measured by an earlier run), json (the JSON report's path), root (the repository)."""
    m = run["machine"]
    minutes = (run["ended"] - run["started"]).total_seconds() / 60
    load = ("" if m["load"] is None or run["load_end"] is None else
            f"; load average (1 min) {m['load']:.2f} at the start, {run['load_end']:.2f} at the end")
    cpus = f"nproc {m['nproc']}" + (f" (of {m['cpus']} CPUs)" if m["cpus"] and m["cpus"] != m["nproc"] else "")
    mem = f", {m['memory_gb']:.1f} GB memory" if m["memory_gb"] else ""
    if report["gmsh"]:
        gmsh = (f"Gmsh {run['gmsh_version'] or '(version unknown)'} (`{run['gmsh_python']}`), "
                f"{report['gmsh_runs']} runs on each input it is compared on (the part and the MSH files, "
                "not the part's reorderings)")
        if run["gmsh_cached"]:
            gmsh += (f"; the figures of {', '.join(run['gmsh_cached'])} were taken from the Gmsh cache "
                     "(measured by an earlier run on the same files; `--rerun-gmsh` measures again)")
        else:
            gmsh += ", measured in this run"
    else:
        gmsh = "not run (`--no-gmsh`, or no gmsh module under `--gmsh-python`): the Gmsh columns are empty"
    inputs = {"occ": "OpenCASCADE models meshed by Gmsh (generator `occ`)",
              "own": "the script's own parametric generator (generator `own`: a structured part, "
                     "a Kuhn-split box grid with staircase interfaces)"}.get(report["generator"], report["generator"])
    remesh = ("left out (`--no-remesh`)" if report["remesh_level"] is None else
              f"`meshbrep remesh --quality 1.5` on the {report['remesh_level']} part and MSH 4.1 inputs")
    lines = [
        "# Benchmarks",
        "",
        "Written by `scripts/bench` at the end of a run, not by hand: every figure below was measured "
        "in that one run (the tables are the run's `OUT/bench.md`). The command that made it (run it "
        "again to replace this page; `--doc FILE` writes the page elsewhere, `--no-doc` not at all):",
        "",
        "```",
        report["command"],
        "```",
        "",
        f"- Date: {run['started']:%Y-%m-%d %H:%M} UTC, {minutes:.1f} minutes",
        f"- Machine: {m['cpu']}, {cpus}{mem}; {m['system']}, Python {m['python']}{load}",
        f"- Sizes: {', '.join(report['sizes'])}; runs: {report['runs']} per measurement after "
        f"{report['warmup']} untimed, the one-thread extract and the floors on past that until their "
        f"timed runs add up to {report['min_seconds']:g} s (at most {MAX_RUNS} runs); extract again on "
        f"{report['threads']} threads for the speedup",
        f"- Inputs: {inputs}",
        f"- Gmsh: {gmsh}",
        f"- Remesh: {remesh}",
        f"- Peak memory: {report['peak_memory']}; every run in `{_shown_path(run['json'], run['root'])}`",
        "",
        "## Results",
        "",
        tables_md.rstrip("\n"),
        "",
    ]
    failed = failures(report)
    if failed:
        lines += ["## Failures", "", "The measurements the tables show as a timeout or an error, with the last line "
                  "of the program's output:", ""]
        lines += [f"- {name}, {what}: `{why}`" for name, what, why in failed]
        lines.append("")
    return "\n".join(lines)


# Sections of the docs page other scripts write (scripts/bench-loop): kept when the page is rewritten.
KEPT_SECTIONS = ("## Remeshing loop",)


def kept_sections(doc):
    """The sections KEPT_SECTIONS of the page DOC as it is now (each from its heading to the next
    "## " heading or the end), to go after the new page; "" when there are none."""
    try:
        with open(doc) as f:
            page = f.read()
    except OSError:
        return ""
    kept = []
    for heading in KEPT_SECTIONS:
        start = page.find("\n" + heading + "\n")
        if start < 0:
            continue
        rest = page[start + 1:]
        nxt = rest.find("\n## ", len(heading))
        kept.append(rest[:nxt + 1] if nxt >= 0 else rest)
    return "".join("\n" + k.rstrip("\n") + "\n" for k in kept)


def write_report(report, out, doc=None, run=None):
    """Writes REPORT as OUT/bench.json and its tables as OUT/bench.md, prints the tables; with DOC
    also the docs page there (RUN: see doc_page)."""
    json_path, md_path = os.path.join(out, "bench.json"), os.path.join(out, "bench.md")
    with open(json_path, "w") as f:
        json.dump(report, f, indent=1)
    md = tables(report)
    with open(md_path, "w") as f:
        f.write(md)
    print(md)
    print(f"bench: JSON {json_path}, Markdown {md_path}")
    if doc:
        page = doc_page(report, md, dict(run, json=json_path)).rstrip("\n") + "\n" + kept_sections(doc)
        os.makedirs(os.path.dirname(os.path.abspath(doc)), exist_ok=True)
        with open(doc, "w") as f:
            f.write(page)
        print(f"bench: docs page {doc}")
