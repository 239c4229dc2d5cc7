#!/bin/sh
# One cad-truth case through the volume path: `meshbrep extract` of its volume.msh and volume.mesh
# must pass check_brep.py against its truth.json (same TF/TE partitions, tags, volumes, shells).
# usage: test_volume_cad_truth.sh MESHBREP PYTHON CHECK_BREP CASE_DIR OUT_DIR
set -eu
cli=$1 python=$2 check=$3 case=$4 out=$5
name=$(basename "$case")
mkdir -p "$out"
for ext in msh mesh; do
    "$cli" extract "$case/volume.$ext" --json "$out/$name-$ext.json" > "$out/$name-$ext.txt"
    "$python" "$check" "$case/truth.json" "$out/$name-$ext.json" --path volume
done
