// MAKE_TS_G, shell types, containment and regions on tiny solids built in code (drawn beside each
// test), with counts and volumes argued from geometry; and the same answer for any triangle order
// and orientation.
#include <catch2/catch.hpp>

#include <map>

#include "meshbrep/edges.hpp"
#include "meshbrep/faces.hpp"
#include "meshbrep/regions.hpp"
#include "meshbrep/shell_checks.hpp"
#include "meshbrep/surface_shells.hpp"
#include "shell_fixtures.hpp"

using namespace meshbrep;
using namespace shells_test;

namespace {

std::vector<double> volumes(const Brep& b) {
    std::vector<double> v(b.region_volume.begin(), b.region_volume.end());
    std::sort(v.begin(), v.end());
    return v;
}

void check_volumes(const Brep& b, std::vector<double> want) {
    auto got = volumes(b);
    REQUIRE(got.size() == want.size());
    std::sort(want.begin(), want.end());
    for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i] == Approx(want[i]));
}

// Every TF side is in exactly one MAKE_TS_G shell.
void require_partition(const Brep& b, const SurfaceShells& s) {
    std::vector<int> seen(2 * b.num_faces(), 0);
    for (std::uint32_t i = 0; i < s.uses.size(); ++i)
        for (auto u : s.uses[ShellId(i)]) ++seen[2 * u.face.value + u.reversed];
    for (int c : seen) REQUIRE(c == 1);
}

// Two unit cubes side by side, sharing the face x = 1 (its 4 MEs carry 3 MFs each):
//   +-----+-----+
//   |  A  |  B  |
//   +-----+-----+  x = 0, 1, 2
Soup two_cubes() {
    Soup s = box(meshbrep::test::unit_cube);
    s.add(box(meshbrep::test::right_cube));
    return welded(s);
}

// A box [0,3]^3 with a box [1,2]^3 inside it (a void from the outer region's view).
Soup box_in_box() {
    Soup s = box(meshbrep::test::outer_box);
    s.add(box(meshbrep::test::inner_box));
    return s;
}

// A box [0,3]^3 with a free square sheet [1,2]^2 at z = 1.5 inside.
Soup sheet_in_box() {
    Soup s = box(meshbrep::test::outer_box);
    s.add(quad({1, 1, 1.5}, {2, 1, 1.5}, {2, 2, 1.5}, {1, 2, 1.5}));
    return s;
}

// Four prisms z in [0,1] around the z axis, bounded by pages at angles 0, 1e-12, 2pi/3, 4pi/3
// (looking down z; page 0 and page 1 are 1e-12 rad apart: the thin prism between them):
//            p2
//             \   prism 1
//    prism 2   O------- p0 = p1 (1e-12 apart)
//             /   prism 3
//            p3
// Prism i spans pages i, i+1 and has volume sin(angle) / 2.
Soup fan_prisms() {
    const double phi[4] = {0, 1e-12, 2 * M_PI / 3, 4 * M_PI / 3};
    Soup s;
    s.points = {{0, 0, 0}, {0, 0, 1}};  // O0, O1
    for (double f : phi) {
        double c = f == 1e-12 ? 1.0 : std::cos(f), sn = f == 1e-12 ? 1e-12 : std::sin(f);
        s.points.push_back({c, sn, 0});
        s.points.push_back({c, sn, 1});
    }
    auto P = [](int i, int z) { return std::uint32_t(2 + 2 * (i % 4) + z); };
    for (int i = 0; i < 4; ++i) {
        s.tris.push_back({0, P(i, 0), P(i, 1)});  // page i
        s.tris.push_back({0, P(i, 1), 1});
        s.tris.push_back({0, P(i + 1, 0), P(i, 0)});  // bottom of prism i
        s.tris.push_back({1, P(i, 1), P(i + 1, 1)});  // top
        s.tris.push_back({P(i, 0), P(i + 1, 0), P(i + 1, 1)});  // outer side
        s.tris.push_back({P(i, 0), P(i + 1, 1), P(i, 1)});
    }
    return s;
}

}  // namespace

TEST_CASE("a closed box: one B shell bounding one region; its outside is no TS", "[shells]") {
    auto b = brep_of(box(meshbrep::test::unit_cube));
    auto s = make_shells_from_surface(b);
    REQUIRE(s.uses.size() == 2);
    require_partition(b, s);
    auto r = make_regions_from_surface_reported(b);
    CHECK(r.shells_found == 2);
    CHECK(r.outside_shells == 1);
    REQUIRE(b.num_shells() == 1);
    REQUIRE(b.num_regions() == 1);
    CHECK(b.region_volume[RegionId(0)] == Approx(1.0));
    CHECK(b.region_tag[RegionId(0)] == kNoTag);
    CHECK(b.shell_region[ShellId(0)] == RegionId(0));
    const auto& c = b.shell_checks[ShellId(0)];
    CHECK(c.closed);
    CHECK(c.orientable);
    CHECK(c.euler == 2);
    CHECK(c.genus == 0);
    // outward normals (the fixture keeps triangle 0's orientation): region behind, outside in front
    for (auto p : b.face_regions) {
        CHECK_FALSE(p.front.valid());
        CHECK(p.back == RegionId(0));
    }
    for (auto u : b.shell_uses[ShellId(0)]) CHECK_FALSE(u.reversed);
}

TEST_CASE("two cubes sharing a face: two regions, the shared TF between them", "[shells]") {
    auto b = brep_of(two_cubes());
    REQUIRE(b.mesh.num_triangles() == 22);
    int nonmanifold = 0;
    for (std::uint32_t e = 0; e < b.mesh_edges.size(); ++e) nonmanifold += b.mesh_edges.face_count(MeshEdgeId(e)) == 3;
    REQUIRE(nonmanifold == 4);
    auto s = make_shells_from_surface(b);
    REQUIRE(s.uses.size() == 3);
    require_partition(b, s);
    auto r = make_regions_from_surface_reported(b);
    CHECK(r.outside_shells == 1);
    CHECK(r.coplanar_edges.empty());
    REQUIRE(b.num_regions() == 2);
    REQUIRE(b.num_shells() == 2);
    CHECK(b.region_volume[RegionId(0)] == Approx(1.0));
    CHECK(b.region_volume[RegionId(1)] == Approx(1.0));
    int shared = 0;
    for (auto p : b.face_regions) {
        CHECK((p.front.valid() || p.back.valid()));
        shared += p.front.valid() && p.back.valid();
    }
    CHECK(shared == 1);
    for (std::uint32_t i = 0; i < 2; ++i) {
        CHECK(b.shell_checks[ShellId(i)].closed);
        CHECK(b.shell_checks[ShellId(i)].euler == 2);
    }
}

TEST_CASE("a box inside a box: the inner box is a void of the outer region and a region of its own",
          "[shells][containment]") {
    auto b = brep_of(box_in_box());
    auto r = make_regions_from_surface_reported(b);
    CHECK(r.shells_found == 4);
    CHECK(r.outside_shells == 1);
    REQUIRE(b.num_regions() == 2);
    REQUIRE(b.num_shells() == 3);
    check_volumes(b, {1.0, 26.0});
    // the region of volume 26 has two shells: the outer box and the inner box's outside
    for (std::uint32_t i = 0; i < 2; ++i) {
        RegionId id(i);
        CHECK(b.region_shells.row_size(id) == (b.region_volume[id] > 2 ? 2u : 1u));
    }
    SECTION("grouping levels keeps the two levels apart") {
        auto g = brep_of(box_in_box());
        make_regions_from_surface(g, {.group_levels = true});
        CHECK(g.num_regions() == 2);
        check_volumes(g, {1.0, 26.0});
    }
}

TEST_CASE("two boxes side by side in a box: grouping levels makes them one region", "[shells][containment]") {
    //  +--------------+
    //  | +--+    +--+ |
    //  | |  |    |  | |   outer [0,10]x[0,4]x[0,4], inner [1,3] and [6,9] x [1,3] x [1,3]
    //  | +--+    +--+ |
    //  +--------------+
    Soup s = box(0, 0, 0, 10, 4, 4);
    s.add(box(1, 1, 1, 3, 3, 3));
    s.add(box(6, 1, 1, 9, 3, 3));
    auto b = brep_of(s);
    make_regions_from_surface(b);
    CHECK(b.num_regions() == 3);
    CHECK(b.num_shells() == 5);
    check_volumes(b, {8.0, 12.0, 160.0 - 20.0});
    auto g = brep_of(s);
    make_regions_from_surface(g, {.group_levels = true});
    CHECK(g.num_regions() == 2);
    CHECK(g.num_shells() == 5);
    check_volumes(g, {20.0, 140.0});
}

TEST_CASE("a free sheet inside a box belongs to the box's region, both sides", "[shells][containment]") {
    auto b = brep_of(sheet_in_box());
    auto r = make_regions_from_surface_reported(b);
    CHECK(r.shells_found == 3);
    REQUIRE(b.num_regions() == 1);
    REQUIRE(b.num_shells() == 2);
    CHECK(b.region_volume[RegionId(0)] == Approx(27.0));
    int open = 0;
    for (std::uint32_t i = 0; i < 2; ++i) open += !b.shell_checks[ShellId(i)].closed;
    CHECK(open == 1);
    const FaceId sheet = b.mesh_face_face[MeshFaceId(12)];
    CHECK(b.face_regions[sheet].front == RegionId(0));
    CHECK(b.face_regions[sheet].back == RegionId(0));
}

TEST_CASE("a sheet alone bounds nothing: no shell, no region", "[shells]") {
    auto b = brep_of(quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}));
    auto r = make_regions_from_surface_reported(b);
    CHECK(r.shells_found == 1);
    CHECK(r.free_sheets == 1);
    CHECK(b.num_shells() == 0);
    CHECK(b.num_regions() == 0);
    CHECK_FALSE(b.face_regions[FaceId(0)].front.valid());
    CHECK_FALSE(b.face_regions[FaceId(0)].back.valid());
}

TEST_CASE("a fin standing inside a box joins the box's shell (used on both sides)", "[shells]") {
    // the box's bottom diagonal (0,0,0)-(3,3,0) carries a fin triangle up to (1.5,1.5,2)
    Soup s = box(meshbrep::test::outer_box);
    s.points.push_back({1.5, 1.5, 2});
    s.tris.push_back({0, 3, 8});
    auto b = brep_of(s);
    auto r = make_regions_from_surface_reported(b);
    CHECK(r.shells_found == 2);
    REQUIRE(b.num_regions() == 1);
    REQUIRE(b.num_shells() == 1);
    CHECK(b.region_volume[RegionId(0)] == Approx(27.0));
    CHECK_FALSE(b.shell_checks[ShellId(0)].closed);
    CHECK(b.shell_uses.row_size(ShellId(0)) == b.num_faces() + 1);
}

TEST_CASE("MAKE_TS_G skips the MEs inside a TF once TEs classify them, with the same shells", "[shells]") {
    // TFs by the crease test and TEs as the pipeline makes them; then the shells with
    // mesh_edge_edge (most MEs skipped) and without it (every ME looked at) must agree.
    Soup fin = box(meshbrep::test::outer_box);
    fin.points.push_back({1.5, 1.5, 2});
    fin.tris.push_back({0, 3, 8});
    int skipped_somewhere = 0;
    for (const Soup& soup : {box(meshbrep::test::unit_cube), two_cubes(), box_in_box(), sheet_in_box(), fan_prisms(), fin}) {
        Brep b = brep_of(soup);
        make_faces(b);
        make_edges(b);
        REQUIRE(b.mesh_edge_edge.size() == b.mesh_edges.size());
        for (EdgeId te : b.mesh_edge_edge) skipped_somewhere += !te.valid();
        const SurfaceShells with = make_shells_from_surface(b);
        b.mesh_edge_edge.clear();
        const SurfaceShells without = make_shells_from_surface(b);
        CHECK(with.uses == without.uses);
        CHECK(with.coplanar_edges == without.coplanar_edges);
        CHECK(with.incompatible_edges == without.incompatible_edges);
        require_partition(b, with);
    }
    CHECK(skipped_somewhere > 0);
}

TEST_CASE("prisms around an axis with pages 1e-12 rad apart: four regions", "[shells][radial]") {
    auto b = brep_of(fan_prisms());
    auto s = make_shells_from_surface(b);
    require_partition(b, s);
    CHECK(s.uses.size() == 5);
    auto r = make_regions_from_surface_reported(b);
    CHECK(r.coplanar_edges.empty());
    REQUIRE(b.num_regions() == 4);
    auto v = volumes(b);
    CHECK(v[0] == Approx(0.5e-12).epsilon(1e-3));
    CHECK(v[1] == Approx(0.5 * std::sin(2 * M_PI / 3 - 1e-12)));
    CHECK(v[2] == Approx(0.5 * std::sin(2 * M_PI / 3)));
    CHECK(v[3] == Approx(0.5 * std::sin(2 * M_PI / 3)));
    for (std::uint32_t i = 0; i < b.num_shells(); ++i) CHECK(b.shell_checks[ShellId(i)].closed);
}

TEST_CASE("overlapping coplanar faces are reported", "[shells][radial]") {
    // two fins on one edge of a box, in one half-plane (the second one shorter)
    Soup s = box(meshbrep::test::outer_box);
    s.points.push_back({1.5, 1.5, 2});
    s.points.push_back({1, 1, 1});
    s.tris.push_back({0, 3, 8});
    s.tris.push_back({0, 3, 9});
    auto b = brep_of(s);
    auto r = make_regions_from_surface_reported(b);
    CHECK(r.coplanar_edges.size() == 1);
    CHECK_FALSE(r.notes.empty());
}

namespace {

// Canonical answer: per input triangle, labels of the regions on its normal side and its back
// (labels by first appearance in input order), and the volume per label.
struct Canon {
    std::vector<std::array<int, 2>> sides;
    std::vector<double> volume;
    std::size_t shells = 0;
};

Canon canon(const Soup& input, const Brep& b, const std::vector<std::uint32_t>& perm) {
    Canon c;
    c.shells = b.num_shells();
    std::vector<std::array<RegionId, 2>> by_input(input.tris.size());
    for (std::uint32_t i = 0; i < perm.size(); ++i) {
        const auto& t = b.mesh.triangles[MeshFaceId(i)];
        const auto& o = input.tris[perm[i]];
        int k = 0;
        while (t[k].value != o[0]) ++k;
        const bool same = t[(k + 1) % 3].value == o[1];
        RegionPair p = b.face_regions[b.mesh_face_face[MeshFaceId(i)]];
        by_input[perm[i]] = same ? std::array<RegionId, 2>{p.front, p.back} : std::array<RegionId, 2>{p.back, p.front};
    }
    std::map<std::uint32_t, int> label;
    for (auto& pr : by_input) {
        std::array<int, 2> l{-1, -1};
        for (int k = 0; k < 2; ++k) {
            if (!pr[k].valid()) continue;
            auto [it, fresh] = label.emplace(pr[k].value, static_cast<int>(label.size()));
            if (fresh) c.volume.push_back(b.region_volume[pr[k]]);
            l[k] = it->second;
        }
        c.sides.push_back(l);
    }
    return c;
}

}  // namespace

TEST_CASE("same shells and regions for any triangle order and orientation", "[shells][property]") {
    const std::vector<Soup> cases{two_cubes(), box_in_box(), sheet_in_box(), fan_prisms()};
    for (std::size_t ci = 0; ci < cases.size(); ++ci) {
        const Soup& input = cases[ci];
        std::vector<std::uint32_t> id(input.tris.size());
        for (std::uint32_t i = 0; i < id.size(); ++i) id[i] = i;
        auto ref_brep = brep_of(input);
        make_regions_from_surface(ref_brep);
        const Canon ref = canon(input, ref_brep, id);
        for (unsigned seed : {1u, 2u, 3u, 4u}) {
            std::vector<std::uint32_t> perm;
            std::vector<char> flip;
            Soup mixed = scrambled(input, seed, perm, flip);
            auto b = brep_of(mixed);
            make_regions_from_surface(b);
            const Canon got = canon(input, b, perm);
            INFO("case " << ci << " seed " << seed);
            CHECK(got.shells == ref.shells);
            CHECK(got.sides == ref.sides);
            REQUIRE(got.volume.size() == ref.volume.size());
            for (std::size_t k = 0; k < ref.volume.size(); ++k) CHECK(got.volume[k] == Approx(ref.volume[k]));
        }
    }
}
