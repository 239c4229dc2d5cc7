"""Measures of tet meshes in numpy, independent of meshbrep: for the deformed inputs of the
remeshing loop (tests/data/loop/make_deformed.py) and the checks on remesh's outputs
(tests/cli/loop_cycles.py). Points are an (n, 3) array, tets (m, 4) and triangles (k, 3) arrays of
point indices, tags one integer per tet."""
import numpy as np


def tet_volumes(p, tets):
    """Signed volume of each tet (positive when (b-a, c-a, d-a) is right-handed)."""
    a, b, c, d = (p[tets[:, k]] for k in range(4))
    return np.einsum('ij,ij->i', b - a, np.cross(c - a, d - a)) / 6


def tri_areas(p, tris):
    return 0.5 * np.linalg.norm(np.cross(p[tris[:, 1]] - p[tris[:, 0]], p[tris[:, 2]] - p[tris[:, 0]]), axis=1)


def min_dihedral_deg(p, tets):
    """The smallest of the six interior dihedral angles of each tet, in degrees."""
    v = p[tets]
    normals = []
    for i, j, k in ((1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)):    # face k opposite vertex k, all
        n = np.cross(v[:, j] - v[:, i], v[:, k] - v[:, i])          # outward (or all inward)
        normals.append(n / np.linalg.norm(n, axis=1, keepdims=True))
    worst = np.full(len(tets), np.pi)
    for a in range(4):
        for b in range(a + 1, 4):
            cos = -np.einsum('ij,ij->i', normals[a], normals[b])
            worst = np.minimum(worst, np.arccos(np.clip(cos, -1, 1)))
    return np.degrees(worst)


def median_edge(p, tets):
    e = np.concatenate([tets[:, [a, b]] for a in range(4) for b in range(a + 1, 4)])
    e = np.unique(np.sort(e, axis=1), axis=0)
    return float(np.median(np.linalg.norm(p[e[:, 1]] - p[e[:, 0]], axis=1)))


def pair_faces(tets, tags):
    """The faces on one tet only or between tets of two tags: (their sorted corners (k, 3), the
    region pair of each, named 'A|B' with A < B or 'A|outside', as remesh names untagged TFs)."""
    f = np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]], tets[:, [0, 1, 2]]])
    owner = np.tile(np.arange(len(tets)), 4)
    key = np.sort(f, axis=1)
    order = np.lexsort(key.T[::-1])
    key, owner = key[order], owner[order]
    same = np.all(key[1:] == key[:-1], axis=1)
    first = np.concatenate([[True], ~same])           # the first of each run of equal faces
    start = np.flatnonzero(first)
    runs = np.diff(np.append(start, len(key)))
    lone = runs == 1
    ta = np.asarray(tags)[owner[start]]
    tb = np.where(lone, -1, np.asarray(tags)[owner[np.minimum(start + 1, len(key) - 1)]])
    keep = lone | (ta != tb)
    names = [f'{t}|outside' if b < 0 else f'{min(t, b)}|{max(t, b)}'
             for t, b in zip(ta[keep].tolist(), tb[keep].tolist())]
    return key[start[keep]], names


def smallest_wedge_deg(p, tets, tags):
    """The body's smallest angle at an edge of its boundary and interface faces, within one region:
    the sum of the dihedral angles its tets of that tag have there, in degrees. No tet mesh of the
    body has a smallest dihedral angle above it (a tet on that edge with both faces on the
    boundary is at most that sharp)."""
    faces, _ = pair_faces(tets, tags)
    fe = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [0, 2]]])
    n = len(p) + 1
    boundary_edges = np.unique(fe[:, 0] * n + fe[:, 1])
    v = p[tets]
    tags = np.asarray(tags)
    keys, angles = [], []
    for i, j in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)):
        k, l = [x for x in range(4) if x not in (i, j)]
        e = v[:, j] - v[:, i]
        e = e / np.linalg.norm(e, axis=1, keepdims=True)
        u = v[:, k] - v[:, i]
        w = v[:, l] - v[:, i]
        u = u - e * np.einsum('ij,ij->i', u, e)[:, None]
        w = w - e * np.einsum('ij,ij->i', w, e)[:, None]
        cos = np.einsum('ij,ij->i', u, w) / (np.linalg.norm(u, axis=1) * np.linalg.norm(w, axis=1))
        a, b = np.minimum(tets[:, i], tets[:, j]), np.maximum(tets[:, i], tets[:, j])
        key = a * n + b
        on = np.isin(key, boundary_edges)
        keys.append(np.stack([key[on], tags[on]], axis=1))
        angles.append(np.degrees(np.arccos(np.clip(cos[on], -1, 1))))
    keys, angles = np.concatenate(keys), np.concatenate(angles)
    uniq, inv = np.unique(keys, axis=0, return_inverse=True)
    sums = np.zeros(len(uniq))
    np.add.at(sums, inv.ravel(), angles)
    return float(sums.min()) if len(sums) else 180.0
