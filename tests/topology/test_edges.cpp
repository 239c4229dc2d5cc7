// MAKE_TE / TVs and MAKE_TL on the paper's examples, with counts argued from the geometry.
#include <catch2/catch.hpp>

#include "meshbrep/extract.hpp"
#include "test_support.hpp"

using namespace meshbrep;

TEST_CASE("cube: 6 TF, 12 TE, 8 TV, 6 TL", "[edges]") {
    // 6 sides (90-degree creases), 12 cube edges meeting 3 at each of 8 corners, one loop per side;
    // a closed solid: one shell, one region
    auto r = extract_surface(test::cube());
    REQUIRE(r.verify.ok());
    CHECK(summary(r.brep) == Summary{.tv = 8, .te = 12, .tl = 6, .tf = 6, .ts = 1, .tr = 1});
    for (std::uint32_t v = 0; v < 8; ++v) CHECK(r.brep.vertex_mesh_vertex[VertexId(v)] == MeshVertexId(v));  // all 8 MVs
    for (std::uint32_t e = 0; e < 12; ++e) {
        CHECK(r.brep.edge_mesh_edges.row_size(EdgeId(e)) == 1);
        const auto ends = r.brep.edge_ends[EdgeId(e)];
        CHECK(r.brep.vertex_mesh_vertex[ends[0]] < r.brep.vertex_mesh_vertex[ends[1]]);  // from the smaller MV
    }
}
