"""meshbrep.Mesh as meshio users expect it: built from arrays or from a meshio.Mesh, back to
meshio (tags kept through Gmsh's writer), written in the CLI's formats, with names, a repr, and
errors that are the built-in kinds."""
import os

import meshio
import numpy as np
import pytest

import meshbrep

DATA = os.environ.get("MESHBREP_TEST_DATA", os.path.join(os.path.dirname(__file__), "..", "data"))
TWO_TETS = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1.0]])


def two_tets(**kw):
    # tets (0,1,2,3) and (4,1,3,2) share the face 1-2-3; volumes 1/6 and 1/3 (hand count)
    return meshbrep.Mesh(TWO_TETS, [("tetra", np.array([[0, 1, 2, 3], [4, 1, 3, 2]]))],
                         cell_data={"tag": [np.array([7, 9])]}, **kw)


def test_mesh_from_arrays_extracts_like_a_file():
    m = two_tets(point_data={"T": TWO_TETS[:, 0] * 2})
    assert m.kind == "volume" and m.format == "python"
    b = meshbrep.extract(m)
    assert b.summary["tr"] == 2 and b.verify_ok
    assert sorted(zip(b.region_tag.tolist(), np.round(b.region_volume, 12).tolist())) == [(7, round(1 / 6, 12)), (9, round(1 / 3, 12))]
    assert "2 tetra" in repr(m) and "point_data ['T']" in repr(m)
    assert repr(b).startswith("<meshbrep.Brep 5 TV")


def test_cells_as_dict_and_2d_points():
    m = meshbrep.Mesh(np.array([[0, 0], [1, 0], [0, 1.0]]), {"triangle": np.array([[0, 1, 2]])})
    assert m.points.shape == (3, 3) and np.all(m.points[:, 2] == 0)
    assert m.kind == "surface"


@pytest.mark.parametrize("bad, what", [
    (dict(cells=[("tetra", np.array([[0, 1, 2, 9]]))]), "refers to point 9 of 5"),
    (dict(cells=[("tetra", np.array([[0, 1, 2, 3]]))], cell_data={"tag": [np.array([1, 2])]}), "has 2 values for 1 cells"),
    (dict(cells=[("tetra", np.array([[0, 1, 2, 3]]))], point_data={"T": np.zeros(3)}), "has 3 values for 5 points"),
])
def test_bad_arrays_are_value_errors(bad, what):
    with pytest.raises(ValueError, match=what):
        meshbrep.Mesh(TWO_TETS, **bad)


def test_from_meshio_and_back_keeps_tags_and_names(tmp_path):
    src = os.path.join(DATA, "volume", "two_boxes_41a.msh")
    m = meshbrep.Mesh.from_meshio(meshio.read(src))
    b = meshbrep.extract(m)
    assert sorted(b.region_tag.tolist()) == [1, 2]
    r = meshbrep.read(src)
    assert {k: v.tolist() for k, v in r.field_data.items()} == {"left": [1, 3], "right": [2, 3], "skin": [10, 2]}
    out = str(tmp_path / "boxes22.msh")
    r.to_meshio().write(out, file_format="gmsh22")
    back = meshbrep.read(out)  # meshio wrote it; meshbrep's MSH reader reads the physical tags back
    tets = [np.asarray(t) for (kind, _), t in zip(back.cells, back.cell_data["tag"]) if kind == "tetra"]
    want = [np.asarray(t) for (kind, _), t in zip(r.cells, r.cell_data["tag"]) if kind == "tetra"]
    assert np.array_equal(np.concatenate(tets), np.concatenate(want))
    assert set(back.field_data) == {"left", "right", "skin"}


def test_write_in_the_cli_formats(tmp_path):
    m = two_tets(point_data={"T": np.arange(5.0)})
    for ext in ("msh", "vtu", "mesh", "inp"):
        path = str(tmp_path / f"two.{ext}")
        notes = m.write(path)
        back = meshbrep.read(path)
        tags = np.concatenate([t for (kind, _), t in zip(back.cells, back.cell_data["tag"]) if kind == "tetra"])
        if ext == "inp":  # the deck names its ELSETs REGION_<tag>; the reader numbers the sets
            assert set(back.field_data) == {"REGION_7", "REGION_9"}
        else:
            assert sorted(tags.tolist()) == [7, 9], ext
        if ext in ("msh", "vtu"):
            assert np.array_equal(back.point_data["T"], np.arange(5.0)), ext
        else:
            assert any("T" in n for n in notes), ext  # the formats without fields say what they left out


def test_errors_are_the_built_in_kinds():
    with pytest.raises(FileNotFoundError) as e:
        meshbrep.read("/no/such/dir/mesh.msh")
    assert e.value.errno == 2 and e.value.filename == "/no/such/dir/mesh.msh"
    assert isinstance(e.value, meshbrep.IoError) and isinstance(e.value, meshbrep.FileNotFound)
    with pytest.raises(OSError):
        meshbrep.read(os.path.join(DATA, "bad", "volume", "vtu_nan.vtu"))
    assert issubclass(meshbrep.IoError, OSError) and issubclass(meshbrep.InvalidInput, ValueError)


def test_brep_arrays_are_read_only_and_version():
    b = meshbrep.extract(os.path.join(DATA, "volume", "t5.msh"))
    for name in ("points", "triangles", "face_regions", "face_tags", "region_tag", "region_volume", "face_surface_tag"):
        assert not getattr(b, name).flags.writeable, name
    with pytest.raises(ValueError):
        b.face_tags[0, 0] = 3
    assert meshbrep.__version__ == "0.1.0"


def test_remesh_carries_the_fields_like_the_cli():
    """The twisted two cubes' state (T = 300 + 50 x - 20 y + 5 z, eps per region): remesh carries it
    by default, T exact at the new nodes, eps its region's value; fields=[] drops it; a name the
    input lacks is an InvalidInput."""
    d = os.path.join(DATA, "loop", "two_cubes_twisted")
    m = meshbrep.read(os.path.join(d, "input.msh"))
    out = meshbrep.remesh(m, features_from=os.path.join(d, "reference.msh"), size=0.134, quality=1.4)
    p, T = out.points, out.point_data["T"]
    assert np.abs(T - (300 + 50 * p[:, 0] - 20 * p[:, 1] + 5 * p[:, 2])).max() < 1e-9 * 300
    tets = [i for i, (kind, _) in enumerate(out.cells) if kind == "tetra"][0]
    tags, eps = out.cell_data["tag"][tets], out.cell_data["eps"][tets]
    assert np.array_equal(eps, 0.1 * tags)
    assert any(n.startswith("fields: carried region by region") for n in out.notes)
    assert meshbrep.remesh(m, fields=[], quality=1.4).point_data == {}
    with pytest.raises(ValueError, match="no field 'nope'"):
        meshbrep.remesh(m, fields=["nope"])
    with pytest.raises(ValueError, match="transfer"):
        meshbrep.remesh(m, transfer="best")
