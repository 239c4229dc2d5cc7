// The whole volume path (extract_volume: boundary, orient, TF, TE, TL, MAKE_TR/MAKE_TS, verify) on
// tiny meshes built in code and on real ones: counts argued from the geometry.
#include <catch2/catch.hpp>

#include "meshbrep/extract.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/shell_checks.hpp"
#include "test_volume_meshes.hpp"

using namespace meshbrep;
using test::Grid;

namespace {

ExtractResult extract(const VolumeMesh& m) {
    auto r = extract_volume(m);
    INFO((r.verify.ok() ? std::string("verified") : r.verify.problems.front()));
    CHECK(r.verify.ok());
    return r;
}

void check_volumes(const Brep& b) {
    for (std::uint32_t r = 0; r < b.num_regions(); ++r)
        CHECK(region_volume_from_shells(b, RegionId(r)) == Approx(b.region_volume[RegionId(r)]).epsilon(1e-9));
}

}  // namespace

TEST_CASE("one tet: every triangle its own TF at crease 30: 4 TF, 6 TE, 4 TV, 1 TS, 1 TR", "[volume][extract]") {
    VolumeMesh m;
    m.points.raw() = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    test::add_cell(m, CellType::tet, {0, 1, 2, 3}, 3);
    auto r = extract(m);
    CHECK(summary(r.brep) == Summary{.tv = 4, .te = 6, .tl = 4, .tf = 4, .ts = 1, .tr = 1});
    CHECK(r.brep.region_tag[RegionId(0)] == 3);
    CHECK(r.brep.region_volume[RegionId(0)] == Approx(1.0 / 6).epsilon(1e-14));
    CHECK(r.brep.shell_checks[ShellId(0)].genus == 0);
    CHECK(r.brep.shell_checks[ShellId(0)].closed);
}

TEST_CASE("two tets of two tags: 7 TFs, the shared one between regions 0 and 1", "[volume][extract]") {
    VolumeMesh m;
    m.points.raw() = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    test::add_cell(m, CellType::tet, {0, 1, 2, 3}, 1);
    test::add_cell(m, CellType::tet, {1, 2, 3, 4}, 2);
    auto r = extract(m);
    // tet 1234 is regular-ish: its outer faces meet each other and tet 0123's at > 30 degrees
    CHECK(r.brep.num_faces() == 7);
    CHECK(r.brep.num_regions() == 2);
    CHECK(r.brep.num_shells() == 2);
    std::size_t shared = 0;
    for (const auto& rp : r.brep.face_regions) shared += rp == RegionPair{RegionId(1), RegionId(0)};
    CHECK(shared == 1);
    check_volumes(r.brep);
}

TEST_CASE("a 2x2x2 hex block in two layers: 11 TFs (5 + 5 sides, 1 interface), 2 regions", "[volume][extract]") {
    auto r = extract(test::hex_block(Grid{2, 2, 2}, [](int, int, int k) { return k == 0 ? 1 : 2; }));
    // each layer: bottom (or top) + 4 sides; the interface square splits the vertical sides
    CHECK(r.brep.num_faces() == 11);
    CHECK(r.brep.num_regions() == 2);
    CHECK(r.brep.num_shells() == 2);
    CHECK(r.brep.shell_uses.row_size(ShellId(0)) == 6);
    CHECK(r.brep.shell_uses.row_size(ShellId(1)) == 6);
    check_volumes(r.brep);
}

TEST_CASE("a cube with a void: 12 TFs, 1 TR with an outer and a void shell of genus 0", "[volume][extract]") {
    auto r = extract(test::hex_block(Grid{3, 3, 3},
                                     [](int i, int j, int k) { return i == 1 && j == 1 && k == 1 ? test::kHole : 1; }));
    CHECK(summary(r.brep) == Summary{.tv = 16, .te = 24, .tl = 12, .tf = 12, .ts = 2, .tr = 1});
    auto shells = r.brep.region_shells[RegionId(0)];
    REQUIRE(shells.size() == 2);
    CHECK(shell_volume(r.brep, shells[0]) == Approx(27));
    CHECK(shell_volume(r.brep, shells[1]) == Approx(-1));
    for (ShellId s : shells) CHECK(r.brep.shell_checks[s].genus == 0);
    CHECK(r.brep.region_volume[RegionId(0)] == Approx(26));
}

TEST_CASE("an inclusion: the outer region has 2 shells, the inclusion one; 12 TFs", "[volume][extract]") {
    auto r = extract(test::tet_block(Grid{3, 3, 3}, [](int i, int j, int k) { return i == 1 && j == 1 && k == 1 ? 2 : 1; }));
    CHECK(r.brep.num_faces() == 12);
    CHECK(r.brep.num_regions() == 2);
    CHECK(r.brep.num_shells() == 3);
    CHECK(r.brep.region_shells.row_size(RegionId(0)) == 2);
    CHECK(r.brep.region_shells.row_size(RegionId(1)) == 1);
    check_volumes(r.brep);
}

TEST_CASE("a crack inside one region: its sheet TF is used twice by an open shell", "[volume][extract]") {
    Grid g{3, 3, 2};
    auto m = test::hex_block(g, [](int, int, int) { return 1; });
    test::add_facet(m, {g.node(1, 1, 1), g.node(2, 1, 1), g.node(2, 2, 1), g.node(1, 2, 1)}, 9);
    auto r = extract(m);
    CHECK(r.brep.num_faces() == 7);  // 6 sides of the block and the crack
    CHECK(r.brep.num_regions() == 1);
    REQUIRE(r.brep.region_shells.row_size(RegionId(0)) == 2);
    ShellId sheet = r.brep.region_shells[RegionId(0)][1];
    CHECK(r.brep.shell_uses.row_size(sheet) == 2);
    CHECK_FALSE(r.brep.shell_checks[sheet].closed);
    CHECK(r.brep.shell_checks[sheet].boundary_loops == 1);
    CHECK(r.brep.shell_checks[sheet].genus == 0);
}

TEST_CASE("two disjoint parts with one tag: two TRs of that tag", "[volume][extract]") {
    auto r = extract(test::hex_block(Grid{3, 1, 1}, [](int i, int, int) { return i == 1 ? test::kHole : 4; }));
    CHECK(summary(r.brep) == Summary{.tv = 16, .te = 24, .tl = 12, .tf = 12, .ts = 2, .tr = 2});
    CHECK(r.brep.region_tag[RegionId(0)] == 4);
    CHECK(r.brep.region_tag[RegionId(1)] == 4);
}

TEST_CASE("inverted cells give the same BRep", "[volume][extract]") {
    Grid g{2, 2, 2};
    auto tag = [](int i, int, int) { return i == 0 ? 1 : 2; };
    auto good = extract(test::tet_block(g, tag));
    auto mixed = extract(test::tet_block(g, tag, true));
    CHECK(summary(good.brep) == summary(mixed.brep));
    CHECK(good.brep.face_mesh_faces == mixed.brep.face_mesh_faces);
    CHECK(good.brep.face_regions == mixed.brep.face_regions);
    CHECK(good.brep.shell_uses == mixed.brep.shell_uses);
    CHECK(good.brep.region_volume == mixed.brep.region_volume);
    bool reported = false;
    for (const auto& n : mixed.notes) reported = reported || n.find("inverted") != std::string::npos;
    CHECK(reported);
}

TEST_CASE("t5.msh through extract_volume: 6 TR, the cube region has 6 shells, 5 closed inclusions", "[volume][extract][real]") {
    MeshInput in = read_mesh(std::string(MESHBREP_TEST_DATA) + "/volume/t5.msh");
    auto r = extract(std::get<VolumeMesh>(in.mesh));
    CHECK(r.brep.num_regions() == 6);
    CHECK(r.brep.num_shells() == 11);
    for (std::uint32_t i = 0; i < r.brep.num_regions(); ++i) {
        const RegionId reg(i);
        CHECK(r.brep.region_shells.row_size(reg) == (r.brep.region_tag[reg] == 10 ? 6u : 1u));
    }
    for (const auto& c : r.brep.shell_checks) {
        CHECK(c.closed);
        CHECK(c.genus == 0);
    }
    check_volumes(r.brep);
}
