// extract_boundary on tiny tagged volume meshes built in code: which faces are on the surface, the
// sides and orientation of each MF, regions, volumes, and the report on bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "meshbrep/boundary.hpp"
#include "meshbrep/errors.hpp"
#include "test_volume_meshes.hpp"

using namespace meshbrep;
using test::add_cell;
using test::add_facet;
using test::Grid;

namespace {

double det3(const Point& a, const Point& b, const Point& c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// Divergence theorem over the MFs: each MF faces out of its back region and into its front one, so
// the signed tets (origin, MF) add up to the region's volume exactly when every MF is oriented right.
double volume_from_surface(const VolumeBoundary& vb, RegionId r) {
    double six = 0;
    const auto& s = vb.surface;
    for (std::uint32_t t = 0; t < s.num_triangles(); ++t) {
        const auto& tri = s.triangles[MeshFaceId(t)];
        double d = det3(s.points[tri[0]], s.points[tri[1]], s.points[tri[2]]);
        if (s.triangle_regions[MeshFaceId(t)].back == r) six += d;
        if (s.triangle_regions[MeshFaceId(t)].front == r) six -= d;
    }
    return six / 6;
}

std::size_t count_sides(const VolumeBoundary& vb, RegionPair p) {
    std::size_t n = 0;
    for (const auto& s : vb.surface.triangle_regions) n += s == p;
    return n;
}

VolumeMesh one_tet() {
    VolumeMesh m;
    m.points.raw() = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    add_cell(m, CellType::tet, {0, 1, 2, 3}, 7);
    return m;
}

}  // namespace

TEST_CASE("one tet: four outward boundary triangles, one region of volume 1/6", "[boundary]") {
    auto vb = extract_boundary(one_tet());
    REQUIRE(vb.surface.num_triangles() == 4);
    CHECK(vb.surface.num_vertices() == 4);
    CHECK(vb.report.boundary_faces == 4);
    CHECK(vb.report.interface_faces == 0);
    REQUIRE(vb.region_tag.size() == 1);
    CHECK(vb.region_tag[RegionId(0)] == 7);
    CHECK(vb.region_volume[RegionId(0)] == Approx(1.0 / 6).epsilon(1e-14));
    CHECK(count_sides(vb, {RegionId(), RegionId(0)}) == 4);  // outside in front, the tet behind
    CHECK(volume_from_surface(vb, RegionId(0)) == Approx(1.0 / 6).epsilon(1e-14));
    CHECK(vb.cell_region[CellId(0)] == RegionId(0));
    CHECK_FALSE(vb.surface.has_surface_tags());
    CHECK(vb.report.notes.empty());
}

TEST_CASE("an inverted tet gives the same surface and volume, and is reported", "[boundary]") {
    auto m = one_tet();
    m.cell_nodes.items() = {MeshVertexId(0), MeshVertexId(2), MeshVertexId(1), MeshVertexId(3)};
    auto vb = extract_boundary(m);
    CHECK(vb.report.inverted_cells == 1);
    CHECK(vb.region_volume[RegionId(0)] == Approx(1.0 / 6).epsilon(1e-14));
    CHECK(volume_from_surface(vb, RegionId(0)) == Approx(1.0 / 6).epsilon(1e-14));
    REQUIRE(vb.report.notes.size() == 1);
    CHECK(vb.report.notes[0].find("inverted") != std::string::npos);
}

//      3
//     /|.
//    / | .     tets 0123 (tag 1) and 1234 (tag 2) share face 123; node 4 = (1,1,1) lies beyond it
//   0--+--2
//    \ | /
//      1   4
TEST_CASE("two tets of different tags: 6 boundary MFs and 1 interface MF facing out of region 0", "[boundary]") {
    VolumeMesh m = one_tet();
    m.cell_tag[CellId(0)] = 1;
    m.points.push_back({1, 1, 1});
    add_cell(m, CellType::tet, {1, 2, 3, 4}, 2);
    auto vb = extract_boundary(m);
    CHECK(vb.surface.num_triangles() == 7);
    CHECK(vb.report.boundary_faces == 6);
    CHECK(vb.report.interface_faces == 1);
    REQUIRE(vb.region_tag.size() == 2);
    CHECK(vb.region_tag[RegionId(0)] == 1);
    CHECK(vb.region_tag[RegionId(1)] == 2);
    REQUIRE(count_sides(vb, {RegionId(1), RegionId(0)}) == 1);
    CHECK(count_sides(vb, {RegionId(), RegionId(0)}) == 3);
    CHECK(count_sides(vb, {RegionId(), RegionId(1)}) == 3);
    // the interface triangle's normal points to (1,1,1): away from the origin, out of region 0
    for (std::uint32_t t = 0; t < 7; ++t)
        if (vb.surface.triangle_regions[MeshFaceId(t)].front == RegionId(1)) {
            const auto& tri = vb.surface.triangles[MeshFaceId(t)];
            CHECK(det3(vb.surface.points[tri[0]], vb.surface.points[tri[1]], vb.surface.points[tri[2]]) > 0);
        }
    // tet 1234 has volume |det(2-1, 3-1, 4-1)| / 6 = 1/3
    CHECK(vb.region_volume[RegionId(1)] == Approx(1.0 / 3).epsilon(1e-14));
    CHECK(volume_from_surface(vb, RegionId(0)) == Approx(1.0 / 6).epsilon(1e-14));
    CHECK(volume_from_surface(vb, RegionId(1)) == Approx(1.0 / 3).epsilon(1e-14));
}

TEST_CASE("a 2x2x2 hex block in two layers of two tags: quads split in two, one interface", "[boundary]") {
    Grid g{2, 2, 2};
    for (bool tets : {false, true}) {
        auto tag = [](int, int, int k) { return k == 0 ? 10 : 20; };
        auto m = tets ? test::tet_block(g, tag) : test::hex_block(g, tag);
        auto vb = extract_boundary(m);
        // 6 sides x 4 unit squares x 2 triangles on the outside; 4 squares x 2 at z = 1
        CHECK(vb.report.boundary_faces == 48);
        CHECK(vb.report.interface_faces == 8);
        CHECK(vb.surface.num_vertices() == 27);  // every lattice node: the centre one is on z = 1
        REQUIRE(vb.region_tag.size() == 2);
        CHECK(vb.region_tag[RegionId(0)] == 10);
        CHECK(vb.region_volume[RegionId(0)] == Approx(4).epsilon(1e-14));
        CHECK(vb.region_volume[RegionId(1)] == Approx(4).epsilon(1e-14));
        CHECK(volume_from_surface(vb, RegionId(0)) == Approx(4).epsilon(1e-14));
        CHECK(volume_from_surface(vb, RegionId(1)) == Approx(4).epsilon(1e-14));
        CHECK(count_sides(vb, {RegionId(1), RegionId(0)}) == 8);
        CHECK(vb.report.inverted_cells == 0);
        CHECK(vb.report.hanging_nodes == 0);
    }
}

TEST_CASE("a quad face is split along the diagonal from its smallest node, the same for both cells", "[boundary]") {
    // two hexes side by side, tags 1 and 2: the shared quad x = 1 has nodes 1, 4, 7, 10 (lattice
    // 3 x 2 x 2): its diagonal must start at node 1, in both cells' view
    auto m = test::hex_block(Grid{2, 1, 1}, [](int i, int, int) { return i + 1; });
    auto vb = extract_boundary(m);
    int on_interface = 0;
    for (std::uint32_t t = 0; t < vb.surface.num_triangles(); ++t) {
        if (vb.surface.triangle_regions[MeshFaceId(t)].front != RegionId(1)) continue;
        ++on_interface;
        bool has_corner = false;
        for (auto v : vb.surface.triangles[MeshFaceId(t)]) {
            const auto& p = vb.surface.points[v];
            has_corner = has_corner || (p == Point{1, 0, 0});  // input node 1
        }
        CHECK(has_corner);
    }
    CHECK(on_interface == 2);
}

TEST_CASE("tets with half of them inverted give the same surface, sides and volumes", "[boundary]") {
    Grid g{2, 2, 2};
    auto tag = [](int i, int, int) { return i == 0 ? 1 : 2; };
    auto good = extract_boundary(test::tet_block(g, tag));
    auto mixed = extract_boundary(test::tet_block(g, tag, true));
    CHECK(good.report.inverted_cells == 0);
    CHECK(mixed.report.inverted_cells == 8 * 3);
    CHECK(good.surface.triangles == mixed.surface.triangles);
    CHECK(good.surface.triangle_regions == mixed.surface.triangle_regions);
    CHECK(good.region_volume == mixed.region_volume);
}

TEST_CASE("a cube with an internal void: the void's faces are boundary faces of the one region", "[boundary]") {
    auto m = test::hex_block(Grid{3, 3, 3},
                             [](int i, int j, int k) { return i == 1 && j == 1 && k == 1 ? test::kHole : 5; });
    auto vb = extract_boundary(m);
    CHECK(vb.report.boundary_faces == 6 * 9 * 2 + 6 * 2);
    REQUIRE(vb.region_tag.size() == 1);
    CHECK(vb.region_volume[RegionId(0)] == Approx(26).epsilon(1e-14));
    CHECK(volume_from_surface(vb, RegionId(0)) == Approx(26).epsilon(1e-14));
}

TEST_CASE("an inclusion fully inside: two regions, 12 interface MFs", "[boundary]") {
    auto m = test::tet_block(Grid{3, 3, 3}, [](int i, int j, int k) { return i == 1 && j == 1 && k == 1 ? 2 : 1; });
    auto vb = extract_boundary(m);
    CHECK(vb.report.boundary_faces == 6 * 9 * 2);
    CHECK(vb.report.interface_faces == 6 * 2);
    REQUIRE(vb.region_tag.size() == 2);
    CHECK(vb.region_tag[RegionId(0)] == 1);
    CHECK(vb.region_volume[RegionId(0)] == Approx(26).epsilon(1e-14));
    CHECK(vb.region_volume[RegionId(1)] == Approx(1).epsilon(1e-14));
    CHECK(volume_from_surface(vb, RegionId(1)) == Approx(1).epsilon(1e-14));
    CHECK(volume_from_surface(vb, RegionId(0)) == Approx(26).epsilon(1e-14));
}

TEST_CASE("two disjoint parts with one tag are two regions with that tag", "[boundary]") {
    auto m = test::hex_block(Grid{3, 1, 1}, [](int i, int, int) { return i == 1 ? test::kHole : 4; });
    auto vb = extract_boundary(m);
    REQUIRE(vb.region_tag.size() == 2);
    CHECK(vb.region_tag[RegionId(0)] == 4);
    CHECK(vb.region_tag[RegionId(1)] == 4);
    CHECK(vb.cell_region[CellId(0)] == RegionId(0));
    CHECK(vb.cell_region[CellId(1)] == RegionId(1));
    CHECK(vb.report.unused_nodes == 0);
}

TEST_CASE("a tagged facet between cells of one region is a sheet; on the boundary it tags its MFs", "[boundary]") {
    // 3 x 3 x 2 hexes, one tag; the centre square of the plane z = 1 is a tagged facet (a crack)
    Grid g{3, 3, 2};
    auto m = test::hex_block(g, [](int, int, int) { return 1; });
    add_facet(m, {g.node(1, 1, 1), g.node(2, 1, 1), g.node(2, 2, 1), g.node(1, 2, 1)}, 77);
    add_facet(m, {g.node(0, 0, 0), g.node(1, 0, 0), g.node(1, 1, 0), g.node(0, 1, 0)}, 88);  // bottom
    add_facet(m, {g.node(0, 0, 0), g.node(3, 3, 2), g.node(0, 3, 2)}, 99);  // matches nothing
    auto vb = extract_boundary(m);
    CHECK(vb.report.sheet_faces == 2);
    CHECK(vb.report.unmatched_facets == 1);
    REQUIRE(vb.region_tag.size() == 1);
    CHECK(count_sides(vb, {RegionId(0), RegionId(0)}) == 2);
    REQUIRE(vb.surface.has_surface_tags());
    std::size_t tagged77 = 0, tagged88 = 0, untagged = 0;
    for (std::uint32_t t = 0; t < vb.surface.num_triangles(); ++t) {
        Tag tag = vb.surface.surface_tag[MeshFaceId(t)];
        tagged77 += tag == 77;
        tagged88 += tag == 88;
        untagged += tag == kNoTag;
        if (tag == 77) CHECK(vb.surface.triangle_regions[MeshFaceId(t)] == RegionPair{RegionId(0), RegionId(0)});
    }
    CHECK(tagged77 == 2);
    CHECK(tagged88 == 2);
    CHECK(untagged == vb.surface.num_triangles() - 4);
    CHECK(vb.region_volume[RegionId(0)] == Approx(18));
    CHECK(vb.report.hanging_nodes == 0);  // the crack's free border is no T-junction
}

TEST_CASE("a tagged facet cutting a region in two makes two regions of one tag", "[boundary]") {
    Grid g{2, 1, 1};
    auto m = test::hex_block(g, [](int, int, int) { return 3; });
    add_facet(m, {g.node(1, 0, 0), g.node(1, 1, 0), g.node(1, 1, 1), g.node(1, 0, 1)}, 50);
    auto vb = extract_boundary(m);
    REQUIRE(vb.region_tag.size() == 2);
    CHECK(vb.region_tag[RegionId(1)] == 3);
    CHECK(count_sides(vb, {RegionId(1), RegionId(0)}) == 2);
    CHECK(volume_from_surface(vb, RegionId(1)) == Approx(1));
}

//  mixed cells, one tag: a unit hex [0,1]^3; a pyramid on its top (apex (0.5,0.5,1.5)); a wedge on its
//  face x = 1 (triangle (1,0),(2,0),(1,1) in xy, extruded over z in [0,1]); a tet on the pyramid's
//  face y = 0 side, apex P = (0.5,-1,1.2)
TEST_CASE("mixed tet, hex, wedge, pyramid cells: conforming faces match, the surface is closed", "[boundary]") {
    VolumeMesh m;
    m.points.raw() = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1},
                      {0.5, 0.5, 1.5},                  // 8 apex
                      {2, 0, 0}, {2, 0, 1},             // 9, 10
                      {0.5, -1, 1.2}};                  // 11
    add_cell(m, CellType::hex, {0, 1, 2, 3, 4, 5, 6, 7}, 1);
    add_cell(m, CellType::pyramid, {4, 5, 6, 7, 8}, 1);
    add_cell(m, CellType::wedge, {1, 9, 2, 5, 10, 6}, 1);
    add_cell(m, CellType::tet, {4, 5, 8, 11}, 1);
    auto vb = extract_boundary(m);
    CHECK(vb.report.boundary_faces == 8 + 3 + 6 + 3);
    CHECK(vb.report.hanging_nodes == 0);
    CHECK(vb.report.overshared_faces == 0);
    // tet volume: |det(5-4, 8-4, 11-4)| / 6 with 5-4 = (1,0,0), 8-4 = (.5,.5,.5), 11-4 = (.5,-1,.2)
    double tet = std::abs(det3({1, 0, 0}, {0.5, 0.5, 0.5}, {0.5, -1, 0.2})) / 6;
    double want = 1 + 1.0 / 6 + 0.5 + tet;
    CHECK(vb.region_volume[RegionId(0)] == Approx(want).epsilon(1e-14));
    CHECK(volume_from_surface(vb, RegionId(0)) == Approx(want).epsilon(1e-14));
    CHECK(vb.report.inverted_cells == 0);  // det = 0.6 > 0
}

TEST_CASE("bad input: three cells on one face, a repeated node: clear errors", "[boundary][bad]") {
    VolumeMesh m = one_tet();
    m.points.push_back({1, 1, 1});
    m.points.push_back({0.2, 0.2, 0.2});
    add_cell(m, CellType::tet, {1, 2, 3, 4}, 7);
    add_cell(m, CellType::tet, {1, 2, 3, 5}, 7);
    CHECK_THROWS_AS(extract_boundary(m), InvalidInput);
    try {
        extract_boundary(m);
    } catch (const InvalidInput& e) {
        CHECK(std::string(e.what()).find("cells 0 1 2") != std::string::npos);
    }
    VolumeMesh r = one_tet();
    r.cell_nodes.items()[3] = MeshVertexId(1);
    CHECK_THROWS_WITH(extract_boundary(r), Catch::Contains("twice"));
    VolumeMesh o = one_tet();
    o.cell_nodes.items()[3] = MeshVertexId(9);
    CHECK_THROWS_AS(extract_boundary(o), InvalidInput);
}

TEST_CASE("bad input: a duplicated cell is dropped and reported, an unused node reported", "[boundary][bad]") {
    auto m = test::tet_block(Grid{1, 1, 1}, [](int, int, int) { return 1; });
    auto clean = extract_boundary(m);
    add_cell(m, CellType::tet, {m.cell_nodes[CellId(2)][1].value, m.cell_nodes[CellId(2)][0].value,
                                m.cell_nodes[CellId(2)][2].value, m.cell_nodes[CellId(2)][3].value}, 1);
    m.points.push_back({5, 5, 5});
    auto vb = extract_boundary(m);
    CHECK(vb.report.duplicate_cells == 1);
    CHECK(vb.report.unused_nodes == 1);
    CHECK(vb.surface.triangles == clean.surface.triangles);
    CHECK(vb.region_volume == clean.region_volume);
    CHECK(vb.cell_region[CellId(6)] == RegionId(0));
    bool named = false;
    for (const auto& n : vb.report.notes) named = named || n.find("duplicated cells") != std::string::npos;
    CHECK(named);
    // a copy with another tag leaves the region undefined
    m.cell_tag[CellId(6)] = 2;
    CHECK_THROWS_AS(extract_boundary(m), InvalidInput);
}

TEST_CASE("bad input: a degenerate (flat) cell is reported", "[boundary][bad]") {
    VolumeMesh m = one_tet();
    m.points[MeshVertexId(3)] = {0.3, 0.3, 0};
    auto vb = extract_boundary(m);
    CHECK(vb.report.degenerate_cells == 1);
}

TEST_CASE("non-conforming: a node hanging on a hex face's diagonal is reported", "[boundary][bad]") {
    // hex [0,1]^3 (tag 1) and, on its face x = 1, four tets around the face centre m = (1,.5,.5) with
    // apex (2,.5,.5): the hex's own split of that square (diagonal 1-7 from its smallest node) runs
    // through m, which no hex face has
    VolumeMesh m = test::hex_block(Grid{1, 1, 1}, [](int, int, int) { return 1; });
    m.points.push_back({1, 0.5, 0.5});  // node 8
    m.points.push_back({2, 0.5, 0.5});  // node 9
    // square x = 1: nodes 1 (1,0,0), 3 (1,1,0), 7 (1,1,1), 5 (1,0,1)
    add_cell(m, CellType::tet, {1, 3, 8, 9}, 1);
    add_cell(m, CellType::tet, {3, 7, 8, 9}, 1);
    add_cell(m, CellType::tet, {7, 5, 8, 9}, 1);
    add_cell(m, CellType::tet, {5, 1, 8, 9}, 1);
    auto vb = extract_boundary(m);
    CHECK(vb.report.hanging_nodes == 1);
    bool named = false;
    for (const auto& n : vb.report.notes) named = named || n.find("hanging nodes") != std::string::npos;
    CHECK(named);
    // a conforming block has none
    auto ok = extract_boundary(test::tet_block(Grid{2, 2, 2}, [](int, int, int) { return 1; }));
    CHECK(ok.report.hanging_nodes == 0);
}

TEST_CASE("warped hexes: the cells' volume equals the volume their surface encloses", "[boundary]") {
    Grid g{2, 2, 1};
    auto m = test::hex_block(g, [](int i, int, int) { return i + 1; });
    m.points[MeshVertexId(g.node(1, 1, 1))] = {1.2, 0.9, 1.4};  // centre top node: warps 4 top quads
    m.points[MeshVertexId(g.node(1, 0, 0))] = {0.8, -0.1, 0.1};  // on the interface and the front
    auto vb = extract_boundary(m);
    for (std::uint32_t r = 0; r < 2; ++r)
        CHECK(volume_from_surface(vb, RegionId(r)) == Approx(vb.region_volume[RegionId(r)]).epsilon(1e-13));
}

TEST_CASE("an empty volume mesh gives an empty surface and no region", "[boundary][bad]") {
    VolumeMesh m;
    auto vb = extract_boundary(m);
    CHECK(vb.surface.num_triangles() == 0);
    CHECK(vb.region_tag.empty());
    m.points.push_back({0, 0, 0});
    CHECK(extract_boundary(m).report.unused_nodes == 1);
}

TEST_CASE("a cell whose node count does not fit its kind is refused", "[boundary][bad]") {
    VolumeMesh m = one_tet();
    m.cell_type[CellId(0)] = CellType::hex;
    CHECK_THROWS_AS(extract_boundary(m), InvalidInput);
}

namespace {

void check_same(const VolumeBoundary& a, const VolumeBoundary& b) {
    CHECK(a.surface.points == b.surface.points);
    CHECK(a.surface.triangles == b.surface.triangles);
    CHECK(a.surface.triangle_regions == b.surface.triangle_regions);
    CHECK(a.surface.surface_tag == b.surface.surface_tag);
    CHECK(a.cell_region == b.cell_region);
    CHECK(a.region_tag == b.region_tag);
    CHECK(a.region_volume == b.region_volume);  // the same sums in the same order: exactly equal
    const auto &x = a.report, &y = b.report;
    CHECK(std::vector<std::uint64_t>{x.cells, x.boundary_faces, x.interface_faces, x.sheet_faces, x.inverted_cells,
                                     x.degenerate_cells, x.duplicate_cells, x.unused_nodes, x.overshared_faces,
                                     x.unmatched_facets, x.interior_faces, x.matched_facets, x.repeated_facets,
                                     x.hanging_nodes} ==
          std::vector<std::uint64_t>{y.cells, y.boundary_faces, y.interface_faces, y.sheet_faces, y.inverted_cells,
                                     y.degenerate_cells, y.duplicate_cells, y.unused_nodes, y.overshared_faces,
                                     y.unmatched_facets, y.interior_faces, y.matched_facets, y.repeated_facets,
                                     y.hanging_nodes});
    CHECK(x.dropped_cells == y.dropped_cells);
    CHECK(x.notes == y.notes);
}

}  // namespace

// 24 x 24 x 12 cubes, 6 tets each (41472 cells, 165888 cell faces, some 7000 surface faces: more
// than two chunks of each, so 2 and 3 threads really split every threaded step), half of them inverted, an
// inclusion of tag 2, tagged facets on the interface, inside a region (sheets), matching no face
// and repeated, duplicated cells in the first and the last chunk, an unused node: the same result,
// notes included, for 1, 2 and 3 threads.
TEST_CASE("extract_boundary gives the same result for any thread count", "[boundary][threads]") {
    const Grid g{24, 24, 12};
    auto m = test::tet_block(g, [](int i, int j, int k) { return i >= 4 && i < 20 && j >= 4 && j < 20 && k >= 3 && k < 9 ? 2 : 1; }, true);
    REQUIRE(m.num_cells() == 41472);
    auto face = [&](std::uint32_t c) {  // face {1, 2, 3} of tet c
        auto ns = m.cell_nodes[CellId(c)];
        return std::vector<std::uint32_t>{ns[1].value, ns[2].value, ns[3].value};
    };
    for (std::uint32_t c = 0; c < m.num_cells(); c += 997) add_facet(m, face(c), 10 + Tag(c % 3));
    add_facet(m, face(997 * 20), 4);  // repeats one of the above
    add_facet(m, {g.node(0, 0, 0), g.node(24, 0, 0), g.node(0, 24, 12)}, 5);  // no cell face
    for (std::uint32_t c : {3u, 40000u}) {
        auto ns = m.cell_nodes[CellId(c)];
        add_cell(m, CellType::tet, {ns[0].value, ns[1].value, ns[2].value, ns[3].value}, m.cell_tag[CellId(c)]);
    }
    m.points.push_back({-5, -5, -5});
    const auto one = extract_boundary(m, 1);
    CHECK(one.report.duplicate_cells == 2);
    CHECK(one.report.unused_nodes == 1);
    CHECK(one.report.unmatched_facets == 1);
    CHECK(one.report.repeated_facets >= 1);
    CHECK(one.report.sheet_faces > 0);
    CHECK(one.report.interface_faces > 0);
    CHECK(one.report.inverted_cells > 0);
    CHECK(one.region_tag.size() == 2);
    CHECK(one.surface.num_triangles() > 3 * 2048);
    check_same(one, extract_boundary(m));
    check_same(one, extract_boundary(m, 2));
    check_same(one, extract_boundary(m, 3));
    // an interior face given a third cell, in the last chunk: the same message
    add_cell(m, CellType::tet, {face(30000)[0], face(30000)[1], face(30000)[2], std::uint32_t(m.points.size() - 1)}, 1);
    std::string message[2];
    for (unsigned t : {1u, 2u}) {
        try {
            extract_boundary(m, t);
        } catch (const InvalidInput& e) {
            message[t - 1] = e.what();
        }
    }
    CHECK(message[0].find("shared by 3 or more cells") != std::string::npos);
    CHECK(message[0] == message[1]);
}
