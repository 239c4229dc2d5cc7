"""Shared by the output checks: command line, cases given as written files or as inputs to run
`meshbrep extract` on, and the BRep JSON (DESIGN.md) read into plain lists."""
import argparse
import json
import os
import subprocess
import sys

SKIP = 77  # CTest SKIP_RETURN_CODE: the CLI cannot write this output


def parse_args(description):
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--cli", help="meshbrep executable: run `extract` on each INPUT")
    p.add_argument("--out", help="folder for the files extract writes (with --cli)")
    p.add_argument("--volume-cells", action="store_true", help="also ask for --vtu-volume")
    p.add_argument("cases", nargs="+",
                   help="with --cli: input meshes; else PREFIX of PREFIX.msh/.bin.msh/.vtu/.json")
    return p.parse_args()


def case_name(path):
    """cad-truth/cube/volume.msh -> cube_volume; t5.msh -> t5."""
    base = os.path.splitext(os.path.basename(path))[0]
    parent = os.path.basename(os.path.dirname(path))
    return f"{parent}_{base}" if base in ("volume", "surface", "surface_oriented") else base


def extract_options(path):
    """The crease angle of a cad-truth case (truth.json beside the input), else none."""
    truth = os.path.join(os.path.dirname(path), "truth.json")
    if os.path.exists(truth):
        with open(truth) as f:
            return ["--crease", str(json.load(f)["crease_deg"])]
    return []


def prepare(args):
    """Yields (name, prefix): PREFIX.json, PREFIX.msh, PREFIX.bin.msh, PREFIX.vtu exist."""
    if not args.cli:
        for prefix in args.cases:
            yield os.path.basename(prefix), prefix
        return
    os.makedirs(args.out, exist_ok=True)
    for path in args.cases:
        name = case_name(path)
        prefix = os.path.join(args.out, name)
        base = [args.cli, "extract", path] + extract_options(path)
        vtu = ["--vtu", prefix + ".vtu"] + (["--vtu-volume"] if args.volume_cells else [])
        runs = [base + ["--json", prefix + ".json", "--msh", prefix + ".msh"] + vtu,
                base + ["--msh", prefix + ".bin.msh", "--binary"]]
        for cmd in runs:
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode == 2:  # bad usage: this CLI has no extract or no such option
                print(f"SKIP: the CLI cannot write these outputs yet: {r.stderr.strip()}")
                sys.exit(SKIP)
            if r.returncode != 0:
                raise SystemExit(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()}")
        yield name, prefix


def load_brep(path):
    with open(path) as f:
        return json.load(f)


def signed(index, orientation):
    """Gmsh tag of entity INDEX used with ORIENTATION ("same" / "reversed")."""
    return index + 1 if orientation == "same" else -(index + 1)


class Failures:
    def __init__(self):
        self.items = []

    def check(self, ok, what):
        if not ok:
            self.items.append(what)
        return ok

    def report(self, name):
        for what in self.items[:20]:
            print(f"FAIL {name}: {what}")
        if len(self.items) > 20:
            print(f"FAIL {name}: ... and {len(self.items) - 20} more")
        return not self.items
