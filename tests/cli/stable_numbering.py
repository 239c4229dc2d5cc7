#!/usr/bin/env python3
"""TR and TF numbering are the same at every remesh cycle (the numbering follows tags and geometry,
not the order of the cells). t5.msh (six regions, tags 1, 2, 3, 4, 10, 5 in the file's order) goes
through two cycles of `remesh`, boundary kept, and two with the surface remeshed (`--size auto`);
`extract --json` of the input and of every output must give:
- the TRs in ascending tag order (1, 2, 3, 4, 5, 10) with the same volumes (to 1e-9 kept, 1% remeshed);
- TF i with the same region tags on the same sides and its area within 1e-9 (kept) or 2% (remeshed)
  of the input's TF i, and the same surface tag as in the first cycle's output (remesh gives each
  untagged TF a tag of its own; the second cycle must keep them);
- every interface's normal pointing from the smaller tag into the larger (front = larger).

Usage: stable_numbering.py MESHBREP_CLI TESTS_DATA_DIR WORK_DIR
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tools'))
from cli_checks import Checks, extract_json, run_cli  # noqa: E402

CLI, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
checks = Checks(verbose=True)


def brep(path):
    j = extract_json(CLI, checks, path, path + ".json")
    pts = np.array(j["mesh"]["vertices"])
    tri = np.array(j["mesh"]["triangles"])
    a = 0.5 * np.linalg.norm(np.cross(pts[tri[:, 1]] - pts[tri[:, 0]], pts[tri[:, 2]] - pts[tri[:, 0]]), axis=1)
    area = np.bincount(np.array(j["mesh"]["triangle_face"]), weights=a, minlength=len(j["faces"]))
    tags = [r["tag"] for r in j["regions"]]
    side = lambda r: None if r is None else tags[r]  # noqa: E731
    faces = [(side(f["front_region"]), side(f["back_region"]), f["surface_tag"]) for f in j["faces"]]
    return tags, [r["volume"] for r in j["regions"]], faces, area


t5 = os.path.join(DATA, "volume", "t5.msh")
want = brep(t5)
checks.that(want[0] == [1, 2, 3, 4, 5, 10], "t5: TRs in tag order", str(want[0]))
interfaces = [(f, b) for f, b, _ in want[2] if f is not None and b is not None]
checks.that(len(interfaces) == 5 and all(f > b for f, b in interfaces), "t5: interfaces point into the larger tag",
            str(interfaces))
for label, extra, vol_tol, area_tol in (("kept", [], 1e-9, 1e-9), ("remeshed", ["--size", "auto"], 0.01, 0.02)):
    src, first_tags = t5, None
    for cycle in (1, 2):
        out = os.path.join(WORK, f"{label}{cycle}.msh")
        r, _ = run_cli(CLI, "remesh", src, "-o", out, *extra)
        if not checks.that(r.returncode == 0, f"{label} cycle {cycle}: remesh", r.stderr.strip()):
            break
        tags, vols, faces, area = brep(out)
        checks.that(tags == want[0], f"{label} cycle {cycle}: the same TR order", str(tags))
        checks.that(np.allclose(vols, want[1], rtol=vol_tol, atol=0), f"{label} cycle {cycle}: the same TR volumes")
        sides = [f[:2] for f in faces]
        checks.that(sides == [f[:2] for f in want[2]], f"{label} cycle {cycle}: TF i has the same sides",
                    f"{sides} against {[f[:2] for f in want[2]]}")
        first_tags = first_tags or [f[2] for f in faces]
        checks.that([f[2] for f in faces] == first_tags and None not in first_tags,
                    f"{label} cycle {cycle}: TF i has the first cycle's surface tag", str([f[2] for f in faces]))
        checks.that(len(area) == len(want[3]) and np.allclose(area, want[3], rtol=area_tol, atol=0),
                    f"{label} cycle {cycle}: TF i has the same area", f"{area} against {want[3]}")
        src = out
checks.finish("numbering stable through the cycles")
