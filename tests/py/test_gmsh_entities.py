#!/usr/bin/env python3
"""Opens meshbrep's MSH output with Gmsh's own reader and checks it against the BRep JSON:
entity counts; getBoundary of every curve, surface and volume equals the TE ends, the loops' TEUs
and the shells' TFUs with their signs; the elements classified on the entities are exactly the
BRep's triangles (per TF, same orientation), TE mesh edges (per TE, chain order) and TVs; each node
once; a physical volume per region tag. The binary file must read back identical to the ASCII one."""
import sys

import gmsh

from meshbrep_outputs import Failures, load_brep, parse_args, prepare, signed


def coords_of(tags, xyz):
    return [tuple(xyz[t]) for t in tags]


def canonical(tri):
    """The rotation of an oriented triangle starting at its smallest corner."""
    k = tri.index(min(tri))
    return tri[k:] + tri[:k]


def first_uses(uses):
    """Gmsh's reader keeps only the first use of an entity listed twice in a bounding list (a seam
    TE used both ways by one TF, a sheet TF used twice by one TR); it does the same with the seams
    of its own OpenCASCADE spheres read back from MSH. The file itself lists every use."""
    seen, out = set(), []
    for d, t in uses:
        if abs(t) not in seen:
            seen.add(abs(t))
            out.append((d, t))
    return out


def node_table():
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    return tags, {int(t): (xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]) for i, t in enumerate(tags)}


def check_msh(msh, brep, fail):
    gmsh.clear()
    gmsh.open(msh)
    s = brep["summary"]
    for dim, key in enumerate(("tv", "te", "tf", "tr")):
        fail.check(len(gmsh.model.getEntities(dim)) == s[key],
                   f"{len(gmsh.model.getEntities(dim))} entities of dimension {dim}, BRep has {s[key]} {key}")
    if fail.items:
        return
    mv = [tuple(p) for p in brep["mesh"]["vertices"]]
    tags, xyz = node_table()
    fail.check(len(set(tags)) == len(tags), "a node tag appears twice")
    per_entity = sum(len(gmsh.model.mesh.getNodes(d, t)[0]) for d, t in gmsh.model.getEntities())
    fail.check(per_entity == len(tags), f"nodes per entity sum to {per_entity}, {len(tags)} in all")

    for v, vert in enumerate(brep["vertices"]):
        types, _, nodes = gmsh.model.mesh.getElements(0, v + 1)
        ok = list(types) == [15] and len(nodes[0]) == 1 and xyz[int(nodes[0][0])] == mv[vert["mesh_vertex"]]
        fail.check(ok, f"point {v + 1} is not TV {v}'s MV")

    for e, edge in enumerate(brep["edges"]):
        a, b = edge["vertices"]
        bnd = gmsh.model.getBoundary([(1, e + 1)], combined=False, oriented=True)
        fail.check([(d, abs(t)) for d, t in bnd] == [(0, a + 1), (0, b + 1)],
                   f"curve {e + 1} bounded by {bnd}, TE {e} runs from TV {a} to TV {b}")
        types, _, nodes = gmsh.model.mesh.getElements(1, e + 1)
        chain = [mv[i] for i in edge["mesh_vertices"]]
        want = list(zip(chain, chain[1:]))
        got = []
        if len(types):
            fail.check(list(types) == [1], f"curve {e + 1} holds elements of types {list(types)}")
            c = coords_of(nodes[0], xyz)
            got = list(zip(c[0::2], c[1::2]))
        fail.check(got == want, f"curve {e + 1}: {len(got)} lines, not TE {e}'s {len(want)} mesh edges in order")

    tris = brep["mesh"]["triangles"]
    by_face = {}
    for t, f in enumerate(brep["mesh"]["triangle_face"]):
        by_face.setdefault(f, []).append(canonical([mv[i] for i in tris[t]]))
    total = 0
    for f, face in enumerate(brep["faces"]):
        want = first_uses([(1, signed(u["edge"], u["orientation"]))
                           for l in face["loops"] for u in brep["loops"][l]["uses"]])
        bnd = gmsh.model.getBoundary([(2, f + 1)], combined=False, oriented=True)
        fail.check(list(bnd) == want, f"surface {f + 1} bounded by {list(bnd)}, TF {f}'s loops give {want}")
        types, _, nodes = gmsh.model.mesh.getElements(2, f + 1)
        got = []
        if len(types):
            fail.check(list(types) == [2], f"surface {f + 1} holds elements of types {list(types)}")
            c = coords_of(nodes[0], xyz)
            got = [canonical(c[k:k + 3]) for k in range(0, len(c), 3)]
        total += len(got)
        fail.check(sorted(got) == sorted(by_face.get(f, [])),
                   f"surface {f + 1}: its {len(got)} triangles are not TF {f}'s {len(by_face.get(f, []))}")
    fail.check(total == len(tris), f"{total} triangles on surfaces, the mesh has {len(tris)}")

    for r, region in enumerate(brep["regions"]):
        want = first_uses([(2, signed(u["face"], u["orientation"]))
                           for sh in region["shells"] for u in brep["shells"][sh]["uses"]])
        bnd = gmsh.model.getBoundary([(3, r + 1)], combined=False, oriented=True)
        fail.check(list(bnd) == want, f"volume {r + 1} bounded by {list(bnd)}, TR {r}'s shells give {want}")

    tags_in = [reg["tag"] for reg in brep["regions"]]
    if all(t is None for t in tags_in):
        want_groups = {r + 1: [r + 1] for r in range(len(tags_in))}
    else:
        want_groups = {}
        for r, t in enumerate(tags_in):
            if t is not None and t > 0:
                want_groups.setdefault(t, []).append(r + 1)
    got_groups = {t: sorted(gmsh.model.getEntitiesForPhysicalGroup(3, t)) for _, t in gmsh.model.getPhysicalGroups(3)}
    fail.check(got_groups == want_groups, f"physical volumes {got_groups}, region tags give {want_groups}")


def bounding_box(d, t):
    try:  # Gmsh computes it from the entity's own nodes: a volume without cells has none
        return list(gmsh.model.getBoundingBox(d, t))
    except Exception:
        return None


def snapshot(msh):
    """Everything Gmsh holds after reading MSH, for comparing two files."""
    gmsh.clear()
    gmsh.open(msh)
    snap = {}
    for d, t in gmsh.model.getEntities():
        tags, xyz, _ = gmsh.model.mesh.getNodes(d, t)
        types, etags, enodes = gmsh.model.mesh.getElements(d, t)
        bnd = gmsh.model.getBoundary([(d, t)], combined=False, oriented=True) if d else []
        snap[(d, t)] = (list(tags), list(xyz), list(types), [list(x) for x in etags],
                        [list(x) for x in enodes], list(bnd), list(gmsh.model.getPhysicalGroupsForEntity(d, t)),
                        bounding_box(d, t))
    for d, t in gmsh.model.getPhysicalGroups():
        snap[("physical", d, t)] = gmsh.model.getPhysicalName(d, t)
    return snap


def main():
    args = parse_args(__doc__)
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    ok = True
    for name, prefix in prepare(args):
        fail = Failures()
        brep = load_brep(prefix + ".json")
        check_msh(prefix + ".msh", brep, fail)
        fail.check(snapshot(prefix + ".bin.msh") == snapshot(prefix + ".msh"),
                   "the binary file does not read back as the ASCII one")
        s = brep["summary"]
        if fail.report(name):
            print(f"ok {name}: {s['tv']} points, {s['te']} curves, {s['tf']} surfaces, {s['tr']} volumes; "
                  f"{len(brep['mesh']['triangles'])} triangles classified; binary == ASCII")
        ok &= not fail.items
    gmsh.finalize()
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
