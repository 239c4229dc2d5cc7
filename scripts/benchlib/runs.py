"""The benchmark's runs: meshbrep (extract, remesh), the floor programs and Gmsh, each a subprocess
timed from outside (wall seconds, peak resident memory by /usr/bin/time) and by its own report lines
(per-stage seconds), repeated for medians.

A measurement keeps every run: a dict of its figures, or {"timeout": True} when it was killed
after --timeout seconds, or {"error": output} when it failed (which ends that measurement; the
benchmark goes on with the next).
"""
import json
import math
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time

from . import ENTRY

# The stages `meshbrep extract --timings` reports, in its order. "order" is there on polygon input
# in Morton order (the default), not with --order input; a volume never has it (its table column
# stays aligned and empty).
SURFACE_STAGES = ["read", "order", "weld", "adjacency", "orient", "faces", "edges", "loops", "regions", "verify", "write"]
VOLUME_STAGES = ["read", "order", "boundary", "adjacency", "orient", "faces", "edges", "loops", "regions", "verify", "write"]

MAX_RUNS = 50  # --min-seconds never asks for more runs than this
HAVE_TIME = os.access("/usr/bin/time", os.X_OK)
# How peak memory is measured, as the report names it.
PEAK_MEMORY = "/usr/bin/time %M" if HAVE_TIME else "getrusage(RUSAGE_CHILDREN) ru_maxrss"


# ------------------------------------------------------------------------------ processes

def run_measured(cmd, timeout):
    """Runs CMD under /usr/bin/time (peak RSS), in its own process group, killed after TIMEOUT s.
    Returns dict(rc, stdout, stderr, seconds, peak_mb, timeout)."""
    with tempfile.NamedTemporaryFile("r", suffix=".time", delete=False) as tf:
        tpath = tf.name
    full = (["/usr/bin/time", "-f", "%M", "-o", tpath] if HAVE_TIME else []) + cmd
    t0 = time.perf_counter()
    before = _children_maxrss()
    p = subprocess.Popen(full, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        out, err = p.communicate(timeout=timeout)
        timed_out = False
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, err = p.communicate()
        timed_out = True
    seconds = time.perf_counter() - t0
    peak = None
    if HAVE_TIME:
        try:
            with open(tpath) as f:
                lines = [l for l in f.read().split() if l.isdigit()]
            peak = int(lines[-1]) / 1024 if lines else None
        except OSError:
            pass
    else:  # ru_maxrss of all children so far: only an upper bound once a bigger child has run
        after = _children_maxrss()
        peak = after / 1024 if after > before else None
    os.unlink(tpath)
    return {"rc": p.returncode, "stdout": out, "stderr": err, "seconds": seconds, "peak_mb": peak, "timeout": timed_out}


def _children_maxrss():
    import resource
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss


def have_gmsh(py):
    try:
        return subprocess.run([py, "-c", "import gmsh"], capture_output=True, timeout=60).returncode == 0
    except (OSError, subprocess.TimeoutExpired):
        return False


def gmsh_version(py):
    """The version of the gmsh module under the Python PY, or None."""
    try:
        p = subprocess.run([py, "-c", "import gmsh; print(gmsh.__version__)"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return None
    if p.returncode != 0:
        return None
    return p.stdout.strip() or None


def call_worker(py, name, args, timeout):
    """Runs the Gmsh worker NAME (scripts/bench _worker NAME ARGS) under the Python PY: its result,
    with its peak memory; {"timeout": True, ...} when killed after TIMEOUT s, RuntimeError when it fails."""
    r = run_measured([py, ENTRY, "_worker", name, json.dumps(args)], timeout)
    if r["timeout"]:
        return {"timeout": True, "peak_mb": r["peak_mb"], "seconds": r["seconds"]}
    if r["rc"] != 0:
        raise RuntimeError(f"gmsh worker {name} failed:\n{r['stderr'][-3000:]}")
    res = json.loads(r["stdout"].strip().splitlines()[-1])
    res["peak_mb"] = r["peak_mb"]
    return res


def worker_gmsh_compare(args):
    """Gmsh's own BRep from a mesh: STL -> classifySurfaces + createGeometry; MSH -> createTopology."""
    t0 = time.perf_counter()
    import gmsh
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    r = {"import": time.perf_counter() - t0}
    t = time.perf_counter()
    gmsh.merge(args["path"])
    r["read"] = time.perf_counter() - t
    t = time.perf_counter()
    if args["path"].endswith(".stl"):
        gmsh.model.mesh.classifySurfaces(40 * math.pi / 180, True, True)
        r["classifySurfaces"] = time.perf_counter() - t
        t = time.perf_counter()
        gmsh.model.mesh.createGeometry()
        r["createGeometry"] = time.perf_counter() - t
    else:
        gmsh.model.mesh.createTopology()
        r["createTopology"] = time.perf_counter() - t
    r["total"] = sum(v for k, v in r.items() if k != "import")
    r["entities"] = [len(gmsh.model.getEntities(d)) for d in range(4)]
    gmsh.finalize()
    return r


# ------------------------------------------------------------------------------ report lines

def parse_extract(out):
    stages = {m.group(1): float(m.group(2)) for m in re.finditer(r"^time (\S+) +([\d.]+) s$", out, re.M)}
    m = re.search(r"^mesh: (\d+) vertices, (\d+) edges, (\d+) triangles", out, re.M)
    b = re.search(r"^brep: (\d+) TV, (\d+) TE, (\d+) TL, (\d+) TF, (\d+) TS, (\d+) TR", out, re.M)
    return {"stages": stages,
            "mesh": dict(zip(["vertices", "edges", "triangles"], map(int, m.groups()))) if m else {},
            "brep": dict(zip(["TV", "TE", "TL", "TF", "TS", "TR"], map(int, b.groups()))) if b else {},
            "verify": (re.search(r"^verify: (.*)$", out, re.M) or [None, "?"])[1]}


def parse_floor(out):
    return {m.group(1): float(m.group(2)) for m in re.finditer(r"^time (\S+) +([\d.]+) s", out, re.M)}


def without_write(stages):
    """Extract's total seconds less its write stage: what the floor and Gmsh are compared with."""
    return stages.get("total", 0) - stages.get("write", 0)


def parse_remesh(out):
    r = {}
    m = re.search(r"^output: .*?: (\d+) points, (\d+) tets, (\d+) triangles", out, re.M)
    r["tets"], r["triangles"] = int(m.group(2)), int(m.group(3))
    m = re.search(r"^time: plc ([\d.]+) s, checks ([\d.]+) s \(and ([\d.]+) s beside TetGen\), transfer ([\d.]+) s, "
                  r"verify ([\d.]+) s, write ([\d.]+) s[^:]*: ([\d.]+) s around TetGen's ([\d.]+) s", out, re.M)
    keys = ["plc", "checks", "checks_beside", "transfer", "verify", "write", "around", "tetgen"]
    r.update({"wall_" + k: float(v) for k, v in zip(keys, m.groups())})
    m = re.search(r"^cpu: TetGen ([\d.]+) s; meshbrep around it ([\d.]+) s \([\d.]+%: plc ([\d.]+), checks ([\d.]+), "
                  r"transfer ([\d.]+), verify ([\d.]+), write ([\d.]+)\)", out, re.M)
    keys = ["tetgen", "around", "plc", "checks", "transfer", "verify", "write"]
    r.update({"cpu_" + k: float(v) for k, v in zip(keys, m.groups())})
    return r


def median_or_none(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


# ------------------------------------------------------------------------------ timed runs

def more_runs(done, seconds, runs, min_seconds):
    """Whether to time another run after DONE runs that took SECONDS in all: until RUNS, then until
    MIN_SECONDS is reached (at most MAX_RUNS)."""
    return done < runs or (seconds < min_seconds and done < MAX_RUNS)


def timed_runs(what, cmd, record, seconds_of, runs, timeout, warmup=0, min_seconds=0):
    """WARMUP untimed runs of CMD (their outcome shows in the timed ones), then timed runs as long as
    more_runs asks, each kept as RECORD(measurement) and counting SECONDS_OF(record) towards
    MIN_SECONDS; a timeout or a failure ends them, kept as {"timeout": True} or {"error": output}."""
    for _ in range(warmup):
        run_measured(cmd, timeout)
    out = []
    while more_runs(len(out), sum(seconds_of(x) for x in out), runs, min_seconds):
        m = run_measured(cmd, timeout)
        if m["timeout"]:
            out.append({"timeout": True})
            break
        if m["rc"] != 0:  # recorded (a long run goes on with the other inputs)
            print(f"bench: {what} {' '.join(cmd)} failed:\n{m['stdout']}{m['stderr']}", file=sys.stderr)
            out.append({"error": (m["stdout"] + m["stderr"])[-2000:]})
            break
        out.append(record(m))
    return out


def measure_floor(cmd, runs, timeout, warmup=0, min_seconds=0):
    """Runs of a floor program (see timed_runs): medians of its total and peak memory, every run kept."""
    fruns = timed_runs("floor", cmd, lambda m: {"stages": parse_floor(m["stdout"]), "peak_mb": m["peak_mb"]},
                       lambda x: x["stages"].get("total", 0), runs, timeout, warmup, min_seconds)
    fok = [x for x in fruns if "stages" in x]
    floor = {"program": " ".join([os.path.basename(cmd[0])] + cmd[2:]), "runs": fruns,
             "timeout": any(x.get("timeout") for x in fruns),
             "error": next((x["error"] for x in fruns if x.get("error")), None),
             "total": median_or_none(x["stages"].get("total") for x in fok),
             "peak_mb": median_or_none(x["peak_mb"] for x in fok)}
    if fok:
        floor["stages"] = {s: median_or_none(x["stages"].get(s) for x in fok) for s in fok[0]["stages"]}
    return floor


# ------------------------------------------------------------------------------ one input

def _extract_record(m):
    e = parse_extract(m["stdout"])
    e["peak_mb"], e["wall"] = m["peak_mb"], m["seconds"]  # wall: the process, start to exit
    return e


def _extract_seconds(x):
    return without_write(x["stages"])


def measure_extract(meshbrep, inp, work, runs, timeout, warmup, min_seconds, threads):
    """`meshbrep extract --timings` on the input INP (a dict of inputs.prepare_inputs), its BRep
    JSON written into WORK: on one thread (see timed_runs), the medians per stage, of the total, of
    the total without the write stage, peak memory and wall time, the fastest run, the BRep's
    counts; then RUNS times on THREADS threads (none when THREADS is 1) for the speedup."""
    stages = SURFACE_STAGES if inp["kind"] == "surface" else VOLUME_STAGES
    extract = ([meshbrep, "extract", inp["path"], "--timings", "--json", os.path.join(work, "brep.json")]
               + inp.get("args", []))
    runs_1 = timed_runs("meshbrep extract", extract + ["--threads", "1"], _extract_record, _extract_seconds,
                        runs, timeout, warmup, min_seconds)
    ok = [x for x in runs_1 if "stages" in x]
    ext = {"runs": runs_1, "timeout": any(x.get("timeout") for x in runs_1),
           "error": next((x["error"] for x in runs_1 if x.get("error")), None)}
    if ok:
        ext["stages"] = {s: median_or_none(x["stages"].get(s) for x in ok) for s in stages}
        ext["other_stages"] = sorted({s for x in ok for s in x["stages"]} - set(stages) - {"total"})
        ext["total"] = median_or_none(x["stages"].get("total") for x in ok)
        ext["total_without_write"] = median_or_none(without_write(x["stages"]) for x in ok)
        # the fastest run too: on a noisy machine, interference only ever adds time
        ext["min_without_write"] = min(without_write(x["stages"]) for x in ok)
        ext["peak_mb"] = median_or_none(x["peak_mb"] for x in ok)
        ext["wall"] = median_or_none(x["wall"] for x in ok)
        ext["brep"], ext["mesh"], ext["verify"] = ok[0]["brep"], ok[0]["mesh"], ok[0]["verify"]
    # the same on more threads: the speedup (the output is the same, tests/cli/threads_identical.py);
    # kept only when every run succeeded
    if threads > 1 and ok:
        runs_n = [_extract_seconds(x) for x in timed_runs("meshbrep extract", extract + ["--threads", str(threads)],
                                                          _extract_record, _extract_seconds, runs, timeout)
                  if "stages" in x]
        if len(runs_n) == runs:
            ext["threads"] = {"count": threads, "runs": runs_n, "total_without_write": statistics.median(runs_n),
                              "speedup": ext["total_without_write"] / statistics.median(runs_n)}
    return ext


def measure_floors(exe, inp, runs, timeout, warmup, min_seconds):
    """The two floor programs on INP (EXE: program name -> path), as measure_floor gives them: the
    floor, reading with the CLI's heap set-up (the "x floor" ratios), and the naive program the
    targets are set against, with glibc's default heap (surfaces: a std::unordered_map weld and a
    std::sort of the bare edge keys; volumes: the floor itself, which std::sorts the face keys)."""
    surface = inp["kind"] == "surface"
    cmd = ([exe["meshbrep_bench_surface"], inp["path"]] if surface
           else [exe["meshbrep_bench_volume"], inp["path"], "1", "--floor-only"])
    floor = measure_floor(cmd, runs, timeout, warmup, min_seconds)
    naive = measure_floor(cmd + ["--naive" if surface else "--default-heap"], runs, timeout, warmup, min_seconds)
    return floor, naive


def ratio_to(ext, other):
    """Extract's median total without its write stage over OTHER's median total, None when either
    is missing (a failed or timed-out measurement)."""
    if ext.get("total_without_write") and other["total"]:
        return ext["total_without_write"] / other["total"]
    return None


def load_json(path):
    """The JSON object in PATH, {} when there is none (or it does not parse)."""
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def measure_gmsh(py, path, runs, timeout, cache, cache_path, rerun=False):
    """Gmsh's BRep of the mesh at PATH (worker_gmsh_compare under the Python PY), RUNS times, each
    killed after TIMEOUT s: the medians of its total and peak memory, per stage, its entity counts.
    Gmsh's figures do not depend on meshbrep, so they are kept in CACHE (saved to CACHE_PATH) per
    input file (name, size, mtime), run count and timeout, and measured again only with RERUN.
    Returns the figures and whether they came from the cache."""
    st = os.stat(path)
    ckey = f"{os.path.basename(path)}:{st.st_size}:{int(st.st_mtime)}:{runs}:{timeout:g}"
    gruns = None if rerun else cache.get(ckey)
    from_cache = gruns is not None
    if not from_cache:
        gruns = []
        for _ in range(runs):
            try:
                g = call_worker(py, "gmsh-compare", {"path": path}, timeout)
            except RuntimeError as err:
                g = {"error": str(err)[-500:]}
            gruns.append(g)
            if g.get("timeout") or g.get("error"):
                break
        cache[ckey] = gruns
        with open(cache_path, "w") as f:
            json.dump(cache, f, indent=1)
    else:
        print(f"bench: Gmsh figures for {os.path.basename(path)} from {cache_path}", flush=True)
    gok = [g for g in gruns if not g.get("timeout") and not g.get("error")]
    gm = {"runs": gruns, "timeout": any(g.get("timeout") for g in gruns),
          "error": next((g["error"] for g in gruns if g.get("error")), None),
          "total": median_or_none(g["total"] for g in gok), "peak_mb": median_or_none(g["peak_mb"] for g in gok)}
    if gok:
        gm["stages"] = {k: median_or_none(g[k] for g in gok) for k in gok[0]
                        if k not in ("total", "entities", "peak_mb")}
        gm["entities"] = gok[0]["entities"]
    elif gm["timeout"]:
        gm["peak_mb"] = gruns[-1].get("peak_mb")
    return gm, from_cache


def measure_remesh(meshbrep, path, opts, work, runs, timeout):
    """`meshbrep remesh PATH OPTS`, its output written into WORK, RUNS times (a timeout or a failure
    ends them): the medians of TetGen's and meshbrep's wall and CPU times, of the output's tets and
    of peak memory, and of meshbrep's time around TetGen over TetGen's."""
    rruns = []
    for _ in range(runs):
        m = run_measured([meshbrep, "remesh", path, "-o", os.path.join(work, "remesh.msh")] + opts, timeout)
        if m["timeout"]:
            rruns.append({"timeout": True})
            break
        if m["rc"] != 0:
            rruns.append({"error": (m["stdout"] + m["stderr"])[-1000:]})
            break
        x = parse_remesh(m["stdout"])
        x["peak_mb"] = m["peak_mb"]
        rruns.append(x)
    rok = [x for x in rruns if "wall_tetgen" in x]
    rem = {"options": opts, "runs": rruns, "timeout": any(x.get("timeout") for x in rruns),
           "error": next((x["error"] for x in rruns if x.get("error")), None)}
    if rok:
        for k in ("tets", "wall_tetgen", "wall_around", "cpu_tetgen", "cpu_around", "peak_mb",
                  "wall_plc", "wall_checks", "wall_transfer", "wall_verify", "wall_write"):
            rem[k] = median_or_none(x[k] for x in rok)
        rem["ratio_around_to_tetgen"] = median_or_none(x["wall_around"] / x["wall_tetgen"] for x in rok if x["wall_tetgen"])
    return rem
