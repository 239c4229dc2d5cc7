#!/usr/bin/env python3
"""Features that travel with the mesh, through the CLI, on the shared deformed meshes
(tests/data/loop): the crease angle loses the CAD model's faces; --features-from the undeformed
mesh, or the file's own MSH 4.1 entities (written by `extract --msh`, its nodes moved by Gmsh as a
solver would move them), give them back exactly. Expected counts come from the CAD models'
truth.json; the topology is compared with the reference's own JSON, and the deformed coordinates
with the input file, read here.

features_cli.py MESHBREP_CLI DATA_DIR WORK_DIR
"""
import json, os, subprocess, sys

cli, data, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print('FAIL', what)


def run(*args, expect=0):
    r = subprocess.run([cli] + list(args), capture_output=True, text=True)
    if r.returncode != expect:
        sys.exit(f'{" ".join(args)}: status {r.returncode}, expected {expect}\n{r.stdout}{r.stderr}')
    return r


def nodes22(path):
    """The $Nodes of an MSH 2.2 ASCII file: {tag: (x, y, z)}."""
    out, lines = {}, open(path).read().split('\n')
    i = lines.index('$Nodes')
    for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
        t, x, y, z = line.split()
        out[int(t)] = (float(x), float(y), float(z))
    return out


def counts(brep):
    s = brep['summary']
    return {k: s[k] for k in ('tf', 'te', 'ts', 'tr')}


TOPOLOGY = ('faces', 'edges', 'loops', 'shells', 'vertices')


def topology(brep):
    t = {k: brep[k] for k in TOPOLOGY}
    t['triangles'] = brep['mesh']['triangles']
    t['triangle_face'] = brep['mesh']['triangle_face']
    for r in brep['regions']:
        r.pop('volume')
    t['regions'] = brep['regions']
    return t


for loop, model in (('two_cubes_twisted', 'two_cubes'), ('tube_twisted', 'tube')):
    d = os.path.join(data, 'loop', loop)
    inp, ref = os.path.join(d, 'input.msh'), os.path.join(d, 'reference.msh')
    truth = json.load(open(os.path.join(data, 'cad-truth', model, 'truth.json')))
    want = {k: truth['counts'][k] for k in ('tf', 'te', 'ts', 'tr')}
    out = lambda name: os.path.join(work, f'{loop}_{name}')

    # the angles lose the model's faces on the deformed mesh
    r = run('extract', inp, '--json', out('angles.json'))
    check('features: by angles (crease 30 deg, corner 45 deg)' in r.stdout, f'{loop}: angles not reported')
    check(counts(json.load(open(out('angles.json')))) != want, f'{loop}: the angles found the model (the test shows nothing)')

    # the reference lends its BRep: the model's counts, the reference's topology
    run('extract', ref, '--json', out('ref.json'))
    r = run('extract', inp, '--features-from', ref, '--json', out('lent.json'))
    check(f'features: from {ref}' in r.stdout, f'{loop}: source not reported: {r.stdout}')
    lent, refj = json.load(open(out('lent.json'))), json.load(open(out('ref.json')))
    check(counts(lent) == want, f'{loop}: --features-from gives {counts(lent)}, the model has {want}')
    check(topology(lent) == topology(refj), f'{loop}: --features-from topology differs from the reference\'s')
    check(lent['options'].get('features') == ref, f'{loop}: JSON options.features is {lent["options"].get("features")}')

    # the file's own entities: the reference's BRep as MSH 4.1 with its tets, the nodes moved to the
    # deformed coordinates by Gmsh (matched by undeformed coordinates to the reference's nodes)
    run('extract', ref, '--msh', out('ref41.msh'))
    undeformed, deformed = nodes22(ref), nodes22(inp)
    by_coord = {xyz: tag for tag, xyz in undeformed.items()}
    mover = f'''
import gmsh, sys
gmsh.initialize(); gmsh.option.setNumber("General.Terminal", 0)
gmsh.open({out('ref41.msh')!r})
moves = {{}}
for line in open({out('moves.txt')!r}):
    x, y, z, a, b, c = map(float, line.split()); moves[(x, y, z)] = (a, b, c)
tags, coords, _ = gmsh.model.mesh.getNodes()
missing = 0
for i, t in enumerate(tags):
    key = tuple(coords[3 * i:3 * i + 3])
    if key not in moves: missing += 1; continue
    gmsh.model.mesh.setNode(int(t), list(moves[key]), [])
if missing: sys.exit(f"{{missing}} nodes of the MSH 4.1 file are not nodes of the reference")
gmsh.option.setNumber("Mesh.MshFileVersion", 4.1); gmsh.option.setNumber("Mesh.SaveAll", 1)
gmsh.write({out('def41.msh')!r}); gmsh.finalize()
'''
    with open(out('moves.txt'), 'w') as f:
        for tag, xyz in undeformed.items():
            f.write('%r %r %r %r %r %r\n' % (xyz + deformed[tag]))
    g = subprocess.run([sys.executable, '-c', mover], capture_output=True, text=True)
    check(g.returncode == 0, f'{loop}: moving the nodes with Gmsh failed: {g.stderr[-500:]}')
    if g.returncode == 0:
        r = run('extract', out('def41.msh'), '--json', out('entities.json'))
        check('features: from the entities of' in r.stdout, f'{loop}: entities not used: {r.stdout}')
        check(counts(json.load(open(out('entities.json')))) == want, f'{loop}: entities give another BRep')

    # remesh with the lent features keeps the model's BRep; with --size the surface is remeshed on
    # it, and the region volumes (read back by meshio) stay within 0.5% of the deformed mesh's
    meta = json.load(open(os.path.join(d, 'meta.json')))
    # (at half the volume mesh's median edge: coarser, the chords of the twisted faces lose volume)
    for extra in ([], ['--size', str(meta['size'] / 2)]):
        name = 'remeshed' + ('_size' if extra else '') + '.msh'
        r = run('remesh', inp, '-o', out(name), '--features-from', ref, *extra)
        brep_line = next(l for l in r.stdout.splitlines() if l.startswith('brep:'))
        check(f'{want["tf"]} TF' in brep_line and f'{want["tr"]} TR' in brep_line, f'{loop}: remesh {brep_line}')
        if extra:
            check(any(l.startswith('surface: remeshed') for l in r.stdout.splitlines()), f'{loop}: no surface line')
        import meshio, numpy as np
        m = meshio.read(out(name))
        vol = {}
        for block, tags in zip(m.cells, m.cell_data['gmsh:physical']):
            if block.type != 'tetra':
                continue
            p = m.points[block.data]
            v = np.abs(np.einsum('ij,ij->i', p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]))) / 6
            for t in np.unique(tags):
                vol[str(int(t))] = vol.get(str(int(t)), 0) + float(v[tags == t].sum())
        for tag, v in meta['regions'].items():
            got = vol.get(tag, 0)
            check(abs(got / v - 1) < 0.005, f'{loop} {name}: region {tag} volume {got}, deformed mesh {v}')
        if extra:
            # the second cycle reads its features from the first cycle's own entities
            r = run('remesh', out(name), '-o', out('cycle2.msh'), *extra)
            check(f'features: from the entities of {out(name)}' in r.stdout, f'{loop}: cycle 2 features: {r.stdout}')
            brep_line = next(l for l in r.stdout.splitlines() if l.startswith('brep:'))
            check(f'{want["tf"]} TF' in brep_line and f'{want["te"]} TE' in brep_line and f'{want["tr"]} TR' in brep_line,
                  f'{loop}: cycle 2 {brep_line}')

# a reference that is not the same mesh: one clear line naming both, status 1
d = os.path.join(data, 'loop', 'two_cubes_twisted')
r = run('extract', os.path.join(d, 'input.msh'), '--features-from', os.path.join(data, 'loop', 'tube_twisted', 'reference.msh'),
        expect=1)
err = r.stderr.strip().splitlines()
check(len(err) == 1 and err[0].startswith('meshbrep: error: ') and 'input.msh' in err[0] and 'reference.msh' in err[0],
      f'mismatched reference: {r.stderr}')
# a surface input has no node ids to share
r = run('extract', os.path.join(data, 'cad-truth', 'cube', 'surface.stl'), '--features-from',
        os.path.join(data, 'cad-truth', 'cube', 'volume.msh'), expect=1)
check('needs a volume mesh' in r.stderr, f'surface input: {r.stderr}')
# a missing reference is a command-line error
r = run('extract', os.path.join(d, 'input.msh'), '--features-from', os.path.join(work, 'nonexistent.msh'), expect=2)

print(f'{len(failures)} failed' if failures else 'features through the CLI: ok')
sys.exit(1 if failures else 0)
