// make_regions_known (MAKE_TR / MAKE_TS, §7.1) on tiny tagged volume meshes, with one TF per MF so
// that no surface stage is needed: shells per region, use orientations, checks and volumes.
#include <catch2/catch.hpp>

#include "meshbrep/boundary.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/regions.hpp"
#include "meshbrep/shell_checks.hpp"
#include "test_volume_meshes.hpp"

using namespace meshbrep;
using test::Grid;

namespace {

Brep regions_of(const VolumeMesh& m) {
    auto vb = extract_boundary(m);
    auto b = test::brep_one_face_per_triangle(vb);
    make_regions_known(b, vb.region_tag, vb.region_volume);
    return b;
}

const ShellCheck& check(const Brep& b, RegionId r, std::size_t k) {
    return b.shell_checks[b.region_shells[r][k]];
}

std::size_t uses(const Brep& b, RegionId r, std::size_t k) { return b.shell_uses.row_size(b.region_shells[r][k]); }

}  // namespace

TEST_CASE("one tet: one closed genus-0 shell of 4 uses, all same", "[regions]") {
    VolumeMesh m;
    m.points.raw() = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    test::add_cell(m, CellType::tet, {0, 1, 2, 3}, 1);
    auto b = regions_of(m);
    REQUIRE(b.num_regions() == 1);
    REQUIRE(b.num_shells() == 1);
    CHECK(b.shell_region[ShellId(0)] == RegionId(0));
    for (const auto& u : b.shell_uses[ShellId(0)]) CHECK_FALSE(u.reversed);
    const auto& c = check(b, RegionId(0), 0);
    CHECK(c.closed);
    CHECK(c.orientable);
    CHECK(c.components == 1);
    CHECK(c.euler == 2);
    CHECK(c.genus == 0);
    CHECK(b.region_volume[RegionId(0)] == Approx(1.0 / 6));
    CHECK(region_volume_from_shells(b, RegionId(0)) == Approx(1.0 / 6).epsilon(1e-14));
}

TEST_CASE("two tags in two layers: each region one shell; the interface used same by one, reversed by the other",
          "[regions]") {
    auto b = regions_of(test::hex_block(Grid{2, 2, 2}, [](int, int, int k) { return k == 0 ? 1 : 2; }));
    REQUIRE(b.num_regions() == 2);
    REQUIRE(b.num_shells() == 2);
    // region 0: bottom 8 + sides 16 + interface 8 MFs
    CHECK(uses(b, RegionId(0), 0) == 32);
    CHECK(uses(b, RegionId(1), 0) == 32);
    std::size_t reversed = 0;
    for (const auto& u : b.shell_uses[b.region_shells[RegionId(1)][0]]) reversed += u.reversed;
    CHECK(reversed == 8);
    for (std::uint32_t r = 0; r < 2; ++r) {
        CHECK(check(b, RegionId(r), 0).closed);
        CHECK(check(b, RegionId(r), 0).orientable);
        CHECK(check(b, RegionId(r), 0).genus == 0);
        CHECK(region_volume_from_shells(b, RegionId(r)) == Approx(4).epsilon(1e-14));
    }
}

TEST_CASE("a cube with a void: one region, an outer shell first and a void shell", "[regions]") {
    auto b = regions_of(test::hex_block(Grid{3, 3, 3},
                                        [](int i, int j, int k) { return i == 1 && j == 1 && k == 1 ? test::kHole : 1; }));
    REQUIRE(b.num_regions() == 1);
    REQUIRE(b.region_shells.row_size(RegionId(0)) == 2);
    CHECK(uses(b, RegionId(0), 0) == 108);
    CHECK(uses(b, RegionId(0), 1) == 12);
    CHECK(shell_volume(b, b.region_shells[RegionId(0)][0]) == Approx(27));
    CHECK(shell_volume(b, b.region_shells[RegionId(0)][1]) == Approx(-1));
    for (std::size_t k = 0; k < 2; ++k) {
        CHECK(check(b, RegionId(0), k).closed);
        CHECK(check(b, RegionId(0), k).genus == 0);
        CHECK(check(b, RegionId(0), k).euler == 2);
    }
    CHECK(region_volume_from_shells(b, RegionId(0)) == Approx(b.region_volume[RegionId(0)]).epsilon(1e-12));
}

TEST_CASE("an inclusion: the outer region has 2 shells, the inclusion 1", "[regions]") {
    auto b = regions_of(test::tet_block(Grid{3, 3, 3}, [](int i, int j, int k) { return i == 1 && j == 1 && k == 1 ? 2 : 1; }));
    REQUIRE(b.num_regions() == 2);
    CHECK(b.num_shells() == 3);
    CHECK(b.region_shells.row_size(RegionId(0)) == 2);
    CHECK(b.region_shells.row_size(RegionId(1)) == 1);
    CHECK(uses(b, RegionId(0), 1) == 12);
    CHECK(uses(b, RegionId(1), 0) == 12);
    CHECK(region_volume_from_shells(b, RegionId(0)) == Approx(26).epsilon(1e-12));
    CHECK(region_volume_from_shells(b, RegionId(1)) == Approx(1).epsilon(1e-12));
    // the shells are numbered region by region, outer first
    CHECK(b.region_shells[RegionId(0)][0] == ShellId(0));
    CHECK(b.region_shells[RegionId(1)][0] == ShellId(2));
}

TEST_CASE("a crack (tagged sheet) inside a region: an open sheet shell using its TFs twice", "[regions]") {
    Grid g{3, 3, 2};
    auto m = test::hex_block(g, [](int, int, int) { return 1; });
    test::add_facet(m, {g.node(1, 1, 1), g.node(2, 1, 1), g.node(2, 2, 1), g.node(1, 2, 1)}, 9);
    auto b = regions_of(m);
    REQUIRE(b.num_regions() == 1);
    REQUIRE(b.region_shells.row_size(RegionId(0)) == 2);
    const auto& outer = check(b, RegionId(0), 0);
    const auto& sheet = check(b, RegionId(0), 1);
    CHECK(outer.closed);
    CHECK(outer.genus == 0);
    CHECK_FALSE(sheet.closed);
    CHECK(uses(b, RegionId(0), 1) == 4);  // 2 MFs (TFs here), each used both ways
    CHECK(sheet.mesh_faces == 2);
    CHECK(sheet.euler == 1);
    CHECK(sheet.boundary_loops == 1);
    CHECK(sheet.genus == 0);
    CHECK(region_volume_from_shells(b, RegionId(0)) == Approx(18).epsilon(1e-12));
}

TEST_CASE("a ring of hexes: one shell of genus 1", "[regions]") {
    auto b = regions_of(test::hex_block(Grid{3, 3, 1}, [](int i, int j, int) { return i == 1 && j == 1 ? test::kHole : 1; }));
    REQUIRE(b.num_shells() == 1);
    CHECK(check(b, RegionId(0), 0).euler == 0);
    CHECK(check(b, RegionId(0), 0).genus == 1);
    CHECK(region_volume_from_shells(b, RegionId(0)) == Approx(8).epsilon(1e-12));
}

TEST_CASE("two disjoint parts with one tag: two regions, one shell each", "[regions]") {
    auto b = regions_of(test::hex_block(Grid{3, 1, 1}, [](int i, int, int) { return i == 1 ? test::kHole : 4; }));
    REQUIRE(b.num_regions() == 2);
    CHECK(b.region_tag[RegionId(1)] == 4);
    CHECK(b.num_shells() == 2);
}

TEST_CASE("a face naming a region that does not exist is refused", "[regions][bad]") {
    VolumeMesh m;
    m.points.raw() = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    test::add_cell(m, CellType::tet, {0, 1, 2, 3}, 1);
    auto vb = extract_boundary(m);
    auto b = test::brep_one_face_per_triangle(vb);
    b.face_regions[FaceId(0)].front = RegionId(3);
    CHECK_THROWS_AS(make_regions_known(b, vb.region_tag, vb.region_volume), InvalidInput);
}
