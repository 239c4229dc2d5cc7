# Fields in the Python module: the Mesh that read() and remesh() return has point_data and
# cell_data as meshio has them, and meshbrep.write writes a mesh's point_data / cell_data as its
# fields (MSH, VTU; .inp with a temperature), read back equal by meshbrep and by meshio.
import os

import meshio
import numpy as np
import pytest

import meshbrep

DATA = os.environ.get("MESHBREP_TEST_DATA", os.path.join(os.path.dirname(__file__), "..", "data"))


def two_cubes_with_fields():
    """The cad-truth two cubes as a meshio.Mesh with a scalar, a vector and a tensor on the points
    and a scalar and a tensor on the tets; NaN in some places."""
    m = meshbrep.read(os.path.join(DATA, "cad-truth", "two_cubes", "volume.msh"))
    n = len(m.points)
    x = np.asarray(m.points)
    T = x[:, 0] / 3 + 1e-300
    T[1] = np.nan
    U = np.column_stack([x[:, 0], -x[:, 1], x[:, 2] * 1e200])
    U[2, 1] = np.nan
    S = np.arange(9 * n, dtype=float).reshape(n, 9) / 7
    cells = [(t, np.asarray(c)) for t, c in m.cells]
    nt = [len(c) for t, c in cells]
    volume = [t in ("tetra", "hexahedron", "wedge", "pyramid") for t, c in cells]
    damage = [np.linspace(0, 1, k) / 3 if v else np.full(k, np.nan) for k, v in zip(nt, volume)]
    strain = [np.arange(9 * k, dtype=float).reshape(k, 9) / 11 if v else np.full((k, 9), np.nan) for k, v in zip(nt, volume)]
    return meshio.Mesh(x, cells, point_data={"T": T, "U": U, "S": S},
                       cell_data={"tag": m.cell_data["tag"], "damage": damage, "strain": strain})


def by_nodes(cells, data):
    """The rows of the tetra blocks of `data`, by the sorted nodes of their tets."""
    out = {}
    for (t, c), b in zip(cells, data):
        if t == "tetra":
            for nodes, row in zip(np.asarray(c), np.asarray(b)):
                out[tuple(sorted(nodes))] = row
    return out


def same(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)


@pytest.mark.parametrize("name,version", [("f.msh", "4.1"), ("f.msh", "2.2"), ("f.vtu", "4.1")])
def test_write_then_read_gives_the_fields(tmp_path, name, version):
    mesh = two_cubes_with_fields()
    path = str(tmp_path / name)
    assert meshbrep.write(mesh, path, msh_version=version) == []
    back = meshbrep.read(path)
    for k in ("T", "U", "S"):
        assert same(back.point_data[k], mesh.point_data[k]), k
    for k in ("damage", "strain"):
        # The MSH writer groups the tets by region: match them by their nodes.
        got = by_nodes([(t, c) for t, c in back.cells], back.cell_data[k])
        want = by_nodes([(c.type, c.data) for c in mesh.cells], mesh.cell_data[k])
        assert got.keys() == want.keys()
        assert all(same(got[n], want[n]) for n in want), k
        assert all(np.isnan(b).all() for (t, c), b in zip(back.cells, back.cell_data[k]) if t == "triangle")
    m = back.to_meshio()
    assert set(m.point_data) == {"T", "U", "S"}


def test_meshio_reads_the_written_point_data(tmp_path):
    mesh = two_cubes_with_fields()
    mesh.cell_data = {"tag": mesh.cell_data["tag"]}  # meshio wants MSH element data on every element
    for name in ("m.msh", "m.vtu"):
        path = str(tmp_path / name)
        meshbrep.write(mesh, path)
        m = meshio.read(path)
        for k in ("T", "U", "S"):
            assert same(m.point_data[k], mesh.point_data[k]), (name, k)


def test_medit_notes_the_fields_and_inp_writes_the_temperature(tmp_path):
    mesh = two_cubes_with_fields()
    notes = meshbrep.write(mesh, str(tmp_path / "m.mesh"))
    assert notes == ["node fields S, T, U and cell fields damage, strain not written (Medit holds no fields)"]
    inp = tmp_path / "m.inp"
    notes = meshbrep.write(mesh, str(inp), temperature="T")
    assert any("1 nodes have no value of 'T'" in n for n in notes)
    text = inp.read_text()
    assert "*INITIAL CONDITIONS, TYPE=TEMPERATURE" in text
    back = meshbrep.read(str(inp))
    assert same(back.points, mesh.points)
    with pytest.raises(OSError, match="no node field 'nothere'"):
        meshbrep.write(mesh, str(tmp_path / "bad.inp"), temperature="nothere")
    assert not (tmp_path / "bad.inp").exists()
