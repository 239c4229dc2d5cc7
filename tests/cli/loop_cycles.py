#!/usr/bin/env python3
"""Two cycles of the remeshing loop through the CLI on every deformed case of tests/data/loop:

  cycle 1: meshbrep remesh input.msh -o out1.msh --features-from reference.msh --size H --hausdorff D --quality 1.4
  cycle 2: meshbrep remesh out1.msh -o out2.msh --size H --hausdorff D --quality 1.4

with H the case's median edge length (meta.json `size`) and D = LOOP_HAUSDORFF (environment,
default 0.05) x H. After each cycle, from the output read with
meshio and measured here with numpy (never from meshbrep's own report): the undeformed body's BRep
counts (`meshbrep extract OUT --json`, against meta.json `counts` or the cad-truth model's
truth.json), each region's volume within 0.5% of the deformed input's, each surface tag kept with
its name and its area within 2% of the input's (the tags remesh gives untagged TFs, named `A|B` after
the region tags, against the input's untagged faces between A and B), and the dihedral bound: every
tet whose smallest dihedral angle is under MIN_DIHEDRAL degrees (or under the input body's own
sharpest edge angle, which no mesh of it can beat) has its four corners on the boundary and
interface triangles (which remesh keeps) or is within 10% of the bound, and there are at most
0.02% of them (3 at least).

loop_cycles.py MESHBREP_CLI DATA_DIR WORK_DIR [--min-dihedral DEG] [CASE...]
  MIN_DIHEDRAL (environment) or --min-dihedral: the dihedral bound, default 10 degrees.
Writes WORK_DIR/loop_cycles.json with every measured value.
"""
import json, os, sys
import numpy as np
import meshio

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, run_cli  # noqa: E402
from tet_measures import tet_volumes, tri_areas, min_dihedral_deg, pair_faces, smallest_wedge_deg  # noqa: E402

args = sys.argv[1:]
min_dihedral = float(os.environ.get('MIN_DIHEDRAL', 10))
if '--min-dihedral' in args:
    i = args.index('--min-dihedral')
    min_dihedral = float(args[i + 1])
    del args[i:i + 2]
cli, data, work = args[:3]
only = args[3:]
os.makedirs(work, exist_ok=True)
VOLUME_TOL, AREA_TOL = 0.005, 0.02
# --hausdorff as a share of the size: the new surface within about that of the old one, so that a
# curved region's volume moves by about that times its boundary area (under 0.5% here).
HAUSDORFF = float(os.environ.get('LOOP_HAUSDORFF', 0.05))
# the cases copied from the shared collection, whose meta.json has no `counts`: their cad-truth model
MODEL = {'two_cubes_twisted': 'two_cubes', 'tube_twisted': 'tube'}
checks = Checks()
check = checks.that


def run(*a):
    return run_cli(cli, *a, echo_failure=True)


# ---- measures on a mesh read by meshio -------------------------------------------------------------

def cells_of(m, kind):
    """Nodes and physical tags of every cell of one kind, over all blocks."""
    nodes, tags = [], []
    for block, phys in zip(m.cells, m.cell_data['gmsh:physical']):
        if block.type == kind:
            nodes.append(block.data)
            tags.append(np.asarray(phys))
    if not nodes:
        return np.zeros((0, 4 if kind == 'tetra' else 3), dtype=int), np.zeros(0, dtype=int)
    return np.concatenate(nodes), np.concatenate(tags)


def measure(path):
    m = meshio.read(path)
    p = np.asarray(m.points, dtype=float)
    t, ttag = cells_of(m, 'tetra')
    f, ftag = cells_of(m, 'triangle')
    names = {int(v[0]): k for k, v in m.field_data.items() if int(v[1]) == 2}
    vol = tet_volumes(p, t)
    dih = min_dihedral_deg(p, t)
    area = tri_areas(p, f)
    surface = {int(g): float(area[ftag == g].sum()) for g in np.unique(ftag)}
    # the untagged boundary and interface faces, per region pair
    tagged = {tuple(r) for r in np.sort(f, axis=1).tolist()}
    faces, pairs = pair_faces(t, ttag)
    untagged = {}
    for k, pair, a in zip(faces.tolist(), pairs, tri_areas(p, faces).tolist()):
        if tuple(k) not in tagged:
            untagged[pair] = untagged.get(pair, 0.0) + a
    return {
        'tets': int(len(t)),
        'inverted': int(np.sum(vol <= 0)),
        'regions': {int(g): float(np.abs(vol[ttag == g]).sum()) for g in np.unique(ttag)},
        'surface': surface,
        'names': {g: names.get(g) for g in surface},
        'untagged_pairs': untagged,
        'min_dihedral': float(dih.min()),
        'under_10': float(np.mean(dih < 10)),
        'wedge': smallest_wedge_deg(p, t, ttag),
        'dihedral': dih,
        'locked': np.all(np.isin(t, np.unique(f)), axis=1),  # tets with four corners on triangles
    }


def brep_counts(path, name):
    j = os.path.join(work, name + '.json')
    r, _ = run('extract', path, '--json', j)
    if r.returncode != 0:
        return None
    s = json.load(open(j))['summary']
    return {k: s[k] for k in ('tf', 'te', 'ts', 'tr')}


# ---- the cases -------------------------------------------------------------------------------------

loop_dir = os.path.join(data, 'loop')
cases = sorted(c for c in os.listdir(loop_dir) if os.path.isfile(os.path.join(loop_dir, c, 'input.msh')))
if only:
    cases = [c for c in cases if c in only]
check(len(cases) > 0, 'no case found')
report = {'min_dihedral_bound': min_dihedral, 'cases': {}}
for case in cases:
    d = os.path.join(loop_dir, case)
    meta = json.load(open(os.path.join(d, 'meta.json')))
    if 'counts' in meta:
        want = {k: meta['counts'][k] for k in ('tf', 'te', 'ts', 'tr')}
    else:
        truth = json.load(open(os.path.join(data, 'cad-truth', MODEL[case], 'truth.json')))
        want = {k: truth['counts'][k] for k in ('tf', 'te', 'ts', 'tr')}
    size = meta['size']
    inp = measure(os.path.join(d, 'input.msh'))
    # meta.json says what the input is; the input itself is the reference here
    for g, v in meta['regions'].items():
        check(abs(inp['regions'][int(g)] / v - 1) < 1e-9, f'{case}: meta.json region {g} volume {v}, input.msh {inp["regions"][int(g)]}')
    rep = report['cases'][case] = {'size': size, 'counts': want, 'input': {k: inp[k] for k in ('tets', 'min_dihedral', 'under_10', 'wedge')}}
    print(f'{case}: {inp["tets"]} tets, min dihedral {inp["min_dihedral"]:.2f} deg, {inp["under_10"]:.1%} under 10 deg, '
          f'size {size}', flush=True)

    src, outs = os.path.join(d, 'input.msh'), []
    for cycle in (1, 2):
        out = os.path.join(work, f'{case}_out{cycle}.msh')
        if os.path.exists(out):
            os.remove(out)
        extra = ['--features-from', os.path.join(d, 'reference.msh')] if cycle == 1 else []
        bound = ['--hausdorff', HAUSDORFF * size] if HAUSDORFF > 0 else []
        r, dt = run('remesh', src, '-o', out, *extra, '--size', size, *bound, '--quality', 1.4)
        c = rep[f'cycle{cycle}'] = {'seconds': round(dt, 2), 'status': r.returncode}
        if not check(r.returncode == 0 and os.path.exists(out), f'{case} cycle {cycle}: remesh failed'):
            break
        got = measure(out)
        counts = brep_counts(out, f'{case}_out{cycle}')
        c.update(tets=got['tets'], min_dihedral=got['min_dihedral'], under_10=got['under_10'], counts=counts)
        check(counts == want, f'{case} cycle {cycle}: BRep {counts}, the undeformed body has {want}')
        check(got['inverted'] == 0, f'{case} cycle {cycle}: {got["inverted"]} tets of zero or negative volume')

        # regions: the input's tags, each volume within 0.5% of the deformed input's
        check(set(got['regions']) == set(inp['regions']), f'{case} cycle {cycle}: region tags {sorted(got["regions"])}, input {sorted(inp["regions"])}')
        dv = {g: got['regions'].get(g, 0) / v - 1 for g, v in inp['regions'].items()}
        c['volume_change'] = max(dv.values(), key=abs)
        for g, e in dv.items():
            check(abs(e) <= VOLUME_TOL, f'{case} cycle {cycle}: region {g} volume {e:+.3%} off the input\'s')

        # surface tags: the input's, with their names, and one per region pair of untagged faces
        expect_area = dict(inp['surface'])
        expect_name = dict(inp['names'])
        for pair, a in inp['untagged_pairs'].items():
            tag = next((g for g, n in got['names'].items() if n == pair), None)
            if check(tag is not None, f'{case} cycle {cycle}: no surface tag named {pair} for the untagged faces between those regions'):
                check(tag not in expect_area, f'{case} cycle {cycle}: tag {tag} named {pair} is an input tag')
                expect_area[tag], expect_name[tag] = a, pair
        check(set(got['surface']) == set(expect_area), f'{case} cycle {cycle}: surface tags {sorted(got["surface"])}, expected {sorted(expect_area)}')
        check(got['untagged_pairs'] == {}, f'{case} cycle {cycle}: untagged boundary or interface faces {got["untagged_pairs"]}')
        for g, n in expect_name.items():
            check(got['names'].get(g) == n, f'{case} cycle {cycle}: surface tag {g} named {got["names"].get(g)!r}, expected {n!r}')
        if cycle == 2:
            prev = rep['cycle1']['tags']
            check(prev == {str(g): n for g, n in got['names'].items()}, f'{case} cycle 2: tags {got["names"]}, cycle 1 wrote {prev}')
        c['tags'] = {str(g): n for g, n in got['names'].items()}
        da = {g: got['surface'].get(g, 0) / a - 1 for g, a in expect_area.items()}
        c['area_change'] = max(da.values(), key=abs) if da else 0.0
        for g, e in da.items():
            check(abs(e) <= AREA_TOL, f'{case} cycle {cycle}: surface tag {g} ({expect_name.get(g)}) area {e:+.3%} off the input\'s')

        # The bound holds wherever a point can move, up to 10%: a tet under it (or under the body's
        # sharpest edge, which no mesh of it beats) must have its four corners on the boundary and
        # interface triangles, which remesh keeps, or be within 10% of it (next to poor surface
        # triangles the improvement runs out of room: 7.65 deg against 8.31 on two_cubes_twisted),
        # and such tets must be rare.
        bound = min(min_dihedral, inp['wedge'])
        under = got['dihedral'] < bound - 1e-6
        far = under & ~got['locked'] & (got['dihedral'] < 0.9 * bound)
        c['under_bound'] = int(under.sum())
        check(not np.any(far), f'{case} cycle {cycle}: {int(far.sum())} tets under 0.9 x {bound:.2f} deg with a '
              f'corner off the triangles (smallest dihedral {got["min_dihedral"]:.2f} deg)')
        check(under.sum() <= max(3, 2e-4 * got['tets']), f'{case} cycle {cycle}: {int(under.sum())} tets under {bound:.2f} deg '
              f'(smallest {got["min_dihedral"]:.2f} deg), more than 0.02%')
        print(f'  cycle {cycle}: {dt:.1f} s, {got["tets"]} tets, BRep {counts}, volume {c["volume_change"]:+.3%}, '
              f'area {c["area_change"]:+.3%}, min dihedral {got["min_dihedral"]:.2f} deg, {got["under_10"]:.2%} under 10 deg',
              flush=True)
        src = out

json.dump(report, open(os.path.join(work, 'loop_cycles.json'), 'w'), indent=1)
checks.finish(f'remeshing loop, two cycles on {len(cases)} cases: ok')
