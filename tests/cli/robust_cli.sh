#!/usr/bin/env bash
# Robustness through the CLI. (1) `extract` and `info` print what was dropped and why, and the balance
# lines, for a surface and a volume file built here with one drop of each kind. (2) Every malformed
# fixture under tests/data/bad fails with status 1, one `meshbrep: error: FILE...` line, in well
# under a second. Usage: robust_cli.sh MESHBREP DATA_DIR WORK_DIR
set -euo pipefail
cli=$1 data=$2 work=$3
mkdir -p "$work"
fail=0
expect() {  # expect FILE TEXT: FILE has a line containing TEXT
  grep -qF -- "$2" "$1" || { echo "FAIL: $1 lacks: $2"; fail=1; }
}

# (1a) A unit cube (12 triangles) with: vertex 10 a coincident copy of vertex 1 (welded), used by one
# cube triangle; the zero-area triangle 1 9 2 (9 is the midpoint of edge 1-2, then unused); 1 10 2,
# which repeats corner 1 once welded; and a reversed copy of the first triangle (duplicate).
# 15 input triangles = 12 on TFs + 2 degenerate + 1 duplicate.
cat > "$work/drops.obj" <<'EOF'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
v 0.5 0 0
v 0 0 0
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
f 1 9 2
f 1 10 2
f 1 2 3
EOF
sed -i 's/^f 4 1 5$/f 4 10 5/' "$work/drops.obj"
"$cli" extract -v "$work/drops.obj" > "$work/drops_extract.out"
for out in "$work/drops_extract.out"; do
  expect "$out" "verify: ok"
  expect "$out" "note: weld: 1 of 10 points merged with coincident ones"
  expect "$out" "note: weld: 2 degenerate triangles dropped (zero area or repeated vertex)"
  expect "$out" "note: weld: 1 duplicate triangles merged"
  expect "$out" "note: weld: 1 points used by no triangle removed"
  expect "$out" "note: balance: 15 input triangles (n - 2 per n-gon) = 12 on TFs + 2 dropped as degenerate"
  expect "$out" "+ 1 dropped as duplicates"
done
"$cli" info "$work/drops.obj" > "$work/drops_info.out"
expect "$work/drops_info.out" "degenerate (repeated corner or zero area, dropped): 2 triangles"
expect "$work/drops_info.out" "duplicate (same three vertices as an earlier one, merged): 1 triangles"
expect "$work/drops_info.out" "note: balance: 15 input triangles (n - 2 per n-gon) = 12 on TFs"

# (1b) Tets (Medit, 1-based): T1 = A B C D and T2 = B C D E of tag 1 share B C D, T3 = A B C F of tag
# 2 shares A B C with T1; cell 4 repeats T1 (dropped); cell 5 is flat (H I J K in z = 0); node G is
# used by no cell. Triangles: B C D (between two tag-1 cells: a sheet, which parts them into two TRs), A B D (boundary), A B E (no
# cell face), C B D (repeats the first). Cell faces: 5 x 4 = 20 = 12 boundary + 2 x 1 interface +
# 2 x 1 sheet + 4 of the dropped copy; facets: 4 = 2 on TFs + 1 unmatched + 1 repeated.
cat > "$work/drops.mesh" <<'EOF'
MeshVersionFormatted 2
Dimension 3
Vertices
11
0 0 0 0
1 0 0 0
0 1 0 0
0 0 1 0
1 1 1 0
0.3 0.3 -1 0
5 5 5 0
3 0 0 0
4 0 0 0
3 1 0 0
4 1 0 0
Tetrahedra
5
1 2 3 4 1
2 3 4 5 1
1 2 3 6 2
1 2 3 4 1
8 9 10 11 3
Triangles
4
2 3 4 5
1 2 4 6
1 2 5 7
3 2 4 8
End
EOF
"$cli" extract -v "$work/drops.mesh" > "$work/drops_mesh_extract.out"
"$cli" info "$work/drops.mesh" > "$work/drops_mesh_info.out"
for out in "$work/drops_mesh_extract.out" "$work/drops_mesh_info.out"; do
  expect "$out" "note: boundary: 1 duplicated cells (same nodes as an earlier cell) were dropped: cells 3"
  expect "$out" "note: boundary: 1 degenerate cells (zero volume): cells 4"
  expect "$out" "note: boundary: 1 nodes are used by no cell and were left out: nodes 6"
  expect "$out" "note: boundary: 1 tagged facets match no cell face and were ignored: facets 2"
  expect "$out" "note: boundary: 1 tagged facets repeat another facet (the first one's tag is kept, the repeats dropped): facets 3"
  expect "$out" "note: boundary: 1 triangles of tagged facets lie between two cells of the same tag (neither boundary nor interface): kept as sheets"
  expect "$out" "note: balance: 20 cell-face triangles (a quad counts two) = 12 on the boundary + 2 x 1 on interfaces + 2 x 1 on sheets + 2 x 0 inside regions + 4 of dropped duplicate cells; 14 on TFs"
  expect "$out" "note: balance: 4 tagged facets = 2 on TFs + 1 dropped (match no cell face) + 1 dropped (repeat another facet)"
  expect "$out" "note: balance: 5 cells, 5 in one TR each (1 dropped duplicates in the TR of their copy)"
done
expect "$work/drops_mesh_extract.out" "verify: ok"
# T1 and T2 (parted by the sheet), T3, the flat cell: 4 TRs; T3 is inverted (F is below A B C)
expect "$work/drops_mesh_extract.out" " TS, 4 TR"
expect "$work/drops_mesh_extract.out" "note: boundary: 1 inverted cells (negative volume; orientation taken from the geometry, volume counted positive): cells 2"
expect "$work/drops_mesh_info.out" "Verified: ok"

# (1c) cow.obj: closed, orientable, one pinched vertex (chi = 1): the genus is undefined because
# 2 - chi - b is odd, not because the shell were not orientable.
"$cli" info "$data/surface/cow.obj" > "$work/cow_info.out"
expect "$work/cow_info.out" "Components: 1, orientable"
expect "$work/cow_info.out" "Genus [= (2 - chi - b) / 2]: undefined (2 - chi - b = 1 is odd or negative: not a manifold, e.g. a pinched vertex)"

# (2) Malformed fixtures: status 1, the error line names the file, well under a second each (wall
# time of the whole process, so with its start-up).
for f in "$data"/bad/*/*; do
  case $f in *.py | *.md) continue ;; esac
  start=$(date +%s%N)
  set +e
  "$cli" extract "$f" > /dev/null 2> "$work/bad.err"
  rc=$?
  set -e
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  [[ $rc -eq 1 ]] || { echo "FAIL: $f: status $rc"; fail=1; }
  grep -q "^meshbrep: error: .*$(basename "$f" | cut -d. -f1)" "$work/bad.err" || { echo "FAIL: $f: $(cat "$work/bad.err")"; fail=1; }
  (( ms < 1000 )) || { echo "FAIL: $f took $ms ms"; fail=1; }
done
# (3) A surface whose every triangle is degenerate is an error, not an empty BRep; a gzip file cut
# short says so.
printf 'solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 2 0 0\nendloop\nendfacet\n'\
'facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid a\n' > "$work/all_degenerate.stl"
gzip -c "$data/volume/3d_test_cube_two_materials.inp" | head -c 200 > "$work/cut.inp.gz"
for c in "all_degenerate.stl|nothing left after dropping 2 degenerate triangles" "cut.inp.gz|the gzip stream ended early"; do
  f=${c%%|*} what=${c#*|}
  set +e
  "$cli" extract "$work/$f" > /dev/null 2> "$work/bad.err"
  rc=$?
  set -e
  [[ $rc -eq 1 ]] || { echo "FAIL: $f: status $rc"; fail=1; }
  expect "$work/bad.err" "meshbrep: error: $work/$f: $what"
done
exit $fail
