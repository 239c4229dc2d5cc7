#!/usr/bin/env bash
# `pip install .` from the repository into a fresh virtual environment (offline: the system's
# setuptools, --no-build-isolation), reusing the configured build folder BUILD; the installed
# module imports outside the source tree, carries its stubs, and extracts a BRep.
# Usage: pip_install.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$1 build=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
(cd "$src" && MESHBREP_BUILD_DIR="$build" "$work/venv/bin/pip" install --no-build-isolation --no-deps -q \
  --target "$work/site" . 2>&1 | grep -v "^$" || true)
test -f "$work/site/meshbrep.pyi" || { echo "FAIL: no meshbrep.pyi installed"; exit 1; }
cd "$work" && PYTHONPATH="$work/site" "$work/venv/bin/python" - "$src/tests/data/volume/t5.msh" <<'PY'
import sys, meshbrep
assert meshbrep.__file__.startswith(sys.path[1]) or "site" in meshbrep.__file__, meshbrep.__file__
b = meshbrep.extract(sys.argv[1])
assert b.summary["tr"] == 6, b.summary
print("pip install: ok,", meshbrep.__file__)
PY
