// MAKE_TL (§6) on the paper's examples: Moebius strip (§10.1), twisted ring (§10.2), spiral (Fig. 3).
#include <catch2/catch.hpp>

#include <numbers>

#include "meshbrep/extract.hpp"
#include "test_support.hpp"

using namespace meshbrep;

namespace {

// The TEU's first MV leaving its tail TV, and the MF corner order must have the face on the left:
// check directly that the first ME of every TEU is traversed in the corner order of some MF of the
// loop's TF (the verifier checks every ME; this is an independent spot check).
bool first_me_follows_an_mf(const Brep& b, LoopId l, EdgeUse u) {
    const auto chain = b.edge_chain[u.edge];
    const MeshVertexId from = u.reversed ? chain[chain.size() - 1] : chain[0];
    const MeshVertexId to = u.reversed ? chain[chain.size() - 2] : chain[1];
    for (MeshFaceId f : b.face_mesh_faces[b.loop_face[l]])
        for (int k = 0; k < 3; ++k)
            if (b.mesh.triangles[f][k] == from && b.mesh.triangles[f][(k + 1) % 3] == to) return true;
    return false;
}

}  // namespace

TEST_CASE("loops: each cube TL is 4 TEUs head to tail with the face on the left", "[loops]") {
    auto r = extract_surface(test::cube());
    REQUIRE(r.verify.ok());
    const Brep& b = r.brep;
    REQUIRE(b.num_loops() == 6);
    std::vector<int> uses_per_edge(12, 0);
    for (std::uint32_t l = 0; l < 6; ++l) {
        CHECK(b.loop_uses.row_size(LoopId(l)) == 4);
        for (EdgeUse u : b.loop_uses[LoopId(l)]) {
            ++uses_per_edge[u.edge.value];
            CHECK(first_me_follows_an_mf(b, LoopId(l), u));
        }
    }
    // every cube edge bounds two faces, once each, in opposite directions (the cube is oriented)
    for (int n : uses_per_edge) CHECK(n == 2);
}

TEST_CASE("loops: Moebius strip in regular order: one TF cut by one forced TE used twice the same way", "[loops][moebius]") {
    // One quad across, 24 around: the dual graph is a cycle of 48 triangles, the flood from MF 0 is a
    // path and exactly one ME (a rung joining the two sides of the strip) is left incompatible: the
    // forced TE. Its two MVs are on the boundary curve (one closed curve of 48 MEs turning by less
    // than 45 degrees), where 3 bounding MEs meet: 2 TVs; the boundary splits into 2 TEs; 3 TEs.
    auto r = extract_surface(test::moebius(24, 1));
    REQUIRE(r.verify.ok());
    const Brep& b = r.brep;
    CHECK_FALSE(b.orientable);
    CHECK(test::faces_edges(b) == Summary{.tv = 2, .te = 3, .tl = 1, .tf = 1});
    // the loop: boundary, cut, boundary, cut; the cut (the TE with one ME) is used twice, same way (Fig. 2)
    EdgeId cut;
    for (std::uint32_t e = 0; e < 3; ++e)
        if (b.edge_mesh_edges.row_size(EdgeId(e)) == 1) cut = EdgeId(e);
    REQUIRE(cut.valid());
    CHECK(b.loop_uses.row_size(LoopId(0)) == 4);
    const auto n = test::uses_of(b, LoopId(0), cut);
    CHECK(((n[0] == 2 && n[1] == 0) || (n[0] == 0 && n[1] == 2)));
}

TEST_CASE("loops: Moebius strip in shuffled order: a valid BRep of one TF, whatever the cut", "[loops][moebius]") {
    // Any cut the flood leaves is a set of MEs every orientation-reversing cycle crosses; the flood's
    // tree of compatible manifold MEs still spans all MFs, so they form one TF (no creases: 180).
    const auto seed = GENERATE(range(1u, 11u));
    auto s = test::scramble(test::moebius(32, 4), seed);
    auto r = extract_surface(s.mesh, test::options(180));
    REQUIRE(r.verify.ok());
    CHECK_FALSE(r.brep.orientable);
    CHECK(summary(r.brep).tf == 1);
    CHECK(summary(r.brep).tl >= 1);
    CHECK(summary(r.brep).te >= 2);  // the boundary and at least one forced TE
}

TEST_CASE("loops: twisted ring: 1 TV, 1 TE, 1 TF, one TL using the TE both ways", "[loops]") {
    // The 4 sides join into one strip (dihedrals between neighbouring quads ~15 degrees < 30); the
    // 4 corner creases (90 degrees) join into one closed curve going 4 times around, turning by
    // ~15 degrees at each MV: one cycle TE with one TV. The strip meets the crease on both sides:
    // two fan sectors at the TV, two cycles of uses, one TL through the TV (same, then reversed).
    auto r = extract_surface(test::twisted_ring(24));
    REQUIRE(r.verify.ok());
    const Brep& b = r.brep;
    CHECK(b.orientable);
    CHECK(summary(b) == Summary{.tv = 1, .te = 1, .tl = 1, .tf = 1, .ts = 1, .tr = 1});  // a closed solid
    CHECK(b.edge_chain.row_size(EdgeId(0)) == 4 * 24 + 1);
    const auto n = test::uses_of(b, LoopId(0), EdgeId(0));
    CHECK(n[0] == 1);
    CHECK(n[1] == 1);
}

TEST_CASE("loops: spiral of Fig. 3: one TE used three times in one loop", "[loops][spiral]") {
    // Boundary of the strip's parameter rectangle: the plane spiral S (t: 0 -> 3), the last string
    // S(3) -> Q, the axis C three times (Q->P, P->Q, Q->P), the first string P -> S(0). C's MEs have
    // one MF per turn (non-manifold), the rest of the boundary is sheet. Corners (turning > 45 deg)
    // at S(0), S(3), P and Q: 4 TVs, 4 TEs, one loop of 6 TEUs. No creases (180).
    auto r = extract_surface(test::spiral(3, 16, 3), test::options(180));
    REQUIRE(r.verify.ok());
    const Brep& b = r.brep;
    CHECK(test::faces_edges(b) == Summary{.tv = 4, .te = 4, .tl = 1, .tf = 1});
    CHECK(b.loop_uses.row_size(LoopId(0)) == 6);
    int axis_uses = 0;
    for (std::uint32_t e = 0; e < 4; ++e) {
        const auto n = test::uses_of(b, LoopId(0), EdgeId(e));
        if (n[0] + n[1] == 3) {
            axis_uses = 3;
            CHECK(std::abs(n[0] - n[1]) == 1);  // same, reversed, same (or the reverse)
        } else {
            CHECK(n[0] + n[1] == 1);
        }
    }
    CHECK(axis_uses == 3);
    // and with 5 turns, 5 uses: "one could continue wrapping the spiral ad infinitum"
    auto r5 = extract_surface(test::spiral(5, 16, 3), test::options(180));
    REQUIRE(r5.verify.ok());
    CHECK(test::faces_edges(r5.brep) == Summary{.tv = 4, .te = 4, .tl = 1, .tf = 1});
    CHECK(r5.brep.loop_uses.row_size(LoopId(0)) == 8);
}

TEST_CASE("loops: a square with a square hole has two loops; touching at a TV, one", "[loops]") {
    // 4x4 grid of unit quads in z=0 with the middle 2x2 removed: one TF, outer and inner loops.
    std::vector<Point> p;
    for (int j = 0; j <= 4; ++j)
        for (int i = 0; i <= 4; ++i) p.push_back({double(i), double(j), 0});
    auto grid = [](int holes_i0, int holes_i1, int holes_j0, int holes_j1) {
        std::vector<std::array<std::uint32_t, 3>> t;
        for (std::uint32_t j = 0; j < 4; ++j)
            for (std::uint32_t i = 0; i < 4; ++i) {
                if (int(i) >= holes_i0 && int(i) < holes_i1 && int(j) >= holes_j0 && int(j) < holes_j1) continue;
                const std::uint32_t a = j * 5 + i;
                t.push_back({a, a + 1, a + 6});
                t.push_back({a, a + 6, a + 5});
            }
        return t;
    };
    auto hole = extract_surface(test::make_mesh(p, grid(1, 3, 1, 3)));
    REQUIRE(hole.verify.ok());
    CHECK(test::faces_edges(hole.brep) == Summary{.tv = 8, .te = 8, .tl = 2, .tf = 1});
    // hole in the corner 2x2 block [2,4]x[2,4] minus... use a hole [1,2]x[1,2] plus [2,3]x[2,3]: two
    // squares touching at MV (2,2), which has 4 bounding MEs: one boundary with a pinch, one TL
    auto pinch = grid(1, 2, 1, 2);
    auto more = grid(2, 3, 2, 3);
    std::vector<std::array<std::uint32_t, 3>> both;
    for (auto& t : pinch) {  // keep triangles of neither hole
        const bool in_second = std::find(more.begin(), more.end(), t) == more.end();
        if (!in_second) both.push_back(t);
    }
    auto r = extract_surface(test::make_mesh(p, both));
    REQUIRE(r.verify.ok());
    // outer square: 4 corners; holes: corners at (1,1),(2,1),(1,2) and (3,2),(2,3),(3,3) and the pinch (2,2)
    CHECK(test::faces_edges(r.brep) == Summary{.tv = 11, .te = 12, .tl = 2, .tf = 1});
}
