// build_mesh_edges and ORIENT_TRIANGULATION (§3).
#include <catch2/catch.hpp>

#include "meshbrep/errors.hpp"
#include "meshbrep/mesh_edges.hpp"
#include "meshbrep/orient.hpp"
#include "test_support.hpp"

using namespace meshbrep;

namespace {
bool all_manifold_edges_compatible(const SurfaceMesh& m, const MeshEdges& e) {
    for (std::uint32_t i = 0; i < e.size(); ++i)
        if (e.face_count(MeshEdgeId(i)) == 2 &&
            !compatibly_oriented(m, e, MeshEdgeId(i), e.faces[MeshEdgeId(i)][0], e.faces[MeshEdgeId(i)][1]))
            return false;
    return true;
}
}  // namespace

TEST_CASE("mesh edges: a cube has 18 MEs, each with its 2 MFs ascending", "[mesh_edges]") {
    // 12 triangles x 3 sides / 2 = 18 edges (12 cube edges + 6 face diagonals).
    const SurfaceMesh m = test::cube();
    const MeshEdges e = build_mesh_edges(m);
    REQUIRE(e.size() == 18);
    for (std::uint32_t i = 0; i < e.size(); ++i) {
        const MeshEdgeId id(i);
        REQUIRE(e.face_count(id) == 2);
        CHECK(e.faces[id][0] < e.faces[id][1]);
        CHECK(e.ends[id][0] < e.ends[id][1]);
        if (i) CHECK(e.ends[MeshEdgeId(i - 1)] < e.ends[id]);  // ids follow the sorted key order
    }
    for (std::uint32_t f = 0; f < m.num_triangles(); ++f)
        for (int k = 0; k < 3; ++k) {
            const auto& ends = e.ends[e.face_edges[MeshFaceId(f)][k]];
            const auto a = m.triangles[MeshFaceId(f)][k], b = m.triangles[MeshFaceId(f)][(k + 1) % 3];
            CHECK(((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)));
        }
}

TEST_CASE("mesh edges: a non-manifold edge keeps all its triangles", "[mesh_edges]") {
    //  three triangles on the edge 0-1 (a book with 3 pages), plus one sheet edge each side
    const SurfaceMesh m = test::make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
    const MeshEdges e = build_mesh_edges(m);
    REQUIRE(e.size() == 7);  // 0-1 shared, 2 more per triangle
    CHECK(e.face_count(MeshEdgeId(0)) == 3);  // key (0,1) sorts first
}

TEST_CASE("mesh edges: bad triangles are rejected, not crashed on", "[mesh_edges]") {
    CHECK_THROWS_AS(build_mesh_edges(test::make_mesh({{0, 0, 0}, {1, 0, 0}}, {{0, 1, 1}})), InvalidInput);
    CHECK_THROWS_AS(build_mesh_edges(test::make_mesh({{0, 0, 0}, {1, 0, 0}}, {{0, 1, 7}})), InvalidInput);
    CHECK(build_mesh_edges(SurfaceMesh{}).size() == 0);
}

TEST_CASE("mesh edges: the same on 1..4 threads, errors naming the first bad MF", "[mesh_edges]") {
    // A shuffled torus of 140,000 MVs and 280,000 MFs (so the MFs split into up to 4 chunks and
    // the buckets into 2 ranges), with 3 more MFs on one ME of the first MF and of the last (a
    // non-manifold ME in each range of buckets, its MFs from different chunks).
    SurfaceMesh m = test::scramble(test::torus(700, 200), 5).mesh;
    const std::uint32_t nf0 = static_cast<std::uint32_t>(m.num_triangles());
    for (const MeshFaceId f : {MeshFaceId(0), MeshFaceId(nf0 - 1)}) {
        const auto t = m.triangles[f];
        for (int page = 0; page < 3; ++page) {
            m.points.push_back({double(page), 7.0, double(f.value)});
            m.triangles.push_back({t[0], t[1], MeshVertexId(static_cast<std::uint32_t>(m.num_vertices() - 1))});
        }
    }
    const MeshEdges one = build_mesh_edges(m, 1);
    REQUIRE(one.size() == 3 * 280'000 / 2 + 2 * 3 * 2);  // the torus' MEs, 2 new per page
    std::size_t book = 0;
    for (std::uint32_t i = 0; i < one.size(); ++i) book += one.face_count(MeshEdgeId(i)) == 5;
    CHECK(book == 2);
    for (unsigned threads : {2u, 3u, 4u}) {
        const MeshEdges many = build_mesh_edges(m, threads);
        CHECK(many.ends == one.ends);
        CHECK(many.faces == one.faces);
        CHECK(many.face_edges == one.face_edges);
    }
    // a repeated vertex in MF 200,000 (the third chunk on 4 threads), a missing one in MF 250,000
    m.triangles[MeshFaceId(250'000)][2] = MeshVertexId(1'000'000);
    m.triangles[MeshFaceId(200'000)][1] = m.triangles[MeshFaceId(200'000)][0];
    for (unsigned threads : {1u, 2u, 4u}) {
        try {
            build_mesh_edges(m, threads);
            FAIL("no error");
        } catch (const InvalidInput& e) {
            CHECK(std::string(e.what()).rfind("triangle 200000 repeats vertex", 0) == 0);
        }
    }
}

namespace {
// Which way each listed MF runs its ME, from the triangles themselves (what EdgeDirections caches).
EdgeDirections directions_from_triangles(const SurfaceMesh& m, const MeshEdges& e) {
    EdgeDirections directions;
    for (std::uint32_t i = 0; i < e.size(); ++i)
        for (MeshFaceId f : e.faces[MeshEdgeId(i)]) {
            const auto& t = m.triangles[f];
            const auto& ends = e.ends[MeshEdgeId(i)];
            bool forward = false;
            for (int k = 0; k < 3; ++k) forward |= t[k] == ends[0] && t[(k + 1) % 3] == ends[1];
            directions.push_back(forward ? 1 : 0);
        }
    return directions;
}
}  // namespace

TEST_CASE("mesh edges: the direction of each MF along its MEs, on 1..4 threads", "[mesh_edges]") {
    SurfaceMesh m = test::scramble(test::torus(700, 200), 6).mesh;  // 280,000 MFs, shuffled and flipped
    const EdgeDirections want = directions_from_triangles(m, build_mesh_edges(m));
    for (unsigned threads : {1u, 2u, 3u, 4u}) {
        EdgeDirections directions{9, 9};  // replaced
        const MeshEdges e = build_mesh_edges(m, threads, &directions);
        CHECK(directions == want);
        CHECK(directions == directions_from_triangles(m, e));
    }
}

TEST_CASE("orient: with the edge directions it flips the same MFs and keeps them current", "[orient]") {
    const auto seed = GENERATE(1u, 2u, 3u);
    for (const SurfaceMesh& shape : {test::box(3, 2, 4), test::torus(12, 8), test::sphere(6, 10),
                                     test::scramble(test::torus(400, 200), 7).mesh}) {
        auto s = test::scramble(shape, seed);
        SurfaceMesh plain_mesh = s.mesh;
        MeshEdges plain_edges = build_mesh_edges(plain_mesh);
        const OrientResult plain = orient_triangulation(plain_mesh, plain_edges);
        EdgeDirections directions;
        MeshEdges e = build_mesh_edges(s.mesh, 2, &directions);
        const OrientResult r = orient_triangulation(s.mesh, e, &directions);
        CHECK(r.flipped == plain.flipped);
        CHECK(r.pieces == plain.pieces);
        CHECK(s.mesh.triangles == plain_mesh.triangles);
        CHECK(e.face_edges == plain_edges.face_edges);
        CHECK(directions == directions_from_triangles(s.mesh, e));
    }
    // a Moebius strip is not orientable: the flood flips instead, and the directions are emptied
    SurfaceMesh strip = test::moebius(24, 3);
    EdgeDirections directions;
    MeshEdges e = build_mesh_edges(strip, 1, &directions);
    REQUIRE_FALSE(directions.empty());
    CHECK_FALSE(orient_triangulation(strip, e, &directions).orientable());
    CHECK(directions.empty());
    // directions of other MEs are not used, and emptied
    EdgeDirections wrong{1, 0, 1};
    SurfaceMesh box = test::box(2, 2, 2);
    MeshEdges be = build_mesh_edges(box);
    orient_triangulation(box, be, &wrong);
    CHECK(wrong.empty());
}

TEST_CASE("orient: randomly flipped closed surfaces come out consistent", "[orient]") {
    const auto seed = GENERATE(1u, 2u, 3u, 4u);
    for (const SurfaceMesh& shape : {test::box(3, 2, 4), test::cylinder(16, 3), test::torus(12, 8), test::sphere(6, 10)}) {
        auto s = test::scramble(shape, seed);
        MeshEdges e = build_mesh_edges(s.mesh);
        const OrientResult r = orient_triangulation(s.mesh, e);
        CHECK(r.pieces == 1);
        CHECK(r.orientable());
        CHECK(all_manifold_edges_compatible(s.mesh, e));
        // face_edges was updated with the flips: it still matches the corner order
        const MeshEdges fresh = build_mesh_edges(s.mesh);
        CHECK(fresh.face_edges == e.face_edges);
    }
}

TEST_CASE("orient: the seed (smallest MF) keeps its orientation; disjoint pieces are separate", "[orient]") {
    SurfaceMesh m = test::cube();
    std::swap(m.triangles[MeshFaceId(5)][1], m.triangles[MeshFaceId(5)][2]);
    const auto first = m.triangles[MeshFaceId(0)];
    MeshEdges e = build_mesh_edges(m);
    const OrientResult r = orient_triangulation(m, e);
    CHECK(r.flipped == 1);
    CHECK(m.triangles[MeshFaceId(0)] == first);
    // two cubes side by side, not touching: two pieces
    SurfaceMesh two = test::cube();
    const SurfaceMesh other = test::cube();
    for (auto p : other.points) two.points.push_back({p[0] + 3, p[1], p[2]});
    for (auto t : other.triangles) two.triangles.push_back({MeshVertexId(t[0].value + 8), MeshVertexId(t[1].value + 8), MeshVertexId(t[2].value + 8)});
    MeshEdges e2 = build_mesh_edges(two);
    CHECK(orient_triangulation(two, e2).pieces == 2);
}

TEST_CASE("orient: the Moebius strip is reported non-orientable", "[orient]") {
    SurfaceMesh m = test::moebius(24, 2);
    MeshEdges e = build_mesh_edges(m);
    const OrientResult r = orient_triangulation(m, e);
    CHECK(r.pieces == 1);
    CHECK(r.non_orientable_pieces == 1);
}

TEST_CASE("orient: check_orientation never flips, only reports", "[orient]") {
    SurfaceMesh m = test::cube();
    std::swap(m.triangles[MeshFaceId(3)][1], m.triangles[MeshFaceId(3)][2]);
    const SurfaceMesh before = m;
    const MeshEdges e = build_mesh_edges(m);
    const OrientResult r = check_orientation(m, e);
    CHECK(r.flipped == 0);
    CHECK(r.non_orientable_pieces == 1);
    CHECK(m.triangles == before.triangles);
    CHECK(check_orientation(test::cube(), build_mesh_edges(test::cube())).orientable());
}

TEST_CASE("orient: sheets crossing at non-manifold MEs are glued back for the orientability report", "[orient]") {
    // Two cubes touching along one edge (x = y = 0): the edge has 4 MFs; straight across it, the
    // faces of one cube continue into the other's in the planes x = 0 and y = 0, with normals
    // pointing opposite ways: consistent, so still orientable.
    SurfaceMesh two = test::cube();
    for (auto p : test::cube().points) two.points.push_back({p[0] - 1, p[1] - 1, p[2]});
    for (auto t : test::cube().triangles) two.triangles.push_back({MeshVertexId(t[0].value + 8), MeshVertexId(t[1].value + 8), MeshVertexId(t[2].value + 8)});
    // weld the shared edge: cube 2's vertices (1,1,z) -> cube 1's (0,0,z), i.e. 8+3 -> 0, 8+7 -> 4
    for (auto& t : two.triangles)
        for (auto& v : t) v = v.value == 11 ? MeshVertexId(0) : v.value == 15 ? MeshVertexId(4) : v;
    MeshEdges e = build_mesh_edges(two);
    const OrientResult r = orient_triangulation(two, e);
    CHECK(r.pieces == 2);
    CHECK(r.non_orientable_through_crossings == 0);
    CHECK(r.orientable());
}

TEST_CASE("orient: the flip count is the MFs disagreeing with the smallest one, on both paths", "[orient]") {
    // A torus grid (consistent), then MF 0 and every MF f = 1 mod 3 reversed: the MFs not reversed
    // now disagree with MF 0, which stays as it is, so exactly those are flipped back.
    SurfaceMesh m = test::torus(12, 8);
    std::size_t reversed = 0;
    for (std::uint32_t f = 0; f < m.num_triangles(); ++f)
        if (f == 0 || f % 3 == 1) std::swap(m.triangles[MeshFaceId(f)][1], m.triangles[MeshFaceId(f)][2]), ++reversed;
    const auto first = m.triangles[MeshFaceId(0)];
    MeshEdges e = build_mesh_edges(m);
    const OrientResult r = orient_triangulation(m, e);
    CHECK(r.flipped == m.num_triangles() - reversed);
    CHECK(m.triangles[MeshFaceId(0)] == first);
    CHECK(all_manifold_edges_compatible(m, e));
    // Beside a Moebius strip (the flood's path): the torus piece comes out the same.
    SurfaceMesh both = test::torus(12, 8);
    for (std::uint32_t f = 0; f < both.num_triangles(); ++f)
        if (f == 0 || f % 3 == 1) std::swap(both.triangles[MeshFaceId(f)][1], both.triangles[MeshFaceId(f)][2]);
    const SurfaceMesh strip = test::moebius(24, 2);
    const auto base = static_cast<std::uint32_t>(both.num_vertices());
    for (auto p : strip.points) both.points.push_back({p[0] + 10, p[1], p[2]});
    for (auto t : strip.triangles)
        both.triangles.push_back({MeshVertexId(t[0].value + base), MeshVertexId(t[1].value + base), MeshVertexId(t[2].value + base)});
    MeshEdges e2 = build_mesh_edges(both);
    const OrientResult r2 = orient_triangulation(both, e2);
    CHECK(r2.pieces == 2);
    CHECK(r2.non_orientable_pieces == 1);
    for (std::uint32_t f = 0; f < m.num_triangles(); ++f) CHECK(both.triangles[MeshFaceId(f)] == m.triangles[MeshFaceId(f)]);
}
