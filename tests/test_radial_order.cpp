// RADIAL_ORDER on fans of pages around one ME: exact order for pages 1e-12 rad apart, ties reported.
#include <catch2/catch.hpp>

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
