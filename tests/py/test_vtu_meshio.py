#!/usr/bin/env python3
"""Reads meshbrep's VTU output with meshio (an independent reader) and checks its arrays against
the BRep JSON: cell i of the triangles is MF i with `face` = its TF, `front_region_index`/
`back_region_index` = the TF's sides and `front_tag`/`back_tag` their region tags (the TR index + 1
where the JSON has none; -1 outside), `surface_tag` the TF's (-1: none), `front_shell`/`back_shell`
= the shells using the TF reversed/same, `shell` = back else front; the lines are the TE chains with
`edge`; point data `vertex` marks exactly the TVs; volume cells (when written) carry a
`region_index` that is a TR id and a `region` that is its tag."""
import sys

import meshio
import numpy as np

from meshbrep_outputs import Failures, load_brep, parse_args, prepare


def none_to(x, default=-1):
    return default if x is None else x


def check_vtu(path, brep, fail):
    m = meshio.read(path)
    mv = [tuple(p) for p in brep["mesh"]["vertices"]]
    pts = [tuple(p) for p in m.points]
    node = {p: i for i, p in enumerate(pts)}
    fail.check(all(p in node for p in mv), "a BRep mesh vertex is not a VTU point")
    if fail.items:
        return
    blocks = [(c.type, c.data, {k: m.cell_data[k][b] for k in m.cell_data}) for b, c in enumerate(m.cells)]
    types = [t for t, _, _ in blocks]
    fail.check(types[:2] == ["triangle", "line"] or types[:1] == ["triangle"], f"cell blocks {types}")

    tris = brep["mesh"]["triangles"]
    tf = brep["mesh"]["triangle_face"]
    faces = brep["faces"]
    front_shell = [-1] * len(faces)
    back_shell = [-1] * len(faces)
    for s, sh in enumerate(brep["shells"]):
        for u in sh["uses"]:
            (front_shell if u["orientation"] == "reversed" else back_shell)[u["face"]] = s
    _, conn, data = blocks[0]
    fail.check(len(conn) == len(tris), f"{len(conn)} triangles, the BRep mesh has {len(tris)}")
    region_tag = [none_to(r["tag"], i + 1) for i, r in enumerate(brep["regions"])]
    tag_of = lambda r: -1 if r is None else region_tag[r]  # noqa: E731
    want = {
        "face": tf,
        "front_region_index": [none_to(faces[f]["front_region"]) for f in tf],
        "back_region_index": [none_to(faces[f]["back_region"]) for f in tf],
        "front_tag": [tag_of(faces[f]["front_region"]) for f in tf],
        "back_tag": [tag_of(faces[f]["back_region"]) for f in tf],
        "surface_tag": [none_to(faces[f]["surface_tag"]) for f in tf],
        "front_shell": [front_shell[f] for f in tf],
        "back_shell": [back_shell[f] for f in tf],
        "shell": [back_shell[f] if back_shell[f] >= 0 else front_shell[f] for f in tf],
        "edge": [-1] * len(tf),
    }
    for name, values in want.items():
        fail.check(name in data and list(data[name]) == values, f"triangle array {name} differs from the JSON")
    same = all(tuple(node[mv[i]] for i in t) == tuple(int(x) for x in c) for t, c in zip(tris, conn))
    fail.check(same, "the triangles are not the BRep's MFs in order, with their orientation")

    want_lines, want_edge = [], []
    for e, edge in enumerate(brep["edges"]):
        chain = [node[mv[i]] for i in edge["mesh_vertices"]]
        want_lines += list(zip(chain, chain[1:]))
        want_edge += [e] * (len(chain) - 1)
    lines = [b for b in blocks if b[0] == "line"]
    got_lines = [tuple(int(x) for x in c) for c in lines[0][1]] if lines else []
    got_edge = list(lines[0][2]["edge"]) if lines else []
    fail.check(got_lines == want_lines, f"{len(got_lines)} lines, not the {len(want_lines)} TE mesh edges in order")
    fail.check(got_edge == want_edge, "line array edge differs from the TEs")
    if lines:
        fail.check(set(lines[0][2]["face"]) <= {-1}, "a line has a face")

    vertex = m.point_data["vertex"]
    want_vertex = np.full(len(pts), -1)
    for v, vert in enumerate(brep["vertices"]):
        want_vertex[node[mv[vert["mesh_vertex"]]]] = v
    fail.check(np.array_equal(vertex, want_vertex), "point array vertex does not mark exactly the TVs")

    cells = [b for b in blocks if b[0] not in ("triangle", "line")]
    n_cells = sum(len(c) for _, c, _ in cells)
    for t, c, d in cells:
        r, tags = d.get("region_index"), d.get("region")
        fail.check(r is not None and r.min() >= 0 and r.max() < len(brep["regions"]),
                   f"{t} cells without a valid region_index")
        fail.check(tags is not None and r is not None and list(tags) == [region_tag[i] for i in r],
                   f"{t} cells: region is not the tag of region_index")
    if cells:
        seen = set(np.concatenate([d["region_index"] for _, _, d in cells]).tolist())
        fail.check(seen == set(range(len(brep["regions"]))), f"regions of the cells {sorted(seen)}")
    return n_cells


def main():
    args = parse_args(__doc__)
    ok = True
    for name, prefix in prepare(args):
        brep = load_brep(prefix + ".json")
        for path in [prefix + ".vtu"] + ([prefix + ".ascii.vtu"] if not args.cli else []):
            fail = Failures()
            n_cells = check_vtu(path, brep, fail)
            if fail.report(path):
                print(f"ok {path}: {len(brep['mesh']['triangles'])} triangles, {brep['summary']['te']} TEs, "
                      f"{brep['summary']['tv']} TVs, {n_cells or 0} volume cells")
            ok &= not fail.items
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
