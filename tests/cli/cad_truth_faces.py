#!/usr/bin/env python3
"""CAD-truth face/edge partition from a surface STL: `meshbrep extract CASE/STL --crease <truth crease_deg>
--json OUT`, then `check_brep.py CASE/truth.json OUT --path surface --only faces` must say ok.

cad_truth_faces.py MESHBREP_CLI CASE_DIR STL_NAME WORK_DIR
"""
import json, os, subprocess, sys

cli, case, stl, work = sys.argv[1:5]
truth = os.path.join(case, 'truth.json')
crease = json.load(open(truth))['crease_deg']
os.makedirs(work, exist_ok=True)
out = os.path.join(work, os.path.basename(case.rstrip('/')) + '_' + stl.replace('.stl', '') + '.json')
run = subprocess.run([cli, 'extract', os.path.join(case, stl), '--crease', str(crease), '--json', out],
                     capture_output=True, text=True)
sys.stdout.write(run.stdout)
sys.stderr.write(run.stderr)
if run.returncode != 0:
    sys.exit(f'meshbrep extract failed with status {run.returncode}')
checker = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools', 'check_brep.py')
check = subprocess.run([sys.executable, checker, truth, out, '--path', 'surface', '--only', 'faces'],
                       capture_output=True, text=True)
sys.stdout.write(check.stdout)
sys.stderr.write(check.stderr)
sys.exit(check.returncode)
