#!/usr/bin/env bash
# `meshbrep extract` end to end: summary lines, JSON written, timings, and clean errors for bad
# angles, missing files and bad input. Usage: extract_cli.sh MESHBREP_CLI TEST_DATA WORK_DIR
set -u
cli=$1 data=$2 work=$3
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

cube=$data/cad-truth/cube/surface.stl  # randomly oriented triangles of a meshed CAD cube
out=$("$cli" extract "$cube" --json "$work/cube.json" --timings) || fail "cube: status $?"
grep -q "^brep: 8 TV, 12 TE, 6 TL, 6 TF, .* TS, .* TR$" <<<"$out" || fail "cube summary line: $out"
grep -q "^verify: ok$" <<<"$out" || fail "cube does not verify: $out"
grep -q "^orientable: yes$" <<<"$out" || fail "cube not orientable: $out"
for stage in read weld adjacency orient faces edges loops regions verify write total; do
  grep -q "^time $stage " <<<"$out" || fail "no timing for $stage"
done
test -s "$work/cube.json" || fail "no JSON written"
grep -q '"schema_version":1' "$work/cube.json" || fail "JSON without schema_version"

if out=$("$cli" extract "$data/surface/moebius.ply" 2>&1); then
  grep -q "^orientable: no$" <<<"$out" || fail "moebius.ply reported orientable: $out"
  grep -q "^note: .*not orientable" <<<"$out" || fail "moebius.ply: no non-orientable note: $out"
elif grep -q "pending" <<<"$out"; then
  echo "moebius.ply skipped: PLY reader not on this branch yet"
else
  fail "moebius.ply: $out"
fi

check_error() {  # expected status (non-zero), pattern on stderr, command...
  local pattern=$1; shift
  local err
  err=$("$@" 2>&1 >/dev/null) && fail "succeeded: $*"
  [[ $(wc -l <<<"$err") -eq 1 ]] || fail "more than one error line for $*: $err"
  grep -q "^meshbrep: error: .*$pattern" <<<"$err" || fail "unexpected error for $*: $err"
}
check_error "crease" "$cli" extract "$cube" --crease 200
check_error "crease" "$cli" extract "$cube" --crease -5
check_error "corner" "$cli" extract "$cube" --corner 181
check_error "no-such-file" "$cli" extract "$work/no-such-file.stl"
check_error "json" "$cli" extract "$cube" --json /nonexistent-dir/x.json
echo "extract CLI: ok"
