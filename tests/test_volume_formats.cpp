// Volume-mesh readers on real files (counts from tests/data/volume/SOURCES.md) and cross-format
// identity: the same mesh written in several formats must read to the same tables.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "meshbrep/read.hpp"

using namespace meshbrep;

namespace {

const std::string kDir = std::string(MESHBREP_TEST_DATA) + "/volume/";

VolumeMesh read_volume(const std::string& name, ReadReport* report = nullptr, const ReadOptions& opt = {}) {
    MeshInput in = read_mesh(kDir + name, opt);
    REQUIRE(in.is_volume());
    if (report) *report = in.report;
    return std::get<VolumeMesh>(std::move(in.mesh));
}

std::map<Tag, std::size_t> cells_per_tag(const VolumeMesh& m) {
    std::map<Tag, std::size_t> out;
    for (Tag t : m.cell_tag) ++out[t];
    return out;
}
std::map<Tag, std::size_t> facets_per_tag(const VolumeMesh& m) {
    std::map<Tag, std::size_t> out;
    for (Tag t : m.facet_tag) ++out[t];
    return out;
}
std::map<CellType, std::size_t> cells_per_type(const VolumeMesh& m) {
    std::map<CellType, std::size_t> out;
    for (CellType t : m.cell_type) ++out[t];
    return out;
}
std::size_t facets_with_corners(const VolumeMesh& m, std::size_t n) {
    std::size_t c = 0;
    for (std::uint32_t f = 0; f < m.facet_nodes.size(); ++f) c += m.facet_nodes.row_size(FacetId(f)) == n;
    return c;
}

// Points equal up to the last printed digit (ASCII writers print 16 significant digits, binary 17).
bool points_close(const VolumeMesh& a, const VolumeMesh& b, double rel = 1e-14) {
    if (a.points.size() != b.points.size()) return false;
    for (std::size_t i = 0; i < a.points.raw().size(); ++i)
        for (int k = 0; k < 3; ++k) {
            double x = a.points.raw()[i][k], y = b.points.raw()[i][k];
            if (std::abs(x - y) > rel * std::max({1.0, std::abs(x), std::abs(y)})) return false;
        }
    return true;
}

// Same points (to print precision), cells (types, nodes, tags).
void require_identical(const VolumeMesh& a, const VolumeMesh& b) {
    REQUIRE(a.points.size() == b.points.size());
    CHECK(points_close(a, b));
    CHECK(a.cell_type == b.cell_type);
    CHECK(a.cell_nodes == b.cell_nodes);
    CHECK(a.cell_tag == b.cell_tag);
}

}  // namespace

TEST_CASE("MSH 2.2 ascii: nested_cubes.msh", "[volume_formats][msh]") {
    ReadReport r;
    auto m = read_volume("nested_cubes.msh", &r);
    CHECK(r.format == "msh-2.2-ascii");
    CHECK(m.points.size() == 138);
    CHECK(m.num_cells() == 520);
    CHECK(cells_per_tag(m) == std::map<Tag, std::size_t>{{1, 350}, {2, 170}});
    CHECK(m.num_facets() == 240);
    CHECK(facets_per_tag(m).size() == 12);
}

TEST_CASE("MSH 2.2 ascii: indheat.msh with $PhysicalNames", "[volume_formats][msh]") {
    auto m = read_volume("indheat.msh");
    CHECK(m.points.size() == 6439);
    CHECK(cells_per_tag(m) == std::map<Tag, std::size_t>{{1000, 4468}, {1001, 3887}, {1002, 29884}});
    CHECK(m.num_facets() == 7102);
    CHECK(m.region_names.empty());  // the file has no $PhysicalNames (COIL/TUBE/AIR live in the .geo)
}

TEST_CASE("MSH 4.1 ascii: t5.msh physical tags from $Entities", "[volume_formats][msh]") {
    ReadReport r;
    auto m = read_volume("t5.msh", &r);
    CHECK(r.format == "msh-4.1-ascii");
    CHECK(m.points.size() == 2857);
    CHECK(cells_per_tag(m) ==
          std::map<Tag, std::size_t>{{10, 12839}, {1, 110}, {2, 110}, {3, 112}, {4, 112}, {5, 108}});
}

TEST_CASE("MSH 4.1 ascii: hex.msh without physical groups uses entity tags", "[volume_formats][msh]") {
    ReadReport r;
    auto m = read_volume("hex.msh", &r);
    CHECK(m.points.size() == 375);
    CHECK(cells_per_type(m) == std::map<CellType, std::size_t>{{CellType::hex, 192}});
    auto tags = cells_per_tag(m);
    REQUIRE(tags.size() == 3);
    for (auto [t, n] : tags) CHECK(n == 64);
    CHECK(facets_with_corners(m, 4) == 288);
    // lines and points are counted and reported, not silently dropped
    CHECK(r.elements.at("line2") == 144);
    CHECK(r.elements.at("point") == 24);
    CHECK(r.notes.size() >= 2);
}

TEST_CASE("MSH 4.1 ascii: pripyrtet.msh mixed cells", "[volume_formats][msh]") {
    auto m = read_volume("pripyrtet.msh");
    CHECK(m.points.size() == 133);
    CHECK(cells_per_type(m) ==
          std::map<CellType, std::size_t>{{CellType::tet, 12}, {CellType::wedge, 135}, {CellType::pyramid, 15}});
    CHECK(facets_with_corners(m, 3) == 114);
    CHECK(facets_with_corners(m, 4) == 36);
}

TEST_CASE("MSH 2.2/4.1 ascii/binary of one mesh read identically", "[volume_formats][msh]") {
    ReadReport r;
    auto a = read_volume("two_boxes_22a.msh", &r);
    CHECK(r.format == "msh-2.2-ascii");
    CHECK(cells_per_tag(a).size() == 2);
    CHECK(facets_per_tag(a).size() == 1);
    CHECK(a.region_names.at(1) == "left");
    CHECK(a.surface_names.at(10) == "skin");
    for (const char* name : {"two_boxes_22b.msh", "two_boxes_41a.msh", "two_boxes_41b.msh"}) {
        INFO(name);
        auto b = read_volume(name);
        require_identical(a, b);
        CHECK(a.facet_nodes == b.facet_nodes);
        CHECK(a.facet_tag == b.facet_tag);
        CHECK(a.region_names == b.region_names);
    }
    read_volume("two_boxes_22b.msh", &r);
    CHECK(r.format == "msh-2.2-binary");
    read_volume("two_boxes_41b.msh", &r);
    CHECK(r.format == "msh-4.1-binary");
}
