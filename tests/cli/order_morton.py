#!/usr/bin/env python3
"""`meshbrep extract --order morton` against `--order input` on one polygon file.

order_morton.py MESHBREP_CLI INPUT WORK_DIR [--same-brep] [--duplicates N]

--duplicates N (STL input): the run is on a binary STL copy with, in front, N facets that repeat
facets of the file with their corners rotated and their orientation reversed (merged by the weld).

Both runs must pass verification. Then, from the two JSONs:
- with --order input, mesh.triangle_polygon is ascending (the input's order, dropped ones left out);
- the same triangles (as sets of corner coordinates, either orientation), and each input polygon
  gave the same ones in both runs, so triangle_polygon maps every triangle back to where it came
  from; except that of two duplicate triangles (merged) the first in each order is kept, so a
  merged triangle may be credited to its twin's polygon (no more of them than were merged);
- the TF partition of the triangles is the same (a bijection between the two runs' TF ids), and
  so are the counts, the shell checks and the region volumes (--same-brep; without it only where
  the input leaves nothing to the ids: an orientable surface (the TEs forced where a
  non-orientable piece's flood meets itself depend on the order it visits its triangles) without
  overlapping triangles at an edge (their radial order is then a guess, noted));
- for an STL, triangle_polygon of the Morton run is the order worked out here from the file: the
  facets sorted by the Morton code of their centroid on a 2^b grid over the centroids' box, b =
  ceil(log2(n) / 2) + 1 bits per axis for n facets, 2 to 10 (bit by bit, not the library's
  magic-number spreading), ties in file order;
- a run without --order (the default, auto) writes the same JSON as --order morton, byte for byte.
"""
import json, os, struct, subprocess, sys


def read_stl_facets(path):
    """The facets of an STL (binary or ASCII) as lists of three (x, y, z)."""
    data = open(path, 'rb').read()
    if len(data) >= 84:
        n = struct.unpack_from('<I', data, 80)[0]
        if len(data) == 84 + 50 * n:
            out = []
            for r in struct.iter_unpack('<12fH', memoryview(data)[84:]):
                out.append([tuple(r[3:6]), tuple(r[6:9]), tuple(r[9:12])])
            return out
    facets, cur = [], []
    for line in data.decode('ascii', 'replace').splitlines():
        w = line.split()
        if w and w[0] == 'vertex':
            cur.append(tuple(float(x) for x in w[1:4]))
        elif w and w[0] == 'endfacet':
            facets.append(cur)
            cur = []
    return facets


def grid_bits(n):
    """Bits per axis of the Morton grid for N polygons: ceil(log2(N) / 2) + 1, 2 to 10."""
    ceil_log2 = (n - 1).bit_length() if n > 1 else 0
    return max(2, min(10, (ceil_log2 + 1) // 2 + 1))


def morton(qx, qy, qz):
    code = 0
    for i in range(21):
        code |= ((qx >> i) & 1) << (3 * i) | ((qy >> i) & 1) << (3 * i + 1) | ((qz >> i) & 1) << (3 * i + 2)
    return code


def morton_order(facets):
    cen = []
    for f in facets:
        s = [0.0, 0.0, 0.0]
        for p in f:
            for a in range(3):
                s[a] += p[a]
        cen.append([x / len(f) for x in s])
    lo = [min(c[a] for c in cen) for a in range(3)]
    side = max(max(c[a] for c in cen) - lo[a] for a in range(3))
    grid = 2 ** grid_bits(len(cen)) - 1
    scale = grid / side if side > 0 else 0.0
    codes = [morton(*(min(int((c[a] - lo[a]) * scale), grid) for a in range(3))) for c in cen]
    return sorted(range(len(codes)), key=lambda i: (codes[i], i))


def run(cli, path, order, out):
    r = subprocess.run([cli, 'extract', path, '--json', out, '--threads', '1'] + (['--order', order] if order else []),
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f'{path} --order {order}: status {r.returncode}: {r.stderr.strip()}')
    return json.load(open(out))


def polygon_triangles(brep):
    """Input polygon -> sorted list of its triangles, each a frozenset of corner coordinates."""
    pts = brep['mesh']['vertices']
    out = {}
    for t, p in zip(brep['mesh']['triangles'], brep['mesh']['triangle_polygon']):
        out.setdefault(p, []).append(frozenset(tuple(pts[i]) for i in t))
    return {p: sorted(ts, key=sorted) for p, ts in out.items()}


def shell_key(s):
    return (s['closed'], s['orientable'], s['euler'], s['boundary_loops'], s['genus'], len(s['uses']))


def with_duplicates(path, n, out):
    """OUT: the STL at PATH as binary, after N facets that repeat every 7th of its facets (corners
    rotated, orientation reversed)."""
    facets = read_stl_facets(path)
    dup = [[f[2], f[1], f[0]] for f in facets[::7][:n]]
    with open(out, 'wb') as f:
        f.write(b'order_morton duplicates'.ljust(80, b' ') + struct.pack('<I', len(dup) + len(facets)))
        for t in dup + facets:
            f.write(struct.pack('<12fH', 0, 0, 0, *t[0], *t[1], *t[2], 0))
    return out


def main():
    cli, path, work = sys.argv[1:4]
    same_brep = '--same-brep' in sys.argv[4:]
    os.makedirs(work, exist_ok=True)
    if '--duplicates' in sys.argv[4:]:
        n = int(sys.argv[sys.argv.index('--duplicates') + 1])
        path = with_duplicates(path, n, os.path.join(work, os.path.basename(path).replace('.', '_') + f'_dup{n}.stl'))
    stem = os.path.join(work, os.path.basename(path).replace('.', '_'))
    a = run(cli, path, 'input', stem + '_input.json')
    b = run(cli, path, 'morton', stem + '_morton.json')
    run(cli, path, None, stem + '_default.json')
    fails = []

    def check(ok, what):
        if not ok:
            fails.append(what)

    check(open(stem + '_default.json', 'rb').read() == open(stem + '_morton.json', 'rb').read(),
          'the default order (auto) is not --order morton')
    ta, tb = a['mesh']['triangle_polygon'], b['mesh']['triangle_polygon']
    check(a['options']['order'] == 'input' and b['options']['order'] == 'morton', 'options.order')
    check(len(ta) == len(a['mesh']['triangles']) and len(tb) == len(b['mesh']['triangles']), 'one polygon per triangle')
    check(all(x <= y for x, y in zip(ta, ta[1:])), 'input order ascending')
    # After the duplicate merge the triangles are distinct as corner sets: that is their key.
    def face_of(brep):
        pts = brep['mesh']['vertices']
        return {frozenset(tuple(pts[i]) for i in t): f for t, f in zip(brep['mesh']['triangles'], brep['mesh']['triangle_face'])}
    fa, fb = face_of(a), face_of(b)
    check(len(fa) == len(a['mesh']['triangles']) and set(fa) == set(fb), 'the same triangles in both orders')
    merged = [int(n.split(' dropped as duplicates')[0].split(' + ')[-1]) for n in a['notes'] if n.startswith('balance:')]
    pa, pb = polygon_triangles(a), polygon_triangles(b)
    moved = sum(len(set(pa.get(p, [])) ^ set(pb.get(p, []))) for p in set(pa) | set(pb)) // 2
    check(moved <= (merged[0] if merged else 0), f'{moved} triangles credited to another polygon, {merged} merged')
    pairs = {(fa[k], fb[k]) for k in fa if k in fb}
    check(len({x for x, _ in pairs}) == len(pairs) == len({y for _, y in pairs}), 'the same TF partition')

    orientable = a['orientable'] and b['orientable']
    guess = any('radial order is a guess' in n for n in a['notes'] + b['notes'])
    check(a['orientable'] == b['orientable'], 'orientable')
    if same_brep or (orientable and not guess):
        check(a['summary'] == b['summary'], f"summary {a['summary']} against {b['summary']}")
        check(sorted(map(shell_key, a['shells'])) == sorted(map(shell_key, b['shells'])), 'shell checks')
        va = sorted(r['volume'] for r in a['regions'])
        vb = sorted(r['volume'] for r in b['regions'])
        check(len(va) == len(vb) and all(abs(x - y) <= 1e-9 * max(1.0, abs(x)) for x, y in zip(va, vb)), 'region volumes')

    if path.lower().endswith('.stl'):
        facets = read_stl_facets(path)
        kept_b, kept_a = set(tb), set(ta)  # dropped facets are in neither
        check(tb == [i for i in morton_order(facets) if i in kept_b], 'Morton order of the facets as worked out here')
        check(ta == [i for i in range(len(facets)) if i in kept_a], 'input order is the file order')

    if fails:
        sys.exit(f'{path}: ' + '; '.join(fails))
    print(f"{path}: ok ({len(tb)} triangles, summary {b['summary']})")


main()
