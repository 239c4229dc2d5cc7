// RADIAL_ORDER on fans of pages around one ME: exact order for pages 1e-12 rad apart, ties reported.
#include <catch2/catch.hpp>

#include "meshbrep/mesh_edges.hpp"
#include "meshbrep/radial_order.hpp"
#include "shell_fixtures.hpp"

using namespace meshbrep;
using namespace shells_test;

namespace {

// Pages (a, b, c_i) around the axis a = (0,0,0) -> b = (0,0,1) (MV ids 0 and 1: the ME's
// direction is +z), looking down from +z, angles counterclockwise:
//
//            (0,1)  pi/2
//              |
//   (-1,0) ----a---- (1,0)   theta = 0: page 0, the reference (smallest MF id)
//     pi       |
//            (0,-1) 3pi/2
Brep fan(const std::vector<Point>& tips) {
    Soup s;
    s.points = {{0, 0, 0}, {0, 0, 1}};
    for (std::uint32_t i = 0; i < tips.size(); ++i) {
        s.points.push_back(tips[i]);
        // alternate the direction in which pages run along the ME: it must not matter
        if (i % 2) s.tris.push_back({0, 1, i + 2});
        else s.tris.push_back({1, 0, i + 2});
    }
    return brep_of(s, false);
}

std::vector<std::uint32_t> order_of(const Brep& b, bool& ok) {
    std::vector<MeshFaceId> order;
    ok = radial_order(b.mesh, b.mesh_edges, MeshEdgeId(0), order);
    std::vector<std::uint32_t> out;
    for (auto f : order) out.push_back(f.value);
    return out;
}

}  // namespace

TEST_CASE("pages 1e-12 rad apart order by their exact angle", "[radial]") {
    // MF i has tip i; angles: 0, pi, 1e-12, 3pi/2, pi-1e-12, pi/2, 2pi-1e-12, pi+1e-12
    auto b = fan({{1, 0, 0.5}, {-1, 0, 0.2}, {1, 1e-12, 0.5}, {0, -1, 0.9},
                  {-1, 1e-12, 0.5}, {0, 1, 0.1}, {1, -1e-12, 0.5}, {-1, -1e-12, 0.7}});
    REQUIRE(b.mesh_edges.ends[MeshEdgeId(0)][0] == MeshVertexId(0));
    REQUIRE(b.mesh_edges.face_count(MeshEdgeId(0)) == 8);
    bool ok = false;
    auto order = order_of(b, ok);
    CHECK(ok);
    CHECK(order == std::vector<std::uint32_t>{0, 2, 5, 4, 1, 7, 3, 6});
}

TEST_CASE("tips far along the axis or far out do not change the angle", "[radial]") {
    // same directions as above at radii 1e-6 .. 1e6 and heights -5 .. 5
    auto b = fan({{1e-6, 0, -5}, {-1e6, 0, 5}, {1e6, 1e-6, 0.5}, {0, -3, 2}});
    bool ok = false;
    CHECK(order_of(b, ok) == std::vector<std::uint32_t>{0, 2, 1, 3});
    CHECK(ok);
}

TEST_CASE("two pages in one half-plane are reported", "[radial]") {
    // tips 1 and 2 both at angle pi/2 (coplanar, same side: overlapping faces)
    auto b = fan({{1, 0, 0.5}, {0, 1, 0.5}, {0, 3, 0.2}, {-1, 0, 0.5}});
    bool ok = true;
    auto order = order_of(b, ok);
    CHECK_FALSE(ok);
    CHECK(order == std::vector<std::uint32_t>{0, 1, 2, 3});
    // a page coplanar with the reference on its side
    auto c = fan({{1, 0, 0.5}, {0, 1, 0.5}, {2, 0, 0.2}});
    std::vector<MeshFaceId> order2;
    CHECK_FALSE(radial_order(c.mesh, c.mesh_edges, MeshEdgeId(0), order2));
}

TEST_CASE("runs_forward follows the corner order", "[radial]") {
    auto b = fan({{1, 0, 0.5}, {0, 1, 0.5}, {-1, 0, 0.5}});
    CHECK_FALSE(runs_forward(b.mesh, b.mesh_edges, MeshEdgeId(0), MeshFaceId(0)));  // 1 -> 0
    CHECK(runs_forward(b.mesh, b.mesh_edges, MeshEdgeId(0), MeshFaceId(1)));        // 0 -> 1
}

TEST_CASE("runs_forward on every side of a small mesh, as the side order says", "[radial]") {
    // The rule as documented: F runs E forward when its corner k is ends[0], side k (joining
    // corners k and k + 1) being E. Four triangles, corners in every rotation.
    SurfaceMesh m;
    for (const Point& p : std::vector<Point>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 0, 0}}) m.points.push_back(p);
    for (const auto& t : std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {3, 2, 1}, {1, 4, 3}, {4, 1, 0}})
        m.triangles.push_back({MeshVertexId(t[0]), MeshVertexId(t[1]), MeshVertexId(t[2])});
    const MeshEdges edges = build_mesh_edges(m);
    int forward = 0;
    for (std::uint32_t f = 0; f < 4; ++f) {
        for (int k = 0; k < 3; ++k) {
            const MeshEdgeId e = edges.face_edges[MeshFaceId(f)][k];
            const bool expected = m.triangles[MeshFaceId(f)][k] == edges.ends[e][0];
            CHECK(runs_forward(m, edges, e, MeshFaceId(f)) == expected);
            forward += expected;
        }
    }
    // by hand (ends are (smaller, larger)): (0,1,2) runs 0->1 and 1->2 forward, 2->0 back;
    // (3,2,1) runs 1->3 forward, 3->2 and 2->1 back; (1,4,3) runs 1->4 forward, 4->3 and 3->1
    // back; (4,1,0) runs 0->4 forward, 4->1 and 1->0 back
    CHECK(forward == 5);
    // an ME that is not a side of the triangle: not run forward
    CHECK_FALSE(runs_forward(m, edges, edges.face_edges[MeshFaceId(1)][0], MeshFaceId(0)));
}
