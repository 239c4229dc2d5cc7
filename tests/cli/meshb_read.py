#!/usr/bin/env python3
"""Medit binary `.meshb` through the CLI, against files other programs write.

- meshio writes t5.msh as `.meshb` version 3 (32-bit ints, as it does for int32 cells) and
  version 4 (64-bit ints): each reads to t5.msh's BRep (`extract --json` summary, region tags and
  volumes) with its 13391 tets.
- tests/data/volume/pripyrtet.meshb (meshio, version 3: tets, prisms and pyramids, every ref 3)
  reads to pripyrtet.msh's BRep and volume, with the tag 3.
- Versions 1 (4-byte reals) and 2 (4-byte positions), and a big-endian file, are laid out here with
  numpy from libMeshb's description (a word 1, the version, then per keyword its code, the next
  keyword's position and its data): two tets with refs 7 and 9 sharing a face, plus a keyword the
  reader does not know, which it must skip by its position. Each reads to 5 points, 2 tets, tags
  7 and 9, volumes 1/6 and 1/3 (the second: |det((-1,1,0), (-1,0,1), (0,1,1))| / 6 = 2/6), with a note
  naming the skipped keyword.
- Cut short, a file fails with status 1 and one line naming it.

Usage: meshb_read.py MESHBREP_CLI TESTS_DATA_DIR WORK_DIR
"""
import os
import sys

import meshio
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, extract_json, run_cli  # noqa: E402

CLI, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
checks = Checks(verbose=True)


def brep(path):
    j = extract_json(CLI, checks, path, os.path.join(WORK, os.path.basename(path) + ".json"))
    if j is None:
        return None
    return j["summary"], [(t["tag"], round(t["volume"], 9)) for t in j["regions"]]


t5 = os.path.join(DATA, "volume", "t5.msh")
want = brep(t5)
m = meshio.read(t5)
tags = [np.asarray(a) for a in m.cell_data["gmsh:physical"]]
for version, itype in ((3, np.int32), (4, np.int64)):
    path = os.path.join(WORK, f"t5_v{version}.meshb")
    meshio.Mesh(m.points, [(c.type, c.data.astype(itype)) for c in m.cells],
                cell_data={"medit:ref": [t.astype(itype) for t in tags]}).write(path)
    checks.that(open(path, "rb").read(8)[4] == version, f"meshio wrote version {version}")
    got = brep(path)
    checks.that(got == want, f"meshio's v{version} .meshb reads to t5.msh's BRep", f"{got} against {want}")
    r, _ = run_cli(CLI, "info", path)
    checks.that("tet4: 13391" in r.stdout, f"v{version}: 13391 tets")

mixed, mixed_msh = brep(os.path.join(DATA, "volume", "pripyrtet.meshb")), brep(os.path.join(DATA, "volume", "pripyrtet.msh"))
checks.that(mixed is not None and mixed[0] == mixed_msh[0] and mixed[1] == [(3, mixed_msh[1][0][1])],
            "pripyrtet.meshb (tets, prisms, pyramids) reads to pripyrtet.msh's BRep and volume", f"{mixed} against {mixed_msh}")


def gmf(version, big_endian):
    """Two tets (refs 7, 9) sharing face 2-3-4, in libMeshb's layout; keyword 61 (Normals: unknown
    to the reader) between Vertices and Tetrahedra, to be skipped by its position."""
    e = ">" if big_endian else "<"
    real = np.dtype(e + ("f4" if version == 1 else "f8"))
    intg = np.dtype(e + ("i8" if version == 4 else "i4"))
    pos = np.dtype(e + ("i8" if version >= 3 else "i4"))
    word = np.dtype(e + "i4")
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], float)
    tets = np.array([[1, 2, 3, 4, 7], [5, 2, 4, 3, 9]])  # 1-based, ref last
    chunks = [np.array([1, version], word).tobytes()]
    size = lambda: sum(len(c) for c in chunks)

    def keyword(code, body):
        nxt = size() + word.itemsize + pos.itemsize + len(body)
        chunks.append(np.array([code], word).tobytes() + np.array([nxt], pos).tobytes() + body)

    keyword(3, np.array([3], word).tobytes())
    rows = b"".join(p.astype(real).tobytes() + np.array([0], intg).tobytes() for p in pts)
    keyword(4, np.array([len(pts)], intg).tobytes() + rows)
    keyword(61, np.array([1], intg).tobytes() + np.array([0.0, 0.0, 1.0], real).tobytes())
    keyword(8, np.array([len(tets)], intg).tobytes() + tets.astype(intg).tobytes())
    chunks.append(np.array([54], word).tobytes() + np.array([0], pos).tobytes())
    return b"".join(chunks)


for version, big in ((1, False), (2, False), (2, True), (3, True)):
    name = f"two_tets_v{version}{'_be' if big else ''}.meshb"
    path = os.path.join(WORK, name)
    open(path, "wb").write(gmf(version, big))
    got = brep(path)
    checks.that(got is not None and got[1] == [(7, round(1 / 6, 9)), (9, round(1 / 3, 9))],
                f"{name}: tags 7 and 9, volumes 1/6 and 1/3", str(got))
    r, _ = run_cli(CLI, "info", path)
    checks.that("nodes: 5" in r.stdout and "tet4: 2" in r.stdout, f"{name}: 5 nodes, 2 tets")
    checks.that("skipped Medit keyword code 61" in r.stdout + r.stderr, f"{name}: the unknown keyword is noted")

cut = os.path.join(WORK, "cut.meshb")
open(cut, "wb").write(open(os.path.join(WORK, "t5_v3.meshb"), "rb").read()[:5000])
r, _ = run_cli(CLI, "info", cut)
lines = r.stderr.strip().splitlines()
checks.that(r.returncode == 1 and len(lines) == 1 and lines[0].startswith(f"meshbrep: error: {cut}: byte "),
            "a .meshb cut short: status 1, one line naming it", r.stderr.strip())
checks.finish("all .meshb checks passed")
