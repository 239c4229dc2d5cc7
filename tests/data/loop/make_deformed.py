#!/usr/bin/python3
"""The deformed inputs of the remeshing loop: undeformed tagged tet meshes pushed through smooth maps
(twist, bend, squash, shear and their combinations) until their worst tets are nearly flat.

/usr/bin/python3 tests/data/loop/make_deformed.py [CASE...]     (run from anywhere; default: every case)

Per case it writes tests/data/loop/CASE/:
  reference.msh  the undeformed mesh (MSH 2.2 ASCII), byte for byte the source
  input.msh      the same file with only the node coordinates moved: same node and element ids,
                 physical tags and names
  meta.json      of the deformed mesh: region volumes (from its tets), area per surface tag and per
                 region pair (the tags remesh gives untagged TFs are named after region pairs), the
                 median edge length (`size`); the undeformed BRep's counts (`counts`); the map, its
                 amplitude, the smallest dihedral angle and the share of tets under 10 degrees.

The amplitude of each case's map is found by bisection so that the smallest dihedral angle of the
deformed tets is 1 degree (within 0.1) with no tet inverted. Deterministic: the same bytes on every
run (the bar's Gmsh mesh is made with one thread and a fixed seed; Gmsh 4.8 of Debian bookworm).
"""
import json, os, sys
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.dirname(HERE)
TARGET_DEG, TOL_DEG = 1.0, 0.1


# ---- MSH 2.2 ASCII: read nodes and elements, rewrite only the node lines --------------------------

def read_msh22(text):
    lines = text.split('\n')
    assert lines[1].split()[0] == '2.2', 'MSH 2.2 ASCII expected'
    i = lines.index('$Nodes')
    n = int(lines[i + 1])
    node_lines = (i + 2, i + 2 + n)
    ids = np.empty(n, dtype=np.int64)
    xyz = np.empty((n, 3))
    for k, line in enumerate(lines[i + 2:i + 2 + n]):
        f = line.split()
        ids[k] = int(f[0])
        xyz[k] = [float(v) for v in f[1:4]]
    j = lines.index('$Elements')
    tets, tet_tag, tris, tri_tag = [], [], [], []
    for line in lines[j + 2:j + 2 + int(lines[j + 1])]:
        f = [int(v) for v in line.split()]
        typ, ntags = f[1], f[2]
        nodes = f[3 + ntags:]
        if typ == 4:
            tets.append(nodes); tet_tag.append(f[3])
        elif typ == 2:
            tris.append(nodes); tri_tag.append(f[3])
    names = {}
    if '$PhysicalNames' in lines:
        p = lines.index('$PhysicalNames')
        for line in lines[p + 2:p + 2 + int(lines[p + 1])]:
            dim, tag, name = line.split(maxsplit=2)
            names[(int(dim), int(tag))] = name.strip('"')
    index = {int(t): k for k, t in enumerate(ids)}
    as_index = lambda rows: np.array([[index[v] for v in r] for r in rows], dtype=np.int64).reshape(-1, len(rows[0]) if rows else 3)
    return dict(lines=lines, node_lines=node_lines, ids=ids, xyz=xyz,
                tets=as_index(tets), tet_tag=np.array(tet_tag), tris=as_index(tris), tri_tag=np.array(tri_tag),
                names=names)


def write_moved(mesh, xyz, path):
    lines = list(mesh['lines'])
    a, b = mesh['node_lines']
    lines[a:b] = ['%d %.15g %.15g %.15g' % (t, *p) for t, p in zip(mesh['ids'], xyz)]
    with open(path, 'w') as f:
        f.write('\n'.join(lines))


# ---- measures: tests/tools/tet_measures.py --------------------------------------------------------

sys.path.insert(0, os.path.join(DATA, '..', 'tools'))
from tet_measures import tet_volumes as signed_volumes, tri_areas as areas, min_dihedral_deg, median_edge, pair_faces  # noqa: E402


# ---- maps: each takes the points normalised to the unit box [0,1]^3 of the mesh and an amplitude ----

def twist(axis, turns):
    """Rotation about the box's central line along `axis`, growing linearly along it."""
    def f(u, t):
        i, j = [k for k in range(3) if k != axis]
        ang = t * turns * 2 * np.pi * (u[:, axis] - 0.5)
        a, b = u[:, i] - 0.5, u[:, j] - 0.5
        out = u.copy()
        out[:, i] = 0.5 + a * np.cos(ang) - b * np.sin(ang)
        out[:, j] = 0.5 + a * np.sin(ang) + b * np.cos(ang)
        return out
    return f


def bend(along, towards, degrees):
    """The box's `along` axis bent into an arc in the (along, towards) plane, its inner side at
    towards = 0, total angle t * degrees."""
    def f(u, t):
        ang = np.radians(t * degrees)
        if ang < 1e-12:
            return u.copy()
        r = 1 / ang                                  # radius of the arc at towards = 0.5's side
        s, q = u[:, along] - 0.5, u[:, towards]
        th = s * ang
        out = u.copy()
        out[:, along] = 0.5 + (r + q) * np.sin(th)
        out[:, towards] = (r + q) * np.cos(th) - r
        return out
    return f


def squash(axis, factor):
    """Squash along `axis` to factor ** t of the height, the other two axes bulged to keep the volume."""
    def f(u, t):
        s = factor ** t
        out = 0.5 + (u - 0.5) / np.sqrt(s)
        out[:, axis] = 0.5 + (u[:, axis] - 0.5) * s
        return out
    return f


def shear(axis, by, amount):
    """Shear: coordinate `axis` shifted by t * amount * sin(pi/2 * coordinate `by`)."""
    def f(u, t):
        out = u.copy()
        out[:, axis] += t * amount * np.sin(0.5 * np.pi * u[:, by])
        return out
    return f


def chain(*maps):
    def f(u, t):
        for m in maps:
            u = m(u, t)
        return u
    return f


# ---- the bar: a rod through a block, made with Gmsh -----------------------------------------------

def make_bar(path):
    import gmsh
    gmsh.initialize(['-nt', '1'])
    gmsh.option.setNumber('General.Terminal', 0)
    gmsh.option.setNumber('General.NumThreads', 1)
    gmsh.option.setNumber('Mesh.RandomSeed', 1)
    gmsh.model.add('bar')
    occ = gmsh.model.occ
    rod = occ.addCylinder(-1.0, 0, 0, 2.0, 0, 0, 0.25)
    block = occ.addBox(-0.5, -0.4, -0.4, 1.0, 0.8, 0.8)
    occ.fragment([(3, block)], [(3, rod)])
    occ.synchronize()
    vols = [t for d, t in gmsh.model.getEntities(3)]
    # the rod: the three pieces of the cylinder (outside the block on either side, inside it)
    def bbox(dim, t):
        return gmsh.model.getBoundingBox(dim, t)
    rod_vols = [t for t in vols if abs(bbox(3, t)[4] - bbox(3, t)[1] - 0.5) < 1e-5]   # y extent 0.5
    block_vols = [t for t in vols if t not in rod_vols]
    gmsh.model.addPhysicalGroup(3, rod_vols, 1); gmsh.model.setPhysicalName(3, 1, 'rod')
    gmsh.model.addPhysicalGroup(3, block_vols, 2); gmsh.model.setPhysicalName(3, 2, 'block')
    ends = {-1: [], 1: []}
    skin = []
    for d, s in gmsh.model.getEntities(2):        # outside: the rod's two ends and the skin
        up, _ = gmsh.model.getAdjacencies(2, s)
        b = bbox(2, s)
        if len(up) == 2:
            continue
        elif b[3] - b[0] < 1e-5 and abs(abs(b[0]) - 1) < 1e-5:
            ends[int(round(b[0]))].append(s)
        else:
            skin.append(s)
    gmsh.model.addPhysicalGroup(2, ends[-1], 11); gmsh.model.setPhysicalName(2, 11, 'end_left')
    gmsh.model.addPhysicalGroup(2, ends[1], 12); gmsh.model.setPhysicalName(2, 12, 'end_right')
    gmsh.model.addPhysicalGroup(2, skin, 13); gmsh.model.setPhysicalName(2, 13, 'skin')
    # the model's BRep: the surfaces on the outside or between the two tags (not the rod's inner
    # disks, rod on both sides), the curves on two or more of them (not seams), one shell per region
    tag = {t: 1 if t in rod_vols else 2 for t in vols}
    faces = set()
    for d, s in gmsh.model.getEntities(2):
        up, _ = gmsh.model.getAdjacencies(2, s)
        if len(up) == 1 or tag[up[0]] != tag[up[1]]:
            faces.add(s)
    curves = sum(len(set(gmsh.model.getAdjacencies(1, c)[0]) & faces) >= 2 for d, c in gmsh.model.getEntities(1))
    counts = {'tf': len(faces), 'te': curves, 'tr': 2, 'ts': 2}
    gmsh.option.setNumber('Mesh.MeshSizeMax', 0.085)
    gmsh.option.setNumber('Mesh.MeshSizeMin', 0.085)
    gmsh.option.setNumber('Mesh.Algorithm3D', 1)
    gmsh.model.mesh.generate(3)
    gmsh.option.setNumber('Mesh.MshFileVersion', 2.2)
    gmsh.option.setNumber('Mesh.Binary', 0)
    gmsh.write(path)
    gmsh.finalize()
    return counts


# ---- the cases -------------------------------------------------------------------------------------

CASES = {
    # name: (source, map, description)
    'cube_bent_squashed': ('cad-truth/cube', chain(squash(2, 0.3), bend(0, 2, 120)),
                           'squashed along z (top most), then bent about y into an arc of up to 120 deg'),
    'cylinder_sheared_twisted': ('cad-truth/cylinder', chain(shear(0, 2, 1.2), twist(2, 0.35), squash(2, 0.4)),
                                 'sheared in x along z, twisted about z, squashed along z'),
    'tube_bent': ('cad-truth/tube', chain(bend(2, 0, 150), shear(1, 0, 0.5)),
                  'bent about y into an arc of up to 150 deg, sheared in y along x'),
    'two_cubes_sheared_bent': ('cad-truth/two_cubes', chain(shear(2, 0, 0.8), bend(0, 2, 90), squash(2, 0.3)),
                               'sheared in z along x, bent about y, squashed along z'),
    'box_with_void_squashed': ('cad-truth/box_with_void', chain(squash(2, 0.1), shear(0, 2, 0.8), twist(1, 0.2)),
                               'squashed along z (top most), sheared in x along z, twisted about y'),
    'bar_twisted_bent': ('bar', chain(twist(0, 0.5), bend(0, 2, 120), squash(2, 0.8)),
                         'a rod through a block (Gmsh): twisted about the rod, bent, squashed'),
}


def deform(xyz, f, t):
    lo, hi = xyz.min(axis=0), xyz.max(axis=0)
    centre, scale = 0.5 * (lo + hi), (hi - lo).max()
    return centre + (f((xyz - centre) / scale + 0.5, t) - 0.5) * scale


def measure(xyz, tets):
    vol = signed_volumes(xyz, tets)
    dih = min_dihedral_deg(xyz, tets)
    return vol, dih


def make_case(name):
    source, f, what = CASES[name]
    d = os.path.join(HERE, name)
    os.makedirs(d, exist_ok=True)
    ref_path = os.path.join(d, 'reference.msh')
    if source == 'bar':
        counts = make_bar(ref_path)
    else:
        truth = json.load(open(os.path.join(DATA, source, 'truth.json')))
        counts = {k: truth['counts'][k] for k in ('tf', 'te', 'tr', 'ts')}
        with open(os.path.join(DATA, source, 'volume.msh')) as src, open(ref_path, 'w') as dst:
            dst.write(src.read())
    mesh = read_msh22(open(ref_path).read())
    xyz, tets = mesh['xyz'], mesh['tets']
    vol0, dih0 = measure(xyz, tets)
    flip = np.sign(vol0)                           # Gmsh's tets may be of either orientation
    assert np.all(flip != 0), 'degenerate tet in the source'

    def worst(t):
        p = deform(xyz, f, t)
        vol, dih = measure(p, tets)
        inverted = int(np.sum(vol * flip <= 0))
        return p, (0.0 if inverted else float(dih.min())), inverted, dih

    # the amplitude t with the smallest dihedral at 1 degree: double until below, then bisect
    lo, hi = 0.0, 1.0
    while worst(hi)[1] > TARGET_DEG:
        lo, hi = hi, hi * 2
        assert hi < 64, f'{name}: the map never flattens a tet to {TARGET_DEG} deg'
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        m = worst(mid)[1]
        if abs(m - TARGET_DEG) <= TOL_DEG / 2:
            lo = mid
            break
        lo, hi = (mid, hi) if m > TARGET_DEG else (lo, mid)
    t = lo
    p, mindih, inverted, dih = worst(t)
    assert inverted == 0 and abs(mindih - TARGET_DEG) <= TOL_DEG, (name, t, mindih, inverted)
    write_moved(mesh, p, os.path.join(d, 'input.msh'))

    # meta, from the deformed coordinates as written (read back)
    back = read_msh22(open(os.path.join(d, 'input.msh')).read())
    p = back['xyz']
    vol, dih = measure(p, tets)
    assert np.all(vol * flip > 0)
    regions = {str(int(g)): float(np.abs(vol[mesh['tet_tag'] == g]).sum()) for g in np.unique(mesh['tet_tag'])}
    tri_area = areas(p, mesh['tris']) if len(mesh['tris']) else np.zeros(0)
    surface_area = {str(int(g)): float(tri_area[mesh['tri_tag'] == g].sum()) for g in np.unique(mesh['tri_tag'])}
    surface_names = {str(tag): n for (dim, tag), n in mesh['names'].items() if dim == 2}
    region_names = {str(tag): n for (dim, tag), n in mesh['names'].items() if dim == 3}
    faces, pairs = pair_faces(tets, mesh['tet_tag'])
    face_area, pair_area = areas(p, faces), {}
    for pair, a in zip(pairs, face_area.tolist()):
        pair_area[pair] = pair_area.get(pair, 0.0) + a
    pair_area = dict(sorted(pair_area.items()))
    meta = {
        'source': source,
        'map': what,
        'amplitude': round(t, 6),
        'counts': counts,
        'regions': regions,
        'region_names': region_names,
        'surface_area': surface_area,
        'surface_names': surface_names,
        'pair_area': pair_area,
        'size': round(median_edge(p, tets), 4),
        'tets': int(len(tets)),
        'min_dihedral_deg': round(float(dih.min()), 3),
        'share_under_10deg': round(float(np.mean(dih < 10)), 4),
        'undeformed_min_dihedral_deg': round(float(dih0.min()), 3),
        'undeformed_share_under_10deg': round(float(np.mean(dih0 < 10)), 4),
        'negative_tets': 0,
    }
    with open(os.path.join(d, 'meta.json'), 'w') as fo:
        json.dump(meta, fo, indent=1)
        fo.write('\n')
    size = sum(os.path.getsize(os.path.join(d, x)) for x in ('input.msh', 'reference.msh'))
    print(f'{name}: amplitude {t:.4f}, {len(tets)} tets, min dihedral {dih0.min():.2f} -> {dih.min():.3f} deg, '
          f'under 10 deg {np.mean(dih0 < 10):.2%} -> {np.mean(dih < 10):.2%}, size {meta["size"]}, '
          f'{size / 1e6:.2f} MB')


if __name__ == '__main__':
    for name in sys.argv[1:] or CASES:
        make_case(name)
