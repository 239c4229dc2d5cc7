#!/usr/bin/env python3
"""What every command does for its user, through the CLI:
- a mistyped option is status 2 with one line that names it and the closest option of the command;
- -q prints nothing on stdout (extract, remesh), the default leaves out the balance notes, -v prints them (before or
  after the command);
- extract without an output says that nothing was written and how to write;
- every command's --help has examples, every option its --help lists is in docs/cli.md, and every
  option the README's command sections name is one a command has.

Usage: cli_usage.py MESHBREP_CLI TESTS_DATA_DIR DOCS_DIR
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402

CLI, DATA, DOCS = sys.argv[1], sys.argv[2], sys.argv[3]
checks = Checks(verbose=True)
t5 = os.path.join(DATA, "volume", "t5.msh")

for cmd, typo, meant in (("extract", "--jsn", "--json"), ("extract", "--cres", "--crease"),
                         ("info", "--formt", "--format"), ("remesh", "--qualty", "--quality")):
    r, _ = run_cli(CLI, cmd, t5, typo, "1", "-o", "/dev/null")
    lines = r.stderr.strip().splitlines()
    checks.that(r.returncode == 2 and len(lines) == 1 and f"unknown option {typo} (did you mean {meant}?)" in lines[0],
                f"{cmd} {typo}: status 2, one line suggesting {meant}", r.stderr.strip())

r, _ = run_cli(CLI, "extract", t5, "-q")
checks.that(r.returncode == 0 and r.stdout == "", "extract -q: nothing on stdout", r.stdout[:200])
r, _ = run_cli(CLI, "remesh", t5, "-o", os.path.join(os.environ.get("TMPDIR", "/tmp"), f"cli_usage_{os.getpid()}.msh"), "-q")
checks.that(r.returncode == 0 and r.stdout == "", "remesh -q: nothing on stdout", r.stdout[:200] + r.stderr[:200])
r, _ = run_cli(CLI, "extract", t5)
checks.that("note: balance" not in r.stdout, "extract: no balance notes by default")
checks.that("wrote nothing: give --json F" in r.stdout, "extract without an output says nothing was written")
for args in (("-v", "extract", t5), ("extract", t5, "--verbose")):
    r, _ = run_cli(CLI, *args)
    checks.that(r.stdout.count("note: balance:") == 2, f"{' '.join(args[:2])}: the two balance notes of a volume mesh")

cli_md = open(os.path.join(DOCS, "cli.md")).read()
r, _ = run_cli(CLI, "--help")
commands = re.findall(r"^  (\w+) {2,}", r.stdout.split("Subcommands:")[1], re.M)
checks.that({"info", "extract", "remesh"} <= set(commands), "meshbrep --help lists the commands", str(commands))
for cmd in commands:
    r, _ = run_cli(CLI, cmd, "--help")
    checks.that("Examples:" in r.stdout and f"meshbrep {cmd} " in r.stdout.split("Examples:")[-1],
                f"{cmd} --help has examples")
    options = sorted(set(re.findall(r"(--[a-z][a-z0-9-]+)", r.stdout.split("Examples:")[0])) - {"--help"})
    missing = [o for o in options if f"`{o}" not in cli_md]
    checks.that(not missing, f"every option of {cmd} --help is in docs/cli.md", f"missing {missing}")
readme = open(os.path.join(DOCS, "..", "README.md")).read()
section = readme[readme.index("## Quick start"):readme.index("## Formats")]
named = set(re.findall(r"`(--[a-z][a-z0-9-]+)", section))
known = set()
for cmd in commands:
    r, _ = run_cli(CLI, cmd, "--help")
    known |= set(re.findall(r"(--[a-z][a-z0-9-]+)", r.stdout))
checks.that(named and not (named - known), "every option the README names exists", f"unknown {sorted(named - known)}")
checks.finish("all usage checks passed")
