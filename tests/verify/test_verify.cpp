// The verifier accepts what the stages build and catches each kind of broken stage.
#include <catch2/catch.hpp>

#include <algorithm>

#include "meshbrep/extract.hpp"
#include "meshbrep/verify.hpp"
#include "test_support.hpp"

using namespace meshbrep;

namespace {

Brep good_cube() {
    auto r = extract_surface(test::box(2, 2, 2));
    REQUIRE(r.verify.ok());
    return r.brep;
}

bool mentions(const VerifyReport& r, const std::string& word) {
    return std::any_of(r.problems.begin(), r.problems.end(), [&](const std::string& p) { return p.find(word) != std::string::npos; });
}

}  // namespace

TEST_CASE("verify: an MF moved to another TF is caught", "[verify]") {
    Brep b = good_cube();
    b.mesh_face_face[MeshFaceId(0)] = FaceId(3);
    const auto r = verify(b);
    CHECK_FALSE(r.ok());
    CHECK(mentions(r, "faces"));
}

TEST_CASE("verify: mesh edges that disagree with the triangles are caught and named", "[verify]") {
    // each corruption of the ME table, with the problem the verifier must name (the MF-order
    // report, which runs whenever the ME-order check finds a disagreement)
    const Brep good = good_cube();
    CHECK_FALSE(mentions(verify(good), "mesh edges"));
    const MeshEdgeId e0 = good.mesh_edges.face_edges[MeshFaceId(0)][0];
    const MeshFaceId f0 = good.mesh_edges.faces[e0][0], g0 = good.mesh_edges.faces[e0][1];
    REQUIRE(f0 == MeshFaceId(0));
    {  // a side names a missing ME
        Brep b = good;
        b.mesh_edges.face_edges[MeshFaceId(0)][1] = MeshEdgeId(static_cast<std::uint32_t>(b.mesh_edges.size() + 5));
        CHECK(mentions(verify(b), "MF 0 side 1 has no ME"));
    }
    {  // a side names the wrong ME (two sides on one ME)
        Brep b = good;
        b.mesh_edges.face_edges[MeshFaceId(0)][1] = e0;
        CHECK(mentions(verify(b), "MF 0 side 1 is not ME " + std::to_string(e0.value)));
    }
    {  // an ME lists another MF instead of one of its own
        Brep b = good;
        const MeshFaceId other(f0.value + 2 == g0.value ? 3 : 2);
        b.mesh_edges.faces[e0][1] = std::max(other, f0);
        b.mesh_edges.faces[e0][0] = std::min(other, f0);
        CHECK(mentions(verify(b), "ME " + std::to_string(e0.value) + " does not list its MF " + std::to_string(g0.value)));
    }
    {  // an ME lists one of its MFs twice, the other not
        Brep b = good;
        b.mesh_edges.faces[e0][1] = f0;
        CHECK(mentions(verify(b), "ME " + std::to_string(e0.value) + " does not list its MF " + std::to_string(g0.value)));
    }
    {  // an ME that lost one of its MFs from its row (every MF it still lists is right)
        Brep b = good;
        auto& off = b.mesh_edges.faces.offsets();
        auto& items = b.mesh_edges.faces.items();
        items.erase(items.begin() + off[e0.value] + 1);
        for (std::size_t i = e0.value + 1; i < off.size(); ++i) --off[i];
        CHECK(mentions(verify(b), "ME " + std::to_string(e0.value) + " does not list its MF " + std::to_string(g0.value)));
    }
    {  // an ME whose ends are not its MFs' side
        Brep b = good;
        std::swap(b.mesh_edges.ends[e0], b.mesh_edges.ends[MeshEdgeId(e0.value + 1)]);
        CHECK(mentions(verify(b), "is not ME " + std::to_string(e0.value)));
    }
}

TEST_CASE("verify: a TF that lost a bounding ME is caught", "[verify]") {
    Brep b = good_cube();
    // drop the last bounding ME of TF 0 from its row (rows are CSR: shift the rest down)
    auto& off = b.face_bounding_edges.offsets();
    auto& items = b.face_bounding_edges.items();
    items.erase(items.begin() + off[1] - 1);
    for (std::size_t i = 1; i < off.size(); ++i) --off[i];
    CHECK_FALSE(verify(b).ok());
}

TEST_CASE("verify: a TE chain with a gap is caught", "[verify]") {
    Brep b = good_cube();
    auto chain = b.edge_chain[EdgeId(0)];
    std::swap(chain[0], chain[1]);  // the chain no longer starts at its TV, nor follows its MEs
    const auto r = verify(b);
    CHECK_FALSE(r.ok());
    CHECK(mentions(r, "edges"));
}

TEST_CASE("verify: a bounding ME on no TE is caught", "[verify]") {
    Brep b = good_cube();
    const MeshEdgeId e = b.edge_mesh_edges[EdgeId(0)][0];
    b.mesh_edge_edge[e] = EdgeId();
    CHECK_FALSE(verify(b).ok());
}

TEST_CASE("verify: a loop with a reversed TEU is caught", "[verify]") {
    Brep b = good_cube();
    auto uses = b.loop_uses[LoopId(0)];
    uses[0].reversed = !uses[0].reversed;
    const auto r = verify(b);
    CHECK_FALSE(r.ok());
    CHECK(mentions(r, "loops"));
}

TEST_CASE("verify: a loop that uses the wrong TE (not bounding its TF) is caught", "[verify]") {
    Brep b = good_cube();
    // swap one TEU between the loops of TF 0 and another TF: both loops may still close, but the
    // TEUs no longer account for the sides of their own TF's bounding MEs
    auto a = b.loop_uses[LoopId(0)];
    auto c = b.loop_uses[LoopId(5)];
    std::swap(a[0], c[0]);
    CHECK_FALSE(verify(b).ok());
}

TEST_CASE("verify: a TV that is not a TE end, or missing classification, is caught", "[verify]") {
    Brep b = good_cube();
    b.vertex_mesh_vertex.push_back(MeshVertexId(0));
    CHECK_FALSE(verify(b).ok());
    Brep c = good_cube();
    c.mesh_vertex_vertex[c.vertex_mesh_vertex[VertexId(0)]] = VertexId();
    CHECK_FALSE(verify(c).ok());
}

TEST_CASE("verify: inconsistent shells and regions are caught", "[verify]") {
    Brep b = good_cube();
    // replace the shells and regions by one shell using every TF's front, bounding region 0
    b.shell_uses.clear();
    b.shell_region.clear();
    b.shell_checks.clear();
    b.region_shells.clear();
    b.region_tag.clear();
    b.region_volume.clear();
    std::vector<FaceUse> uses;
    for (std::uint32_t f = 0; f < b.num_faces(); ++f) uses.push_back({FaceId(f), false});
    b.shell_uses.push_row(uses);
    b.shell_region.push_back(RegionId(0));
    b.shell_checks.push_back({});
    b.region_shells.push_row(std::vector<ShellId>{ShellId(0)});
    b.region_tag.push_back(kNoTag);
    b.region_volume.push_back(1.0);
    CHECK(verify(b).ok());
    Brep twice = b;  // a second shell using the same sides
    twice.shell_uses.push_row(uses);
    twice.shell_region.push_back(RegionId());
    twice.shell_checks.push_back({});
    CHECK_FALSE(verify(twice).ok());
    Brep dangling = b;
    dangling.region_shells.items()[0] = ShellId(7);
    CHECK_FALSE(verify(dangling).ok());
    Brep missing_face = b;
    missing_face.shell_uses.items()[0].face = FaceId(99);
    CHECK_FALSE(verify(missing_face).ok());
}

TEST_CASE("verify: tables of the wrong size are reported, not crashed on", "[verify]") {
    Brep b = good_cube();
    b.mesh_face_face.resize(3);
    CHECK_FALSE(verify(b).ok());
    CHECK(verify(Brep{}).ok());  // the empty BRep of an empty mesh is valid
}

TEST_CASE("verify in two halves (SplitVerifier) reports what verify() does", "[verify]") {
    auto split = [](const Brep& b) {
        SplitVerifier v;
        v.complex(b);
        return v.finish(b);
    };
    const Brep good = good_cube();
    CHECK(split(good).ok());
    // a problem in each half: an MF's TF wrong (first half), a shell using a TF that does not exist
    // (second half); both halves report, first half first, as verify() does
    Brep both = good;
    both.shell_uses.items()[0].face = FaceId(99);
    CHECK_FALSE(split(both).ok());
    CHECK(split(both).problems == verify(both).problems);
    both.edge_chain.items()[1] = both.edge_chain.items()[0];
    const VerifyReport r = split(both);
    CHECK(r.problems == verify(both).problems);
    CHECK(mentions(r, "TE"));
    // a region table of the wrong size stops the second half in both
    Brep sizes = good;
    sizes.region_volume.push_back(2.0);
    CHECK(mentions(split(sizes), "region_volume"));
    CHECK(split(sizes).problems == verify(sizes).problems);
}
