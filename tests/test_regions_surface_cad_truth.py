#!/usr/bin/env python3
"""CAD truth, regions and shells from a surface alone: `meshbrep extract CASE/STL --crease <truth
crease_deg> --json OUT`, then `check_brep.py CASE/truth.json OUT --path surface` (faces, edges,
regions, shells, volumes) must say ok.

test_regions_surface_cad_truth.py MESHBREP_CLI CHECK_BREP CASE_DIR STL_NAME WORK_DIR
"""
import json, os, subprocess, sys

cli, checker, case, stl, work = sys.argv[1:6]
truth = os.path.join(case, 'truth.json')
crease = json.load(open(truth))['crease_deg']
os.makedirs(work, exist_ok=True)
out = os.path.join(work, os.path.basename(case.rstrip('/')) + '_' + stl.replace('.stl', '') + '_regions.json')
run = subprocess.run([cli, 'extract', os.path.join(case, stl), '--crease', str(crease), '--json', out],
                     capture_output=True, text=True)
sys.stdout.write(run.stdout)
sys.stderr.write(run.stderr)
if run.returncode != 0:
    sys.exit(f'meshbrep extract failed with status {run.returncode}')
check = subprocess.run([sys.executable, checker, truth, out, '--path', 'surface'], capture_output=True, text=True)
sys.stdout.write(check.stdout)
sys.stderr.write(check.stderr)
sys.exit(check.returncode)
