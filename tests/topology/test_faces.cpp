// MAKE_TF (§4): creases, region/tag changes, non-manifold and sheet edges, input-order independence.
#include <catch2/catch.hpp>

#include <array>

#include <set>

#include <cmath>
#include <numbers>

#include "meshbrep/extract.hpp"
#include "meshbrep/faces.hpp"
#include "meshbrep/mesh_edges.hpp"
#include "meshbrep/orient.hpp"
#include "test_support.hpp"

using namespace meshbrep;

TEST_CASE("faces: the edge directions from orient give the TFs the triangles give", "[faces]") {
    // make_faces with EdgeDirections (current after orient) and without them, on shapes with creases,
    // a non-manifold fin and a shuffled torus: the same TF tables
    SurfaceMesh fin = test::box(3, 3, 3);
    fin.points.push_back({0.5, 0.5, 3.0});
    fin.triangles.push_back({fin.triangles[MeshFaceId(0)][0], fin.triangles[MeshFaceId(0)][1],
                             MeshVertexId(static_cast<std::uint32_t>(fin.num_vertices() - 1))});
    for (const SurfaceMesh& shape : {test::box(4, 3, 2), test::cylinder(16, 3), fin,
                                     test::scramble(test::torus(300, 100), 3).mesh}) {
        Brep with, without;
        for (Brep* b : {&with, &without}) {
            b->mesh = test::scramble(shape, 11).mesh;
            EdgeDirections directions;
            b->mesh_edges = build_mesh_edges(b->mesh, 1, &directions);
            orient_triangulation(b->mesh, b->mesh_edges, &directions);
            make_faces(*b, {.crease_deg = 30}, b == &with ? &directions : nullptr);
        }
        CHECK(with.mesh_face_face == without.mesh_face_face);
        CHECK(with.face_mesh_faces == without.face_mesh_faces);
        CHECK(with.face_bounding_edges == without.face_bounding_edges);
    }
}

TEST_CASE("faces: a subdivided box has its 6 sides as TFs, whatever the crease below 90", "[faces]") {
    const double crease = GENERATE(1.0, 30.0, 89.0);
    auto r = extract_surface(test::box(4, 3, 2, {2, 1.5, 1}), test::options(crease));
    REQUIRE(r.verify.ok());
    CHECK(summary(r.brep) == Summary{.tv = 8, .te = 12, .tl = 6, .tf = 6, .ts = 1, .tr = 1});
    for (std::uint32_t f = 0; f < 6; ++f) CHECK(r.brep.face_loops.row_size(FaceId(f)) == 1);
    // TF ids by the canonical key (no regions or tags on a bare surface: geometry alone): the
    // lexicographically smallest point, then the centroid. On [0,2]x[0,1.5]x[0,1] the sides x=0,
    // y=0, z=0 share the origin and go by their centroids (0,.75,.5) < (1,0,.5) < (1,.75,0); then
    // z=1 (lowest point (0,0,1)), y=1.5 ((0,1.5,0)), x=2 ((2,0,0)).
    const std::array<std::pair<int, double>, 6> plane{{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1.5}, {0, 2}}};
    for (std::uint32_t f = 0; f < 6; ++f)
        for (MeshFaceId t : r.brep.face_mesh_faces[FaceId(f)])
            for (MeshVertexId v : r.brep.mesh.triangles[t]) CHECK(r.brep.mesh.points[v][plane[f].first] == plane[f].second);
}

TEST_CASE("faces: the TF numbering does not depend on the order or orientation of the MFs", "[faces]") {
    const auto box = test::box(4, 3, 2, {2, 1.5, 1});
    const auto a = extract_surface(box, test::options(30));
    for (unsigned seed : {1u, 2u, 3u}) {
        const auto s = test::scramble(box, seed, true, true, false);  // shuffled and flipped, not moved
        const auto b = extract_surface(s.mesh, test::options(30));
        REQUIRE(b.brep.num_faces() == a.brep.num_faces());
        for (FaceId f : a.brep.face_ids()) {
            std::set<Point> pa, pb;
            for (MeshFaceId t : a.brep.face_mesh_faces[f])
                for (MeshVertexId v : a.brep.mesh.triangles[t]) pa.insert(a.brep.mesh.points[v]);
            for (MeshFaceId t : b.brep.face_mesh_faces[f])
                for (MeshVertexId v : b.brep.mesh.triangles[t]) pb.insert(b.brep.mesh.points[v]);
            CHECK(pa == pb);
        }
    }
}

TEST_CASE("faces: above the box's 90-degree dihedral the whole box is one TF", "[faces]") {
    auto r = extract_surface(test::box(2, 2, 2), test::options(91));
    REQUIRE(r.verify.ok());
    CHECK(summary(r.brep) == Summary{.tf = 1, .ts = 1, .tr = 1});
}

TEST_CASE("faces: cylinder with caps: 3 TF, 2 cycle TEs with one TV each, 4 TL", "[faces]") {
    // side (one TF: its 15-degree dihedrals are below 30), two caps; rims are 90-degree creases;
    // each rim is a cycle of degree-2 MVs turning by 15 degrees: one TE, one TV at its smallest MV.
    auto r = extract_surface(test::cylinder(24, 3));
    REQUIRE(r.verify.ok());
    CHECK(summary(r.brep) == Summary{.tv = 2, .te = 2, .tl = 4, .tf = 3, .ts = 1, .tr = 1});
    for (std::uint32_t e = 0; e < 2; ++e) {
        const auto ends = r.brep.edge_ends[EdgeId(e)];
        CHECK(ends[0] == ends[1]);
        const auto chain = r.brep.edge_chain[EdgeId(e)];
        CHECK(chain.size() == 25);
        CHECK(chain.front() == chain.back());
        CHECK(chain.front() == *std::min_element(chain.begin(), chain.end()));  // TV at the smallest MV
        CHECK(chain[1] < chain[chain.size() - 2]);                            // towards its smaller neighbour
    }
}

TEST_CASE("faces: sphere and torus are single TFs with no loop", "[faces]") {
    auto s = extract_surface(test::sphere(8, 16));
    REQUIRE(s.verify.ok());
    CHECK(summary(s.brep) == Summary{.tf = 1, .ts = 1, .tr = 1});
    auto t = extract_surface(test::torus(24, 16));
    REQUIRE(t.verify.ok());
    CHECK(summary(t.brep) == Summary{.tf = 1, .ts = 1, .tr = 1});
    CHECK(t.brep.face_loops.row_size(FaceId(0)) == 0);
}

TEST_CASE("faces: a surface-tag change bounds TFs even on a flat surface", "[faces]") {
    // a flat 4x1 strip of quads in the plane z=0, left half tag 1, right half tag 2:
    //   0---1---2---3---4
    //   | 1 | 1 | 2 | 2 |
    //   5---6---7---8---9
    std::vector<Point> p;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 5; ++i) p.push_back({double(i), double(j), 0});
    std::vector<std::array<std::uint32_t, 3>> t;
    for (std::uint32_t i = 0; i < 4; ++i) {
        t.push_back({i, i + 1, i + 6});
        t.push_back({i, i + 6, i + 5});
    }
    SurfaceMesh m = test::make_mesh(p, t);
    auto plain = extract_surface(m);
    REQUIRE(plain.verify.ok());
    CHECK(test::faces_edges(plain.brep) == Summary{.tv = 4, .te = 4, .tl = 1, .tf = 1});  // a rectangle
    for (int f = 0; f < 8; ++f) m.surface_tag.push_back(f < 4 ? 1 : 2);
    auto tagged = extract_surface(m);
    REQUIRE(tagged.verify.ok());
    // two rectangles sharing the segment 2-7: TVs at the 4 corners and at 2 and 7 (3 bounding MEs)
    CHECK(test::faces_edges(tagged.brep) == Summary{.tv = 6, .te = 7, .tl = 2, .tf = 2});
    CHECK(tagged.brep.face_surface_tag[FaceId(0)] == 1);
    CHECK(tagged.brep.face_surface_tag[FaceId(1)] == 2);
}

TEST_CASE("faces: a region-pair change bounds TFs; face_regions comes from the sides", "[faces]") {
    SurfaceMesh m = test::box(2, 2, 2);
    // pretend the box is region 0 inside; mark the MFs of the side x=0 as facing region 1 instead
    for (std::uint32_t f = 0; f < m.num_triangles(); ++f) {
        const auto& t = m.triangles[MeshFaceId(f)];
        const bool x0 = m.points[t[0]][0] == 0 && m.points[t[1]][0] == 0 && m.points[t[2]][0] == 0;
        m.triangle_regions.push_back({x0 ? RegionId(1) : RegionId(), RegionId(0)});
    }
    auto r = extract_surface(m, test::options(180));  // no creases at all: only the side change splits
    REQUIRE(r.verify.ok());
    CHECK(summary(r.brep).tf == 2);
    // the square rim of the x=0 side (8 MEs) turns by 90 degrees at the 4 box corners: 4 TVs, 4 TEs
    CHECK(test::faces_edges(r.brep) == Summary{.tv = 4, .te = 4, .tl = 2, .tf = 2});
    int with_front = 0;
    for (std::uint32_t f = 0; f < 2; ++f) with_front += r.brep.face_regions[FaceId(f)].front == RegionId(1);
    CHECK(with_front == 1);
}

TEST_CASE("faces: a non-manifold edge bounds all its TFs (three fins on one edge)", "[faces]") {
    //        4
    //        |     three triangles 0-1-2, 0-1-3, 0-1-4 share the edge 0-1
    //   2 -- 0/1 -- 3
    const SurfaceMesh m = test::make_mesh({{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {-1, 0.1, 0}, {0, 1, 0}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
    auto r = extract_surface(m);
    REQUIRE(r.verify.ok());
    // each fin is a TF bounded by the shared TE 0-1 and a two-ME sheet TE bent at its far corner (90ish deg):
    // TVs 0 and 1 (3 TEs meet: degree 4 over all bounding MEs) + the 3 tips (corners) = 5;
    // TEs: the shared edge + 2 per fin = 7
    CHECK(test::faces_edges(r.brep) == Summary{.tv = 5, .te = 7, .tl = 3, .tf = 3});
}

TEST_CASE("faces: same partition and counts for any triangle order, orientation and placement", "[faces][property]") {
    const auto seed = GENERATE(1u, 2u, 3u, 4u, 5u);
    for (const SurfaceMesh& shape : {test::box(3, 2, 2), test::cylinder(20, 2), test::twisted_ring(24), test::spiral(3, 16, 3)}) {
        const ExtractOptions o = test::options(30);
        auto ref = extract_surface(shape, o);
        REQUIRE(ref.verify.ok());
        auto s = test::scramble(shape, seed);
        auto r = extract_surface(s.mesh, o);
        REQUIRE(r.verify.ok());
        CHECK(summary(r.brep) == summary(ref.brep));
        CHECK(test::partition(r.brep, &s.original) == test::partition(ref.brep));
        CHECK(test::edge_partition(r.brep, &s.original) == test::edge_partition(ref.brep));
    }
}

TEST_CASE("faces: degenerate triangles neither glue creases nor split faces", "[faces]") {
    // a folded sheet: two unit squares meeting at 90 degrees along y in {0, 1}, x = 0, with a zero-area
    // sliver 1-5-2 on the crease (MV 5 = (0, 0.5, 0) in the middle of the crease ME 1-2):
    //   square A in z=0 (x<=0): 0 1 2 3, square B in x=0 (z>=0): 1 4 . . .
    std::vector<Point> p = {{-1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {-1, 1, 0}, {0, 0, 1}, {0, 0.5, 0}, {0, 1, 1}};
    // A: 0-1-2-3 split at 0-2 but the side 1-2 is replaced by 1-5, 5-2 on B's side with the sliver 1-2-5... keep simple:
    // A: triangles (0,1,2), (0,2,3); sliver (2,1,5); B: (1,4,5), (5,4,6), (5,6,2)
    const SurfaceMesh m = test::make_mesh(p, {{0, 1, 2}, {0, 2, 3}, {2, 1, 5}, {1, 4, 5}, {5, 4, 6}, {5, 6, 2}});
    auto r = extract_surface(m);
    REQUIRE(r.verify.ok());
    CHECK(summary(r.brep).tf == 2);  // A (with the sliver) and B
    CHECK(r.brep.mesh_face_face[MeshFaceId(2)] == r.brep.mesh_face_face[MeshFaceId(0)]);
}

TEST_CASE("faces: a dihedral a hair from the crease angle is decided as with double normals", "[faces]") {
    // Two triangles hinged on the x axis, the second turned by PHI. The crease test reads normals
    // rounded to float and decides again from the double ones when too close to call: with the
    // crease angle set 1e-7 .. 1e-3 degrees either side of the hinge's, the TF count must follow
    // the definition (dot of the double unit normals below cos(crease)), computed here.
    for (const double phi : {0.3, 0.5235987755982988, 0.7, 1.1, 1.9, 2.6}) {
        SurfaceMesh m;
        for (const Point& p : {Point{0, 0, 0}, Point{1, 0, 0}, Point{0.37, 1.13, 0}, Point{0.61, -1.07 * std::cos(phi), -1.07 * std::sin(phi)}})
            m.points.push_back(p);
        m.triangles.push_back({MeshVertexId(0), MeshVertexId(1), MeshVertexId(2)});
        m.triangles.push_back({MeshVertexId(1), MeshVertexId(0), MeshVertexId(3)});
        auto unit = [&](int f) {
            const auto& t = m.triangles[MeshFaceId(f)];
            const Point a = m.points[t[0]], b = m.points[t[1]], c = m.points[t[2]];
            const Point u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            const Point n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
            const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            return Point{n[0] / len, n[1] / len, n[2] / len};
        };
        const Point na = unit(0), nb = unit(1);
        const double d = na[0] * nb[0] + na[1] * nb[1] + na[2] * nb[2];
        const double hinge_deg = std::acos(d) * 180.0 / std::numbers::pi;
        int splits = 0, joins = 0;
        for (const double delta : {-1e-3, -1e-5, -1e-6, -1e-7, 1e-7, 1e-6, 1e-5, 1e-3}) {
            const double crease = hinge_deg + delta;
            const bool expect_crease = d < std::cos(crease * std::numbers::pi / 180.0);
            Brep b;
            b.mesh = m;
            b.mesh_edges = build_mesh_edges(b.mesh);
            orient_triangulation(b.mesh, b.mesh_edges);
            make_faces(b, {.crease_deg = crease});
            INFO("phi " << phi << " delta " << delta);
            CHECK(b.face_mesh_faces.size() == (expect_crease ? 2u : 1u));
            (expect_crease ? splits : joins) += 1;
        }
        CHECK(splits >= 3);  // both decisions are exercised at each hinge
        CHECK(joins >= 3);
    }
}
