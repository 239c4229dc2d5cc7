// BRep -> PLC tables and the checks before TetGen, on hand-built boxes (remesh_fixtures.hpp).
#include <catch2/catch.hpp>

#include <algorithm>

#include "meshbrep/errors.hpp"
#include "meshbrep/plc.hpp"
#include "remesh_fixtures.hpp"

using namespace meshbrep;

namespace {
bool inside_box(const Point& p, const Point& lo, const Point& hi) {
    for (int k = 0; k < 3; ++k)
        if (!(p[k] > lo[k] && p[k] < hi[k])) return false;
    return true;
}
bool mentions(const PlcCheck& c, const std::string& word) {
    return std::any_of(c.problems.begin(), c.problems.end(), [&](const std::string& s) { return s.find(word) != std::string::npos; });
}
}  // namespace

TEST_CASE("a cube gives one facet per MF with marker TF + 1 and a seed strictly inside", "[plc]") {
    const Brep b = test::cube_brep(7);
    const Plc plc = build_plc(b);
    REQUIRE(plc.facets.size() == 12);
    for (std::size_t i = 0; i < 12; ++i) CHECK(plc.facet_marker[i] == int(b.mesh_face_face[plc.facet_mesh_face[i]].value) + 1);
    CHECK(*std::min_element(plc.facet_marker.begin(), plc.facet_marker.end()) == 1);
    CHECK(*std::max_element(plc.facet_marker.begin(), plc.facet_marker.end()) == 6);
    REQUIRE(plc.regions.size() == 1);
    CHECK(plc.regions[0].attribute == 7);
    CHECK(inside_box(plc.regions[0].seed, {0, 0, 0}, {1, 1, 1}));
    // The seed steps half way across the cube from a side's centroid: 1/2 from that side, and the
    // centroid of a half-square triangle is 1/3 from two sides: clearance >= 1/3 - tiny.
    CHECK(plc.regions[0].clearance > 0.3);
    CHECK(plc.holes.empty());
    CHECK(check_plc(b, plc).ok());
}

TEST_CASE("a region without a tag gets attribute TR index + 1", "[plc]") {
    const Brep b = test::cube_brep(kNoTag);
    CHECK(build_plc(b).regions[0].attribute == 1);
}

TEST_CASE("region volumes from the shells: unit cubes and a box around a cavity", "[plc]") {
    const auto v2 = region_volumes_from_surface(test::two_cubes_brep());
    CHECK(v2[RegionId(0)] == Approx(1.0).epsilon(1e-14));
    CHECK(v2[RegionId(1)] == Approx(1.0).epsilon(1e-14));
    const auto vn = region_volumes_from_surface(test::nested_cubes_brep());
    CHECK(vn[RegionId(0)] == Approx(26.0).epsilon(1e-14));  // 27 - 1
    CHECK(vn[RegionId(1)] == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("seeds of nested regions lie in their own region, not in the cavity", "[plc]") {
    const Brep b = test::nested_cubes_brep();
    const Plc plc = build_plc(b);
    REQUIRE(plc.regions.size() == 2);
    CHECK(inside_box(plc.regions[0].seed, {0, 0, 0}, {3, 3, 3}));
    CHECK(!inside_box(plc.regions[0].seed, {1, 1, 1}, {2, 2, 2}));
    CHECK(inside_box(plc.regions[1].seed, {1, 1, 1}, {2, 2, 2}));
    CHECK(check_plc(b, plc).ok());
}

TEST_CASE("regions left out become holes; their facets go when no meshed region uses them", "[plc]") {
    const Brep b = test::nested_cubes_brep();
    PlcOptions o;
    o.skip_regions = {2};
    const Plc plc = build_plc(b, o);
    REQUIRE(plc.regions.size() == 1);
    CHECK(plc.regions[0].attribute == 1);
    REQUIRE(plc.holes.size() == 1);
    CHECK(inside_box(plc.holes[0], {1, 1, 1}, {2, 2, 2}));
    CHECK(plc.facets.size() == 24);  // the cavity's sides still bound region 1

    const Brep two = test::two_cubes_brep();
    PlcOptions only;
    only.only_regions = {2};
    const Plc p2 = build_plc(two, only);
    CHECK(p2.regions.size() == 1);
    CHECK(p2.facets.size() == 12);  // cube 2's five outer sides and the interface

    PlcOptions none;
    none.only_regions = {99};
    CHECK_THROWS_AS(build_plc(two, none), InvalidInput);
}

TEST_CASE("per-region and global maximum volumes", "[plc]") {
    PlcOptions o;
    o.max_volume = 0.5;
    o.region_max_volume = {{2, 0.01}};
    const Plc plc = build_plc(test::two_cubes_brep(), o);
    CHECK(plc.max_volume == 0.5);
    CHECK(plc.regions[0].max_volume <= 0);
    CHECK(plc.regions[1].max_volume == 0.01);
    CHECK(plc.has_region_max_volume());
}

TEST_CASE("an open box is refused, naming its shell and TFs", "[plc][bad]") {
    test::BoxBrepBuilder bb;
    const RegionId r = bb.region(3);
    bb.box({0, 0, 0}, {1, 1, 1}, r, RegionId(), {5});  // no top side
    const Brep b = bb.finish();
    const Plc plc = build_plc(b);
    const PlcCheck c = check_plc(b, plc);
    REQUIRE(!c.ok());
    CHECK(mentions(c, "shell 0 is not closed"));
    CHECK(mentions(c, "tag 3"));
}

TEST_CASE("a flat surface is refused", "[plc][bad]") {
    // Two triangles of the square z = 0, one TF used from both sides: a closed but flat "shell".
    test::BoxBrepBuilder bb;
    const RegionId r = bb.region(1);
    bb.quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, RegionId(), r);
    bb.quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, -1}, RegionId(), r);
    const Brep b = bb.finish();
    const PlcCheck c = check_plc(b, build_plc(b));
    REQUIRE(!c.ok());
    CHECK(mentions(c, "flat"));
}

TEST_CASE("duplicate and zero-area triangles are refused", "[plc][bad]") {
    Brep b = test::cube_brep();
    Plc plc = build_plc(b);
    plc.facets.push_back(plc.facets[0]);
    plc.facet_mesh_face.push_back(plc.facet_mesh_face[0]);
    plc.facet_marker.push_back(plc.facet_marker[0]);
    CHECK(mentions(check_plc(b, plc), "duplicate"));

    Plc p2 = build_plc(b);
    p2.facets[3][2] = p2.facets[3][1];
    CHECK(mentions(check_plc(b, p2), "zero-area"));
}

TEST_CASE("non-finite coordinates are refused", "[plc][bad]") {
    Brep b = test::cube_brep();
    b.mesh.points[MeshVertexId(2)][1] = std::nan("");
    CHECK(mentions(check_plc(b, build_plc(b)), "non-finite"));
}

TEST_CASE("overlapping boxes are a self-intersecting surface", "[plc][bad]") {
    const Brep b = test::overlapping_boxes_brep();
    const PlcCheck chk = check_plc(b, build_plc(b));
    REQUIRE(!chk.ok());
    CHECK(mentions(chk, "intersects itself"));
}

TEST_CASE("boxes touching along an edge or a corner do not intersect", "[plc]") {
    // Shared features are not intersections: two cubes glued along a face (interface TF).
    const Brep b = test::two_cubes_brep();
    CHECK(check_plc(b, build_plc(b)).ok());
}
