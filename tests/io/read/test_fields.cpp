// Fields read with a volume mesh: MSH $NodeData / $ElementData (ASCII and, through meshio, 4.1
// binary) and VTK / VTU point and cell data, checked against the formulas the test data was made
// with (tests/data/loop/SOURCES.md), computed here from the mesh's own coordinates and tags.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "meshbrep/read.hpp"

using namespace meshbrep;

namespace {

const std::string kData = MESHBREP_TEST_DATA;

VolumeMesh read_volume(const std::string& path, ReadReport* report = nullptr) {
    MeshInput in = read_mesh(path);
    REQUIRE(in.is_volume());
    if (report) *report = in.report;
    return std::get<VolumeMesh>(std::move(in.mesh));
}

bool has_note(const ReadReport& r, const std::string& text) {
    return std::any_of(r.notes.begin(), r.notes.end(), [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

const MeshField& field(const std::map<std::string, MeshField>& fields, const std::string& name) {
    auto it = fields.find(name);
    REQUIRE(it != fields.end());
    return it->second;
}

bool near(double a, double b, double tol = 1e-9) { return std::abs(a - b) <= tol * std::max(1.0, std::abs(b)); }

// two_cubes_twisted's solver state: T = 300 + 50 x - 20 y + 5 z per node, eps = 0.1 x the region
// tag (of TAGS: the original file's) and sig = 100 x the centroid's x per tet.
void check_two_cubes_fields(const VolumeMesh& m, const VolumeMesh& tags, double tol) {
    REQUIRE(m.points.size() == 2247);
    REQUIRE(m.num_cells() == 9910);
    const MeshField& t = field(m.node_fields, "T");
    REQUIRE(t.components == 1);
    REQUIRE(t.values.size() == m.points.size());
    std::size_t bad = 0;
    for (MeshVertexId v : m.points.ids()) {
        const Point& p = m.points[v];
        bad += !near(t.values[v.value], 300 + 50 * p[0] - 20 * p[1] + 5 * p[2], tol);
    }
    CHECK(bad == 0);
    const MeshField& eps = field(m.cell_fields, "eps");
    const MeshField& sig = field(m.cell_fields, "sig");
    REQUIRE(eps.values.size() == m.num_cells());
    REQUIRE(sig.values.size() == m.num_cells());
    std::size_t bad_eps = 0, bad_sig = 0;
    for (CellId c : m.cell_ids()) {
        bad_eps += !near(eps.values[c.value], 0.1 * tags.cell_tag[c], tol);
        double x = 0;
        for (MeshVertexId v : m.cell_nodes[c]) x += m.points[v][0];
        bad_sig += !near(sig.values[c.value], 100 * x / 4, tol);
    }
    CHECK(bad_eps == 0);
    CHECK(bad_sig == 0);
}

}  // namespace

TEST_CASE("MSH 2.2 ascii: two_cubes_twisted's T, eps and sig match their formulas", "[fields][msh]") {
    ReadReport r;
    const VolumeMesh m = read_volume(kData + "/loop/two_cubes_twisted/input.msh", &r);
    check_two_cubes_fields(m, m, 1e-12);
    CHECK(m.node_fields.size() == 1);
    CHECK(m.cell_fields.size() == 2);
}

TEST_CASE("MSH: the last time step wins, missing entries are NaN, non-cells are dropped", "[fields][msh]") {
    ReadReport r;
    const VolumeMesh m = read_volume(kData + "/fields/tiny_fields.msh", &r);
    REQUIRE(m.points.size() == 5);
    REQUIRE(m.num_cells() == 1);
    const MeshField& t = field(m.node_fields, "T");  // step 1 covers nodes 10-40 only
    REQUIRE(t.values.size() == 5);
    CHECK(t.values[0] == 11);
    CHECK(t.values[3] == 14);
    CHECK(std::isnan(t.values[4]));
    CHECK(has_note(r, "$NodeData 'T': 2 sections, the one of the last time step (1) kept"));
    const MeshField& u = field(m.node_fields, "u");
    REQUIRE(u.components == 3);
    REQUIRE(u.values.size() == 15);
    CHECK(std::isnan(u.values[0]));
    CHECK(u.values[9] == 0.5);
    CHECK(u.values[10] == -1);
    CHECK(u.values[11] == 2);
    const MeshField& e = field(m.cell_fields, "e");  // the tet's value; the triangle's dropped
    REQUIRE(e.values.size() == 1);
    CHECK(e.values[0] == 0.25);
    CHECK(has_note(r, "$ElementData 'e': 1 values on elements that are not volume cells dropped"));
    CHECK(has_note(r, "skipped section $ElementNodeData"));
}

TEST_CASE("VTK legacy: SCALARS, VECTORS and FIELD arrays as fields", "[fields][vtk]") {
    ReadReport r;
    const VolumeMesh m = read_volume(kData + "/fields/tiny_fields.vtk", &r);
    REQUIRE(m.num_cells() == 1);
    CHECK(m.cell_tag[CellId(0)] == 1);
    const MeshField& t = field(m.node_fields, "T");
    CHECK(t.values == std::vector<double>{1, 2, 3, 4, 5});
    const MeshField& u = field(m.node_fields, "u");
    REQUIRE(u.components == 3);
    CHECK(u.values[9] == 0.5);
    CHECK(u.values[11] == 2);
    CHECK(field(m.cell_fields, "e").values == std::vector<double>{0.25});
    CHECK(field(m.cell_fields, "region").values == std::vector<double>{1});  // the region array stays a field
    CHECK(has_note(r, "cell data of 1 cells that are not volume cells dropped"));
}

// The files test fields_meshio_files writes into MESHBREP_FIELDS_DIR (hidden tag: run by
// test_fields_meshio only).
TEST_CASE("MSH 4.1 binary and VTU written by meshio read the same fields", "[.meshio]") {
    const char* dir = std::getenv("MESHBREP_FIELDS_DIR");
    REQUIRE(dir);
    const VolumeMesh a = read_volume(kData + "/loop/two_cubes_twisted/input.msh");
    for (const char* name : {"two_cubes_fields.msh", "two_cubes_fields.vtu"}) {
        INFO(name);
        ReadReport r;
        const VolumeMesh b = read_volume(std::string(dir) + "/" + name, &r);
        INFO(r.format);
        // meshio's MSH 4.1 gives the cells other region tags than the file's physical ones: eps is
        // checked against the original tags.
        check_two_cubes_fields(b, a, 1e-12);
        for (const auto& [n, f] : a.node_fields) CHECK(field(b.node_fields, n).values == f.values);
        for (const auto& [n, f] : a.cell_fields) CHECK(field(b.cell_fields, n).values == f.values);
    }
}
