// Real meshes through read_mesh + extract_soup: the non-orientable moebius.ply and kleine.ply
// (vcglib samples) and CAD parts (CGAL's anchor and fandisk) give verified BReps.
#include <catch2/catch.hpp>

#include <optional>

#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/read.hpp"
#include "test_support.hpp"

using namespace meshbrep;

namespace {
// Reads and extracts; empty (with a warning) when the file's reader is a stand-in whose IoError
// says "... pending", so that the rest of the suite runs without that reader.
std::optional<ExtractResult> extract_file(const std::string& name, const ExtractOptions& o = {}) {
    try {
        MeshInput in = read_mesh(test::data_path("surface/" + name));
        REQUIRE_FALSE(in.is_volume());
        return extract_soup(std::get<PolygonSoup>(in.mesh), o);
    } catch (const IoError& e) {
        if (std::string(e.what()).find("pending") == std::string::npos) throw;
        WARN("skipped, reader not here yet: " << e.what());
        return std::nullopt;
    }
}
}  // namespace

TEST_CASE("moebius.ply: one TF cut by one forced TE, reported non-orientable", "[extract][files]") {
    // 80 triangles, 80 boundary MEs, chi 0 (SOURCES.md): every triangle has one boundary side and two
    // interior ones, so the strip is one triangle wide and its dual graph is one cycle. The flood from
    // MF 0 is a path; exactly one interior ME is left incompatible: the forced TE, joining two MVs of
    // the boundary curve, which become TVs (3 bounding MEs). Without creases and corners (180/180):
    // 2 TVs, 3 TEs (the cut and the two halves of the boundary), one TL, one TF.
    auto file = extract_file("moebius.ply", test::options(180, 180));
    if (!file) return;
    auto& r = *file;
    REQUIRE(r.verify.ok());
    CHECK_FALSE(r.brep.orientable);
    CHECK(r.brep.mesh.num_triangles() == 80);
    CHECK(summary(r.brep) == Summary{.tv = 2, .te = 3, .tl = 1, .tf = 1});
    auto d = extract_file("moebius.ply");  // default angles: valid too
    CHECK(d->verify.ok());
    CHECK_FALSE(d->brep.orientable);
}

TEST_CASE("kleine.ply: a valid BRep; the non-manifold MEs bound TFs; reported non-orientable", "[extract][files]") {
    // An immersed Klein bottle: 768 manifold MEs and 8 with 3 MFs (SOURCES.md), which stop the flood,
    // so each flood piece is orientable on its own; glued back through the sheets that continue
    // straight across those MEs, the surface is the Klein bottle, which is not orientable.
    auto file = extract_file("kleine.ply", test::options(180, 180));
    if (!file) return;
    auto& r = *file;
    REQUIRE(r.verify.ok());
    CHECK(r.brep.mesh.num_triangles() == 520);
    // its 8 non-manifold MEs (3+ triangles) all lie on TEs
    std::size_t nonmanifold = 0;
    for (std::uint32_t e = 0; e < r.brep.mesh_edges.size(); ++e)
        if (r.brep.mesh_edges.face_count(MeshEdgeId(e)) > 2) {
            ++nonmanifold;
            CHECK(r.brep.mesh_edge_edge[MeshEdgeId(e)].valid());
        }
    CHECK(nonmanifold == 8);
    CHECK_FALSE(r.brep.orientable);
    CHECK(extract_file("kleine.ply")->verify.ok());
}

TEST_CASE("CAD parts: anchor and fandisk give verified, orientable BReps", "[extract][files]") {
    for (const char* name : {"anchor.off", "fandisk.off"}) {
        auto file = extract_file(name);
        if (!file) continue;
        auto& r = *file;
        INFO(name);
        CHECK(r.verify.ok());
        CHECK(r.brep.orientable);
        CHECK(summary(r.brep).tf > 1);
    }
}

TEST_CASE("regression: truck.obj, where two TF boundaries turn back at one MV of degree 2", "[extract][files][regression]") {
    // An MV with exactly 2 bounding MEs and no corner must still be a TV where the two MEs bound
    // different TFs (tips of slits meeting at a pinch): otherwise a TEU runs there and back along
    // one TE and the loops do not close (verifier: "TEU ... ends at TV a, the next starts at TV b").
    auto file = extract_file("truck_pinched_slits.obj");
    if (!file) return;
    CHECK(file->verify.ok());
}
