"""meshbrep.remesh with the options of `meshbrep remesh` on the twisted two cubes of tests/data/loop:
features lent by the undeformed reference (as a path and as a mesh), the surface remeshed to the
median edge length or refined by TetGen. The output's region volumes, computed here with numpy from
the returned points and tets, are within 0.5% of the input's; its boundary triangles carry the
input's surface tags (none here: one generated tag per region pair, the same set as the input's
faces give); option errors are ValueError with the CLI's message."""
import os

import meshio
import numpy as np
import pytest

import meshbrep

DATA = os.environ["MESHBREP_TEST_DATA"]
CASE = os.path.join(DATA, "loop", "two_cubes_twisted")
INPUT, REFERENCE = os.path.join(CASE, "input.msh"), os.path.join(CASE, "reference.msh")


def tet_volumes(points, tets):
    a, b, c, d = (points[tets[:, i]] for i in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6


def region_volumes(mesh):
    """{region tag: volume} of the tets of a meshbrep.Mesh."""
    out = {}
    for (kind, cells), tags in zip(mesh.cells, mesh.cell_data["tag"]):
        if kind != "tetra":
            continue
        v = tet_volumes(np.asarray(mesh.points), np.asarray(cells))
        assert (v > 0).all()
        for t in np.unique(tags):
            out[int(t)] = out.get(int(t), 0.0) + float(v[tags == t].sum())
    return out


def surface_tags(mesh):
    return {int(t) for (kind, _), tags in zip(mesh.cells, mesh.cell_data["tag"]) if kind == "triangle" for t in tags}


@pytest.mark.parametrize("options", [dict(size="auto"),
                                     dict(size=0.12, surface="remesh", hausdorff=0.006, min_dihedral=8),
                                     dict(surface="refine", quality=1.5)])
def test_two_cubes_twisted_keep_volumes_and_tags(options):
    inp = meshbrep.read(INPUT)
    kept = meshbrep.remesh(inp, features_from=REFERENCE)  # the boundary kept: the input's own faces
    out = meshbrep.remesh(inp, features_from=meshbrep.read(REFERENCE), max_tets=2_000_000, **options)
    before, after = region_volumes(inp), region_volumes(out)
    assert sorted(before) == sorted(after) == [100, 107]
    for tag in before:
        assert abs(after[tag] / before[tag] - 1) < 0.005, (tag, before[tag], after[tag])
    assert surface_tags(out) == surface_tags(kept)
    assert set(np.unique(out.cell_data["face"][1])) == set(range(11))  # every TF of the body
    if "size" in options:
        assert any(n.startswith("surface: remeshed") for n in out.notes)


def test_region_options_and_errors():
    only = meshbrep.remesh(INPUT, features_from=REFERENCE, only_regions=[107], region_max_volume={107: 0.001})
    assert set(np.unique(only.cell_data["tag"][0])) == {107}
    assert len(only.cells[0][1]) >= 0.498 / 0.001
    skipped = meshbrep.remesh(INPUT, features_from=REFERENCE, skip_regions=[107])
    assert set(np.unique(skipped.cell_data["tag"][0])) == {100}
    with pytest.raises(ValueError, match=r"--surface remesh: needs --size H \(or auto\)"):
        meshbrep.remesh(INPUT, surface="remesh")
    with pytest.raises(ValueError, match=r"--size: must be a length > 0 or auto, got 'big'"):
        meshbrep.remesh(INPUT, size="big")
    with pytest.raises(ValueError, match=r"--refine-surface: contradicts --surface keep"):
        meshbrep.remesh(INPUT, surface="keep", refine_surface=True)
    with pytest.raises(ValueError, match=r"--only-regions: no region has tag 5"):
        meshbrep.remesh(INPUT, only_regions=[5])
    with pytest.raises(ValueError, match=r"--min-dihedral: the bound must be an angle from 0"):
        meshbrep.remesh(INPUT, min_dihedral=70)
    with pytest.raises(ValueError, match=r"--hausdorff: the distance must be positive"):
        meshbrep.remesh(INPUT, features_from=REFERENCE, hausdorff=-1.0)
    with pytest.raises(ValueError, match=r"--region-size"):
        meshbrep.remesh(INPUT, features_from=REFERENCE, region_size={5: 0.1})
    with pytest.raises(ValueError, match=r"--features-from needs the same node ids"):
        meshbrep.remesh(INPUT, features_from=os.path.join(DATA, "volume", "t5.msh"))


def test_size_field(tmp_path):
    # The two unit cubes with a node field h, finer (0.06) where x < 0.8: the surface there follows it.
    m = meshio.read(os.path.join(DATA, "cad-truth", "two_cubes", "volume.msh"))
    m.point_data = {"h": np.where(m.points[:, 0] < 0.8, 0.06, 0.24)}
    m.cell_data = {k: v for k, v in m.cell_data.items() if k.startswith("gmsh:")}
    src = str(tmp_path / "h.msh")
    meshio.write(src, m, file_format="gmsh22", binary=False)
    out = meshbrep.remesh(src, size=0.24, size_field="h", quality=1.4)
    p = np.asarray(out.points)
    tris = out.cells[1][1]
    fine = tris[np.all(p[tris][:, :, 0] < 0.5, axis=1)]
    e = np.linalg.norm(p[fine[:, 0]] - p[fine[:, 1]], axis=1)
    assert abs(np.median(e) / 0.06 - 1) < 0.3
    assert any(n.startswith("size field: h") for n in out.notes)
    with pytest.raises(ValueError, match=r"--size-field nosuch: no node field of that name \(the file has h\)"):
        meshbrep.remesh(src, size=0.24, size_field="nosuch")
