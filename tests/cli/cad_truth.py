#!/usr/bin/env python3
"""One CAD-truth case, one input form: `meshbrep extract CASE/INPUT --crease <truth crease_deg> --json OUT`,
then `check_brep.py CASE/truth.json OUT --path PATH [--only faces]` must say ok.

cad_truth.py MESHBREP_CLI CASE_DIR INPUT volume|surface WORK_DIR [--only faces] [-- EXTRACT ARGS...]
"""
import json, os, subprocess, sys

cli, case, name, path, work = sys.argv[1:6]
rest = sys.argv[6:]
only, extra = (rest[:rest.index('--')], rest[rest.index('--') + 1:]) if '--' in rest else (rest, [])
truth = os.path.join(case, 'truth.json')
crease = json.load(open(truth))['crease_deg']
os.makedirs(work, exist_ok=True)
tag = '_'.join([os.path.basename(case.rstrip('/')), name.replace('.', '_'), path] + only[1:] + [a.strip('-') for a in extra])
out = os.path.join(work, tag + '.json')
run = subprocess.run([cli, 'extract', os.path.join(case, name), '--crease', str(crease), '--json', out] + extra,
                     capture_output=True, text=True)
sys.stdout.write(run.stdout)
sys.stderr.write(run.stderr)
if run.returncode != 0:
    sys.exit(f'meshbrep extract failed with status {run.returncode}')
checker = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools', 'check_brep.py')
check = subprocess.run([sys.executable, checker, truth, out, '--path', path] + only, capture_output=True, text=True)
sys.stdout.write(check.stdout)
sys.stderr.write(check.stderr)
sys.exit(check.returncode)
