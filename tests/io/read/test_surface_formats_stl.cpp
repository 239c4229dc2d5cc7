// STL reader: binary vs ASCII by the size rule, solids as tags, valid oddities, and bad input.
#include <catch2/catch.hpp>

#include "surface_test_util.hpp"

using namespace meshbrep;
using Catch::Matchers::Contains;

namespace {

// One binary STL: HEADER (padded to 80 bytes), COUNT as declared, and the triangles given.
std::string binary_stl(const std::string& header, std::uint32_t count, const std::vector<std::array<float, 9>>& tris) {
    std::string s = header;
    s.resize(80, ' ');
    test::put(s, count);
    for (const auto& t : tris) {
        for (int k = 0; k < 3; ++k) test::put(s, 0.0f);
        for (float f : t) test::put(s, f);
        test::put(s, std::uint16_t(0));
    }
    return s;
}

const std::vector<std::array<float, 9>> kTwoTris = {{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}};

std::string facet(const char* v0, const char* v1, const char* v2, const char* eol = "\n") {
    return std::string(" facet normal 0 0 1") + eol + "  outer loop" + eol + "   vertex " + v0 + eol + "   vertex " +
           v1 + eol + "   vertex " + v2 + eol + "  endloop" + eol + " endfacet" + eol;
}

}  // namespace

TEST_CASE("STL: real ASCII and binary files give the counts of SOURCES.md", "[stl]") {
    auto hinge = meshbrep::read_mesh(test::data_path("surface/hinge.stl"));
    CHECK(hinge.report.format == "stl-ascii");
    auto h = surface_from_soup(test::soup_of(hinge));
    CHECK(h.mesh.num_vertices() == 598);
    CHECK(h.mesh.num_triangles() == 1212);
    auto t13 = test::read_surface(test::data_path("surface/t13_data.stl"));
    CHECK(t13.mesh.num_vertices() == 788);
    CHECK(t13.mesh.num_triangles() == 1580);
    auto abc = meshbrep::read_mesh(test::data_path("surface/abc5.stl"));
    CHECK(abc.report.format == "stl-binary");
    CHECK(abc.report.elements.at("triangle") == 5080);
    auto a = surface_from_soup(test::soup_of(abc));
    CHECK(a.mesh.num_vertices() == 2560);
    CHECK(a.mesh.num_triangles() == 5080);
    CHECK(a.report.input_points == 3 * 5080);
    CHECK(a.report.welded_points == 3 * 5080 - 2560);
}

TEST_CASE("STL: a binary file whose header starts with 'solid' reads as binary", "[stl]") {
    auto path = test::temp_file("solid_header.stl", binary_stl("solid looks like ascii", 2, kTwoTris));
    auto in = meshbrep::read_mesh(path);
    CHECK(in.report.format == "stl-binary");
    auto r = surface_from_soup(test::soup_of(in));
    CHECK(r.mesh.num_vertices() == 4);
    CHECK(r.mesh.num_triangles() == 2);
}

TEST_CASE("STL: several ASCII solids become tags named after them; CRLF; 200 kB name", "[stl]") {
    std::string big(200000, 'n');
    std::string text = "solid first part\r\n" + facet("0 0 0", "1 0 0", "1 1 0", "\r\n") + "endsolid first part\r\n" +
                       "solid " + big + "\r\n" + facet("0 0 0", "1 1 0", "0 1 0", "\r\n") +
                       facet("0 0 0", "1 0 0", "0 0 1", "\r\n") + "endsolid " + big + "\r\n";
    auto in = meshbrep::read_mesh(test::temp_file("two_solids.stl", text));
    CHECK(in.report.format == "stl-ascii");
    const auto& soup = test::soup_of(in);
    REQUIRE(soup.polygon_tag.size() == 3);
    CHECK(soup.polygon_tag[PolygonId(0)] == 0);
    CHECK(soup.polygon_tag[PolygonId(1)] == 1);
    CHECK(soup.polygon_tag[PolygonId(2)] == 1);
    CHECK(soup.tag_names.at(0) == "first part");
    CHECK(soup.tag_names.at(1) == big);
    auto r = surface_from_soup(soup);
    CHECK(r.mesh.num_vertices() == 5);
    CHECK(r.mesh.surface_tag[MeshFaceId(2)] == 1);
}

TEST_CASE("STL: one solid gives no tags; keywords in upper case and missing endsolid are accepted", "[stl]") {
    std::string text = "SOLID x\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1 0\nENDLOOP\nENDFACET\n";
    auto in = meshbrep::read_mesh(test::temp_file("upper.stl", text));
    CHECK(test::soup_of(in).polygon_tag.empty());
    CHECK(test::soup_of(in).polygons.size() == 1);
}

TEST_CASE("STL: bad input fails with the file, the line and the defect", "[stl][bad]") {
    auto err = [](const std::string& name, const std::string& bytes) {
        auto path = test::temp_file(name, bytes);
        auto e = test::read_error(path);
        CHECK_THAT(e, Contains(path));
        return e;
    };
    CHECK_THAT(err("empty.stl", ""), Contains("empty file"));
    CHECK_THAT(err("short.stl", "garbage"), Contains("too short"));
    // truncated binary: declares 2 triangles, holds 1
    CHECK_THAT(err("trunc.stl", binary_stl("x", 2, {kTwoTris[0]})), Contains("declares 2 triangles"));
    // count whose 50n wraps 32 bits: 50 * 85899346 = 4294967300 = 2^32 + 4
    CHECK_THAT(err("wrap.stl", binary_stl("x", 85899346, {}) + std::string(4, '\0')),
               Contains("declares 85899346 triangles"));
    CHECK_THAT(err("nan_bin.stl", binary_stl("x", 1, {{0, 0, 0, NAN, 0, 0, 0, 1, 0}})), Contains("non-finite"));
    std::string head = "solid s\n";
    CHECK_THAT(err("nan.stl", head + facet("0 0 0", "nan 0 0", "0 1 0")), Contains(":5:") && Contains("non-finite"));
    CHECK_THAT(err("inf.stl", head + facet("0 0 0", "1 0 0", "0 inf 0")), Contains(":6:") && Contains("non-finite"));
    CHECK_THAT(err("big.stl", head + facet("1e400 0 0", "1 0 0", "0 1 0")), Contains(":4:") && Contains("out of range"));
    CHECK_THAT(err("word.stl", head + facet("0 0 0", "1 zero 0", "0 1 0")), Contains(":5:") && Contains("'zero'"));
    CHECK_THAT(err("cut.stl", head + " facet normal 0 0 1\n  outer loop\n   vertex 0 0"),
               Contains("unexpected end of file"));
    CHECK_THAT(err("two.stl", head + " facet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n endloop\n endfacet\n"),
               Contains(":2:") && Contains("2 vertices"));
    CHECK_THAT(err("nofacet.stl", "solid s\nendsolid s\n"), Contains("without any facet"));
    CHECK_THAT(err("junk.stl", head + "hello\n"), Contains(":2:") && Contains("'hello'"));
}
