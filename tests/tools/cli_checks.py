"""What the CLI tests share: running the meshbrep CLI, and a record of the checks that failed."""
import subprocess
import sys
import time


class Checks:
    """Checks by name; a failed one is printed when it fails (a passed one too when verbose), and
    finish() prints the count and exits with status 1 when any failed."""

    def __init__(self, verbose=False):
        self.verbose = verbose
        self.failures = []

    def that(self, ok, what, detail=""):
        if self.verbose or not ok:
            print(("ok  " if ok else "FAIL") + f" {what}" + (f": {detail}" if detail else ""), flush=True)
        if not ok:
            self.failures.append(what)
        return ok

    def finish(self, passed):
        print(f"{len(self.failures)} failed" if self.failures else passed)
        sys.exit(1 if self.failures else 0)


def run_cli(cli, *args, timeout=None, echo_failure=False):
    """The CLI run with these arguments (str() of each): the CompletedProcess and its seconds."""
    t = time.monotonic()
    r = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=timeout)
    dt = time.monotonic() - t
    if echo_failure and r.returncode != 0:
        print(f'{" ".join(map(str, args))}: status {r.returncode}\n{r.stdout}{r.stderr}', flush=True)
    return r, dt


def extract_json(cli, checks, path, out):
    """`meshbrep extract PATH --json OUT`, checked; the parsed JSON, or None when it failed."""
    import json
    import os
    r, _ = run_cli(cli, "extract", path, "--json", out)
    if not checks.that(r.returncode == 0, f"extract {os.path.basename(path)}", r.stderr.strip()):
        return None
    with open(out) as f:
        return json.load(f)
