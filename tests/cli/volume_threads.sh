#!/usr/bin/env bash
# `meshbrep extract --threads 1` and `--threads 2` write the same bytes: JSON, MSH (ASCII
# and binary) and VTU with the cells, on volume meshes big enough that every threaded stage of the
# volume path cuts them into two chunks (more than 2 x 16384 cells, 2 x 65536 cell faces and
# 2 x 2048 surface faces; see kMinCells, kMinKeys and kMinFaces in src/input/boundary.cpp). indheat.msh:
# 38239 tets with tagged facets (7451 MFs, sheets); as1-tu-203_assembly.msh: 43924 tets (17528 MFs).
# Usage: volume_threads.sh MESHBREP_CLI TEST_DATA WORK_DIR
set -u
cli=$1 data=$2 work=$3
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
for mesh in indheat.msh as1-tu-203_assembly.msh; do
  for t in 1 2; do
    "$cli" extract "$data/volume/$mesh" --threads $t --json "$work/$mesh.$t.json" --vtu "$work/$mesh.$t.vtu" \
      --vtu-volume > "$work/$mesh.$t.out" || fail "$mesh --threads $t: status $?"
    "$cli" extract "$data/volume/$mesh" --threads $t --msh "$work/$mesh.$t.msh" > /dev/null || fail "$mesh msh: status $?"
    "$cli" extract "$data/volume/$mesh" --threads $t --msh "$work/$mesh.$t.bin.msh" --binary > /dev/null ||
      fail "$mesh binary msh: status $?"
  done
  grep -q "^verify: ok$" "$work/$mesh.1.out" || fail "$mesh does not verify"
  for ext in json vtu msh bin.msh out; do
    test -s "$work/$mesh.1.$ext" || fail "$mesh: no .$ext written"
    cmp "$work/$mesh.1.$ext" "$work/$mesh.2.$ext" || fail "$mesh: .$ext differs between 1 and 2 threads"
  done
done
echo "volume_threads: ok"
