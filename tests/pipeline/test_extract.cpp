// The extract pipeline and the BRep JSON: stages timed, notes, JSON fields as DESIGN.md lists them.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <sstream>

#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/json.hpp"
#include "test_support.hpp"

using namespace meshbrep;

TEST_CASE("extract: every stage is timed, in order", "[extract]") {
    auto r = extract_surface(test::cube());
    std::vector<std::string> names;
    for (const auto& t : r.timings) names.push_back(t.stage);
    CHECK(names == std::vector<std::string>{"adjacency", "orient", "faces", "edges", "loops", "regions", "verify", "balance"});
}

TEST_CASE("extract: flipped triangles and non-orientable pieces are noted", "[extract]") {
    SurfaceMesh m = test::cube();
    std::swap(m.triangles[MeshFaceId(4)][1], m.triangles[MeshFaceId(4)][2]);
    auto r = extract_surface(m);
    REQUIRE(r.notes.size() == 2);  // and the balance line
    CHECK(r.notes[0].find("1 of 12 triangles reversed") != std::string::npos);
    CHECK(r.notes[1] == "balance: 12 input triangles = 12 on TFs");
    auto mo = extract_surface(test::moebius(24, 1));
    bool noted = false;
    for (const auto& n : mo.notes) noted = noted || n.find("not orientable") != std::string::npos;
    CHECK(noted);
}

TEST_CASE("extract: volume-path input (sides known) is never reoriented", "[extract]") {
    SurfaceMesh m = test::cube();
    std::swap(m.triangles[MeshFaceId(4)][1], m.triangles[MeshFaceId(4)][2]);
    for (std::uint32_t f = 0; f < 12; ++f) m.triangle_regions.push_back({RegionId(), RegionId(0)});
    auto r = extract_surface(m);
    CHECK(r.brep.mesh.triangles == m.triangles);
    CHECK_FALSE(r.brep.orientable);
    CHECK(r.verify.ok());
}

TEST_CASE("extract: bad options and bad meshes are errors", "[extract]") {
    CHECK_THROWS_AS(extract_surface(test::cube(), test::options(-1)), InvalidInput);
    CHECK_THROWS_AS(extract_surface(test::cube(), test::options(30, 181)), InvalidInput);
    SurfaceMesh m = test::cube();
    m.points[MeshVertexId(2)][1] = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(extract_surface(m), InvalidInput);
    SurfaceMesh d = test::cube();
    d.triangles[MeshFaceId(0)][1] = d.triangles[MeshFaceId(0)][0];
    CHECK_THROWS_AS(extract_surface(d), InvalidInput);
    auto empty = extract_surface(SurfaceMesh{});
    CHECK(empty.verify.ok());
    CHECK(summary(empty.brep) == Summary{});
}

TEST_CASE("extract: the run is deterministic", "[extract]") {
    auto s = test::scramble(test::twisted_ring(24), 7);
    auto a = extract_surface(s.mesh);
    auto b = extract_surface(s.mesh);
    std::ostringstream ja, jb;
    write_brep_json(ja, a.brep);
    write_brep_json(jb, b.brep);
    CHECK(ja.str() == jb.str());
}

TEST_CASE("json: the BRep JSON has every field DESIGN.md lists, ids as positions", "[extract][json]") {
    const SurfaceMesh m = test::cylinder(24, 1);  // coordinates are cosines: 17 significant digits
    auto r = extract_surface(m);
    REQUIRE(r.verify.ok());
    std::ostringstream out;
    write_brep_json(out, r.brep, {.crease_deg = 30, .corner_deg = 45, .notes = {"a \"quoted\" note"}});
    const auto j = nlohmann::json::parse(out.str());
    CHECK(j["schema_version"] == 1);
    CHECK(j["options"]["crease_deg"] == 30.0);
    CHECK(j["options"]["corner_deg"] == 45.0);
    CHECK(j["summary"] == nlohmann::json{{"tv", 2}, {"te", 2}, {"tl", 4}, {"tf", 3}, {"ts", 1}, {"tr", 1}});
    CHECK(j["notes"][0] == "a \"quoted\" note");
    CHECK(j["mesh"]["vertices"].size() == m.num_vertices());
    for (std::uint32_t v = 0; v < m.num_vertices(); ++v)
        for (int c = 0; c < 3; ++c) REQUIRE(j["mesh"]["vertices"][v][c].get<double>() == m.points[MeshVertexId(v)][c]);
    CHECK(j["mesh"]["triangles"].size() == m.num_triangles());
    CHECK(j["mesh"]["triangle_face"].size() == m.num_triangles());
    REQUIRE(j["edges"].size() == 2);
    for (const auto& e : j["edges"]) {
        CHECK(e["closed"] == true);
        CHECK(e["vertices"][0] == e["vertices"][1]);
        CHECK(e["mesh_vertices"].front() == e["mesh_vertices"].back());
        CHECK(j["vertices"][e["vertices"][0].get<int>()]["mesh_vertex"] == e["mesh_vertices"].front());
    }
    REQUIRE(j["loops"].size() == 4);
    for (const auto& l : j["loops"]) {
        CHECK(l["uses"].size() == 1);
        CHECK((l["uses"][0]["orientation"] == "same" || l["uses"][0]["orientation"] == "reversed"));
    }
    REQUIRE(j["faces"].size() == 3);
    for (const auto& f : j["faces"]) {  // built outward: the cylinder's region is behind every TF
        CHECK(f["front_region"].is_null());
        CHECK(f["back_region"] == 0);
        CHECK(f["surface_tag"].is_null());
    }
    REQUIRE(j["shells"].size() == 1);
    CHECK(j["shells"][0]["region"] == 0);
    CHECK(j["shells"][0]["uses"].size() == 3);
    REQUIRE(j["regions"].size() == 1);
    CHECK(j["regions"][0]["tag"].is_null());
    CHECK(j["regions"][0]["shells"] == nlohmann::json::array({0}));
}

TEST_CASE("json: writing to an impossible path is an IoError", "[json]") {
    CHECK_THROWS_AS(write_brep_json("/nonexistent-dir/x.json", Brep{}), IoError);
}
