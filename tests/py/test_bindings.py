# Python bindings: meshbrep.read / extract / remesh and the BRep as numpy arrays, on
# cad-truth cases and real multi-material meshes, compared with the CLI's JSON and round-tripped
# through meshio. Run by CTest with PYTHONPATH = the built module, MESHBREP_CLI, MESHBREP_TEST_DATA.
import json
import os
import subprocess

import meshio
import numpy as np
import pytest

import meshbrep

DATA = os.environ.get("MESHBREP_TEST_DATA", os.path.join(os.path.dirname(__file__), "..", "data"))
CLI = os.environ.get("MESHBREP_CLI", "meshbrep")
CASES = ["cube", "two_cubes"]


def truth(case):
    with open(os.path.join(DATA, "cad-truth", case, "truth.json")) as f:
        return json.load(f)


def cli_json(path, tmp_path, crease=30, extra=()):
    out = tmp_path / "brep.json"
    subprocess.run([CLI, "extract", path, "--json", str(out), "--crease", str(crease), *extra], check=True,
                   capture_output=True)
    with open(out) as f:
        return json.load(f)


def tet_volumes(points, tets):
    p = points[tets]
    return np.abs(np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]))) / 6


def volumes_by_tag(points, tets, tags):
    v = tet_volumes(np.asarray(points), np.asarray(tets))
    tags = np.asarray(tags).ravel()
    return {int(t): float(v[tags == t].sum()) for t in np.unique(tags)}


def same_as_cli(brep, js):
    s = js["summary"]
    assert brep.summary == {k: s[k] for k in ("tv", "te", "tl", "tf", "ts", "tr")}
    np.testing.assert_array_equal(brep.triangles, np.array(js["mesh"]["triangles"]))
    np.testing.assert_allclose(brep.points, np.array(js["mesh"]["vertices"]), rtol=0, atol=0)
    np.testing.assert_array_equal(brep.triangle_face, np.array(js["mesh"]["triangle_face"]))
    regions = [[-1 if f[k] is None else f[k] for k in ("front_region", "back_region")] for f in js["faces"]]
    np.testing.assert_array_equal(brep.face_regions, np.array(regions).reshape(-1, 2))
    np.testing.assert_allclose(brep.region_volume, [r["volume"] for r in js["regions"]], rtol=1e-12)
    ends = np.array([e["vertices"] for e in js["edges"]]).reshape(-1, 2)
    np.testing.assert_array_equal(brep.edge_ends, ends)


@pytest.mark.parametrize("case", CASES)
def test_cad_truth_volume_matches_truth_and_cli(case, tmp_path):
    path = os.path.join(DATA, "cad-truth", case, "volume.mesh")
    t = truth(case)
    brep = meshbrep.extract(path, crease=t["crease_deg"])
    assert brep.verify_ok and brep.shells_ok
    for k in ("tf", "te", "tr", "ts"):
        assert brep.summary[k] == t["counts"][k], k
    vols = dict(zip(brep.region_tag.tolist(), brep.region_volume.tolist()))
    for tag, r in t["regions"].items():
        assert vols[int(tag)] == pytest.approx(r["volume"], rel=1e-9)
    same_as_cli(brep, cli_json(path, tmp_path, t["crease_deg"]))


@pytest.mark.parametrize("case", CASES)
def test_cad_truth_surface_matches_cli(case, tmp_path):
    path = os.path.join(DATA, "cad-truth", case, "surface.stl")
    t = truth(case)
    brep = meshbrep.extract(path, crease=t["crease_deg"])
    assert brep.summary["tr"] == t["surface_counts"]["tr"]
    assert brep.summary["ts"] == t["surface_counts"]["ts"]
    same_as_cli(brep, cli_json(path, tmp_path, t["crease_deg"]))


@pytest.mark.parametrize("case", CASES)
def test_order_morton_matches_cli(case, tmp_path):
    path = os.path.join(DATA, "cad-truth", case, "surface.stl")
    t = truth(case)
    brep = meshbrep.extract(path, crease=t["crease_deg"], order="morton")
    js = cli_json(path, tmp_path, t["crease_deg"], ("--order", "morton"))
    same_as_cli(brep, js)
    np.testing.assert_array_equal(brep.triangle_polygon, np.array(js["mesh"]["triangle_polygon"]))
    plain = meshbrep.extract(path, crease=t["crease_deg"], order="input")
    np.testing.assert_array_equal(plain.triangle_polygon, np.arange(len(plain.triangles)))
    default = meshbrep.extract(path, crease=t["crease_deg"])  # order="auto": Morton for polygon files
    assert (default.order, brep.order, plain.order) == ("morton", "morton", "input")
    assert js["options"]["order"] == "morton"
    np.testing.assert_array_equal(default.triangle_polygon, brep.triangle_polygon)
    np.testing.assert_array_equal(default.triangles, brep.triangles)
    assert sorted(brep.triangle_polygon) == list(range(len(brep.triangles)))
    assert brep.summary == plain.summary
    with pytest.raises(meshbrep.InvalidInput):
        meshbrep.extract(path, order="hilbert")


def test_remesh_order_matches_cli(tmp_path):
    # remesh(order=...) builds the BRep in that order, as meshbrep remesh --order does: the same
    # TetGen input, so the same counts; either order keeps both cubes' volumes
    path = os.path.join(DATA, "cad-truth", "two_cubes", "surface.stl")
    t = truth("two_cubes")
    counts = {}
    for order in ("input", "morton"):
        out = meshbrep.remesh(path, crease=t["crease_deg"], quality=2.0, order=order)
        p = subprocess.run([CLI, "remesh", path, "-o", str(tmp_path / f"{order}.msh"), "--crease", str(t["crease_deg"]),
                            "--quality", "2", "--order", order], check=True, capture_output=True, text=True)
        line = next(x for x in p.stdout.splitlines() if x.startswith("output: "))
        tets, tris = len(out.cells[0][1]), len(out.cells[1][1])
        assert f" {tets} tets, {tris} triangles" in line, line
        vols = volumes_by_tag(out.points, out.cells[0][1], out.cell_data["tag"][0])
        counts[order] = sorted(vols.values())
    for a, b in zip(counts["input"], counts["morton"]):
        assert a == pytest.approx(b, rel=1e-9)
    with pytest.raises(meshbrep.InvalidInput):
        meshbrep.remesh(path, order="hilbert")


def test_arrays_are_views_of_the_brep():
    brep = meshbrep.extract(os.path.join(DATA, "cad-truth", "cube", "volume.mesh"))
    pts = brep.points
    assert pts.base is not None and not pts.flags.writeable and pts.dtype == np.float64
    assert pts.shape == (len(brep.triangle_face) // 2 + 2, 3)  # closed genus-0 surface: V = F/2 + 2
    del brep  # the array keeps the BRep alive
    assert np.isfinite(pts).all()


def test_real_multi_material_mesh_read_extract_remesh():
    # nested_cubes.msh (mfem): 520 tets, physical 1 (outer, 350) and 2 (inner, 170), 240 tagged
    # boundary/interface triangles; the inner cube is one closed shell inside the outer region.
    path = os.path.join(DATA, "volume", "nested_cubes.msh")
    m = meshbrep.read(path)
    assert m.kind == "volume"
    blocks = dict((t, a) for t, a in m.cells)
    assert blocks["tetra"].shape == (520, 4)
    tags = dict(zip([t for t, _ in m.cells], m.cell_data["tag"]))
    assert sorted(np.unique(tags["tetra"], return_counts=True)[1].tolist()) == [170, 350]

    brep = meshbrep.extract(m)
    assert brep.verify_ok and brep.shells_ok
    assert brep.summary["tr"] == 2
    inner = int(np.flatnonzero(brep.region_tag == 2)[0])
    inner_shells = brep.region_shells[1][brep.region_shells[0][inner]:brep.region_shells[0][inner + 1]]
    assert len(inner_shells) == 1
    assert len(brep.faces_between(1, 2)) >= 1

    log = []
    out = meshbrep.remesh(m, quality=2.0, log=lambda stage, msg: log.append((stage, msg)))
    assert any(stage == "remesh" for stage, _ in log)
    tet_tags = out.cell_data["tag"][0]
    before = volumes_by_tag(m.points, blocks["tetra"], tags["tetra"])
    after = volumes_by_tag(out.points, out.cells[0][1], tet_tags)
    assert before.keys() == after.keys() == {1, 2}
    for k in before:
        assert after[k] == pytest.approx(before[k], rel=1e-9)
    # Every new triangle lies on a TF of the BRep.
    assert (out.cell_data["face"][1] >= 0).all()
    assert out.cell_data["face"][1].max() < brep.summary["tf"]
    # Zero-copy: the arrays are owned by capsules, not copies.
    assert not out.points.flags.owndata and out.points.base is not None


def test_meshio_round_trip(tmp_path):
    path = os.path.join(DATA, "volume", "beam-tet.vtk")  # mfem beam: 48 tets, materials 1 and 2
    m = meshio.read(path)
    key = "material" if "material" in m.cell_data else next(iter(m.cell_data))
    brep_meshio = meshbrep.extract(m, tag=key)
    brep_file = meshbrep.extract(path)
    assert brep_meshio.summary == brep_file.summary
    np.testing.assert_allclose(np.sort(brep_meshio.region_volume), np.sort(brep_file.region_volume))

    out = meshbrep.remesh(m, tag=key, max_volume=0.05)
    mo = out.to_meshio()
    assert isinstance(mo, meshio.Mesh)
    f = tmp_path / "remeshed.vtu"
    meshio.write(f, mo)
    back = meshio.read(f)
    np.testing.assert_allclose(back.points, out.points)
    np.testing.assert_array_equal(back.cells_dict["tetra"], out.cells[0][1])
    np.testing.assert_array_equal(back.cell_data_dict["tag"]["tetra"], out.cell_data["tag"][0])
    np.testing.assert_array_equal(back.cell_data_dict["face"]["triangle"], out.cell_data["face"][1])
    before = volumes_by_tag(m.points, m.cells_dict["tetra"], np.concatenate(
        [d for (c, d) in zip(m.cells, m.cell_data[key]) if c.type == "tetra"]))
    after = volumes_by_tag(back.points, back.cells_dict["tetra"], back.cell_data_dict["tag"]["tetra"])
    assert before.keys() == after.keys()
    for k in before:
        assert after[k] == pytest.approx(before[k], rel=1e-9)
    # And the remeshed mesh goes back in: same regions, same BRep face count.
    again = meshbrep.extract(back, tag="tag")
    assert again.summary["tr"] == brep_file.summary["tr"]

    surf = brep_file.to_meshio()
    meshio.write(tmp_path / "brep.vtu", surf)
    s2 = meshio.read(tmp_path / "brep.vtu")
    np.testing.assert_array_equal(s2.cell_data["face"][0], brep_file.triangle_face)


def test_errors_are_typed(tmp_path):
    with pytest.raises(meshbrep.IoError):
        meshbrep.read(str(tmp_path / "missing.msh"))
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    bad = meshio.Mesh(pts, [("tetra", np.array([[0, 1, 2, 4]]))])
    with pytest.raises(meshbrep.InvalidInput, match=r"cell 0 \(block 0, tet 0\): node 4 out of range \[0, 3\]"):
        meshbrep.extract(bad)
    assert issubclass(meshbrep.InvalidInput, ValueError)


def test_refined_curved_surface_passes_verification():
    # t5 with the surface refined to quality 1.5: TetGen splits the curved interfaces' triangles
    # and merges none, so every region keeps its volume (RemeshError would say otherwise).
    out = meshbrep.remesh(os.path.join(DATA, "volume", "t5.msh"), refine_surface=True, quality=1.5)
    assert len(out.cells[0][1]) > 13391
    assert issubclass(meshbrep.RemeshError, RuntimeError)
    assert not issubclass(meshbrep.RemeshError, meshbrep.InvalidInput)


def test_remesh_guards():
    cube = os.path.join(DATA, "cad-truth", "cube", "surface.stl")
    with pytest.raises(meshbrep.InvalidInput, match=r"--quality: .* at least 1\.0"):
        meshbrep.remesh(cube, quality=0.5)
    with pytest.raises(meshbrep.InvalidInput, match=r"at least 1000000 tets.*--max-tets 1000 allows"):
        meshbrep.remesh(cube, max_volume=1e-6, max_tets=1000)
    with pytest.raises(meshbrep.TetgenError, match=r"TetGen needed more memory than --max-tets 1000 allows"):
        meshbrep.remesh(cube, tetgen="a1e-7", max_tets=1000)
    assert len(meshbrep.remesh(cube, max_volume=0.01, max_tets=100000).cells[0][1]) > 100


def test_face_tags_and_outside_on_t5():
    """t5: five inclusions (tags 1..5) in a matrix (10) whose outer box faces the outside. face_tags
    gives the region tags of each TF's two sides, -1 (meshbrep.OUTSIDE) for the outside, checked
    here against face_regions and region_tag by hand; faces_between takes OUTSIDE too."""
    brep = meshbrep.extract(os.path.join(DATA, "volume", "t5.msh"))
    assert meshbrep.OUTSIDE == -1
    ft, fr = brep.face_tags, brep.face_regions
    assert ft.shape == fr.shape
    for (tf, tb), (rf, rb) in zip(ft, fr):
        assert tf == (-1 if rf < 0 else brep.region_tag[rf])
        assert tb == (-1 if rb < 0 else brep.region_tag[rb])
    pairs = {tuple(sorted(p)) for p in ft.tolist()}
    assert pairs == {(-1, 10), (1, 10), (2, 10), (3, 10), (4, 10), (5, 10)}
    outer = brep.faces_between(10, meshbrep.OUTSIDE)
    assert sorted(outer) == sorted(i for i, p in enumerate(ft.tolist()) if sorted(p) == [-1, 10])
    assert brep.faces_between(1, 10) == [i for i, p in enumerate(ft.tolist()) if sorted(p) == [1, 10]]
    cd = brep.to_meshio().cell_data
    assert set(np.unique(cd["front_tag"][0])) | set(np.unique(cd["back_tag"][0])) == {-1, 1, 2, 3, 4, 5, 10}
