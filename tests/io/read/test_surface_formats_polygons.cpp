// OBJ, OFF and PLY readers on real files (counts from SOURCES.md) and on tiny files written here;
// the same mesh in every surface format reads to the same SurfaceMesh.
#include <catch2/catch.hpp>

#include <set>
#include <sstream>

#include "meshbrep/extract.hpp"
#include "surface_test_util.hpp"

using namespace meshbrep;
using Catch::Matchers::Contains;

TEST_CASE("OBJ: real files give the counts of SOURCES.md", "[obj]") {
    auto spot = test::read_surface(test::data_path("surface/spot.obj"));  // faces written as f v/vt
    CHECK(spot.mesh.num_vertices() == 2930);
    CHECK(spot.mesh.num_triangles() == 5856);
    auto cow = test::read_surface(test::data_path("surface/cow.obj"));
    CHECK(cow.mesh.num_vertices() == 2903);
    CHECK(cow.mesh.num_triangles() == 5804);
    // suzanne: 507 V, 468 quads + 32 triangles; two vertex pairs of the file share coordinates
    // (15/114 and 16/115, 1-based), which welding joins.
    auto in = meshbrep::read_mesh(test::data_path("surface/suzanne.obj"));
    CHECK(in.report.elements.at("vertex") == 507);
    CHECK(in.report.elements.at("quad") == 468);
    CHECK(in.report.elements.at("triangle") == 32);
    auto s = surface_from_soup(test::soup_of(in));
    CHECK(s.report.welded_points == 2);
    CHECK(s.mesh.num_vertices() == 505);
    CHECK(s.report.triangles + s.report.duplicate_merged + s.report.degenerate_dropped == 2 * 468 + 32);
    CHECK(s.report.nonsimple_polygons == 0);
}

TEST_CASE("OFF: real files (plain, quads, gzip) give the counts of SOURCES.md", "[off]") {
    auto fandisk = test::read_surface(test::data_path("surface/fandisk.off"));
    CHECK(fandisk.mesh.num_vertices() == 6475);
    CHECK(fandisk.mesh.num_triangles() == 12946);
    auto anchor = test::read_surface(test::data_path("surface/anchor.off"));
    CHECK(anchor.mesh.num_vertices() == 519);
    CHECK(anchor.mesh.num_triangles() == 1050);
    auto gz = test::read_surface(test::data_path("surface/anchor.off.gz"));
    CHECK(gz.mesh.points == anchor.mesh.points);
    CHECK(gz.mesh.triangles == anchor.mesh.triangles);
    auto torus = test::read_surface(test::data_path("surface/3torus.off"));  // 19 V, 23 non-planar quads
    CHECK(torus.mesh.num_vertices() == 19);
    CHECK(torus.mesh.num_triangles() == 46);
}

TEST_CASE("PLY: ascii and binary LE files with extra properties give the counts of SOURCES.md", "[ply]") {
    auto nm = meshbrep::read_mesh(test::data_path("surface/nonmanifold.ply"));
    CHECK(nm.report.format == "ply-ascii");
    auto n = surface_from_soup(test::soup_of(nm));
    CHECK(n.mesh.num_vertices() == 11);
    CHECK(n.mesh.num_triangles() == 5);
    auto kl = meshbrep::read_mesh(test::data_path("surface/kleine.ply"));
    CHECK(kl.report.format == "ply-binary-le");
    auto k = surface_from_soup(test::soup_of(kl));
    CHECK(k.mesh.num_vertices() == 255);
    CHECK(k.mesh.num_triangles() == 520);
    auto m = test::read_surface(test::data_path("surface/moebius.ply"));
    CHECK(m.mesh.num_vertices() == 80);
    CHECK(m.mesh.num_triangles() == 80);
}

TEST_CASE("OBJ: v/vt/vn corners, negative indices, polygons, groups as named tags", "[obj]") {
    // A unit cube's bottom (quad, group "bottom") and one side as two triangles (group "side",
    // material "red"), referenced with relative indices and v/vt/vn syntax.
    std::string text =
        "# comment\r\nmtllib x.mtl\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\nvt 0 0\r\nvn 0 0 1\r\n"
        "g bottom\r\nf 4/1/1 3/1/1 2/1/1 1/1/1\r\n"
        "v 0 0 1\r\nv 1 0 1\r\ng side\r\nusemtl red\r\ns off\r\nf -6//1 -5//1 -1//1\r\nf -6/1 -1/1 -2/1\r\n";
    auto in = meshbrep::read_mesh(test::temp_file("groups.obj", text));
    const auto& soup = test::soup_of(in);
    REQUIRE(soup.polygons.size() == 3);
    CHECK(soup.polygons.row_size(PolygonId(0)) == 4);
    CHECK(soup.polygons[PolygonId(1)][0] == MeshVertexId(0));
    CHECK(soup.polygons[PolygonId(1)][2] == MeshVertexId(5));
    CHECK(soup.polygons[PolygonId(2)][2] == MeshVertexId(4));
    REQUIRE(soup.polygon_tag.size() == 3);
    Tag bottom = soup.polygon_tag[PolygonId(0)], side = soup.polygon_tag[PolygonId(1)];
    CHECK(bottom != side);
    CHECK(soup.polygon_tag[PolygonId(2)] == side);
    CHECK(soup.tag_names.at(bottom) == "bottom");
    CHECK(soup.tag_names.at(side) == "side/red");
    auto r = surface_from_soup(soup);
    CHECK(r.mesh.num_triangles() == 4);
    CHECK(r.mesh.num_vertices() == 6);
}

TEST_CASE("OFF: COFF header, comments, blank lines, counts on the header line, face colours", "[off]") {
    std::string text = "# made by hand\n\nCOFF 4 2 0\n# vertices with rgba\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n\n"
                       "1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n4 0 1 2 3 1.0 0.0 0.0\n3 0 2 1\n";
    auto in = meshbrep::read_mesh(test::temp_file("colours.off", text));
    const auto& soup = test::soup_of(in);
    CHECK(soup.points.size() == 4);
    REQUIRE(soup.polygons.size() == 2);
    CHECK(soup.polygons.row_size(PolygonId(0)) == 4);
    CHECK(soup.points[MeshVertexId(2)] == Point{1, 1, 0});
    auto nin = meshbrep::read_mesh(test::temp_file("normals.off", "NOFF\n3 1\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n"));
    CHECK(test::soup_of(nin).polygons.size() == 1);
}

TEST_CASE("PLY: double coordinates, int16 indices, skipped lists, face tag, big endian", "[ply]") {
    // Two triangles of the unit square with face tags 3 and 5; a vertex list property and an
    // extra element are skipped. Written big endian.
    std::string s = "ply\r\nformat binary_big_endian 1.0\r\ncomment hi\r\nelement vertex 4\r\nproperty double x\r\n"
                    "property list uchar float junk\r\nproperty double y\r\nproperty double z\r\n"
                    "element face 2\r\nproperty list uint short vertex_index\r\nproperty int region\r\n"
                    "element edge 1\r\nproperty int a\r\nproperty list uchar int b\r\nend_header\n";
    const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const auto& p : xy) {
        test::put_be(s, p[0]);
        s.push_back(2);
        test::put_be(s, 7.0f);
        test::put_be(s, 8.0f);
        test::put_be(s, p[1]);
        test::put_be(s, 0.0);
    }
    for (auto [a, b, c, tag] : {std::array{0, 1, 2, 3}, std::array{0, 2, 3, 5}}) {
        test::put_be(s, std::uint32_t(3));
        for (int v : {a, b, c}) test::put_be(s, std::int16_t(v));
        test::put_be(s, std::int32_t(tag));
    }
    test::put_be(s, std::int32_t(1));
    s.push_back(1);
    test::put_be(s, std::int32_t(2));
    auto in = meshbrep::read_mesh(test::temp_file("be.ply", s));
    CHECK(in.report.format == "ply-binary-be");
    const auto& soup = test::soup_of(in);
    REQUIRE(soup.points.size() == 4);
    CHECK(soup.points[MeshVertexId(2)] == Point{1, 1, 0});
    REQUIRE(soup.polygon_tag.size() == 2);
    CHECK(soup.polygon_tag[PolygonId(0)] == 3);
    CHECK(soup.polygon_tag[PolygonId(1)] == 5);
    auto r = surface_from_soup(soup);
    CHECK(r.mesh.num_triangles() == 2);
    CHECK(r.mesh.surface_tag[MeshFaceId(1)] == 5);
}

namespace {

// The same small closed mesh, an octahedron (6 vertices, 8 triangles), in every surface format.
// Vertices are numbered in the order triangles first use them, so welding STL corners gives
// the same numbering as the indexed formats.
//          4 (top)
//    3 ---/--- 2        equator 0..3 at radius 1 (0.5 on one axis to break symmetry), poles 4, 5
//   /    /    /
//  0 ------- 1
//          5 (bottom)
struct Octahedron {
    std::vector<Point> v = {{1, 0, 0}, {0, 1, 0}, {0, 0, 2.25}, {-0.5, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    std::vector<std::array<int, 3>> f = {{0, 1, 2}, {1, 3, 2}, {3, 4, 2}, {4, 0, 2},
                                         {1, 0, 5}, {3, 1, 5}, {4, 3, 5}, {0, 4, 5}};
};

std::string num(double x) {
    std::ostringstream o;
    o.precision(17);
    o << x;
    return o.str();
}

std::string as_stl_ascii(const Octahedron& m) {
    std::string s = "solid octa\n";
    for (auto t : m.f) {
        s += "facet normal 0 0 0\nouter loop\n";
        for (int i : t) s += "vertex " + num(m.v[i][0]) + " " + num(m.v[i][1]) + " " + num(m.v[i][2]) + "\n";
        s += "endloop\nendfacet\n";
    }
    return s + "endsolid octa\n";
}

std::string as_stl_binary(const Octahedron& m) {
    std::string s(80, ' ');
    test::put(s, std::uint32_t(m.f.size()));
    for (auto t : m.f) {
        for (int k = 0; k < 3; ++k) test::put(s, 0.0f);
        for (int i : t)
            for (double x : m.v[i]) test::put(s, float(x));
        test::put(s, std::uint16_t(0));
    }
    return s;
}

std::string as_obj(const Octahedron& m) {
    std::string s;
    for (auto p : m.v) s += "v " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
    for (auto t : m.f) s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
    return s;
}

std::string as_off(const Octahedron& m) {
    std::string s = "OFF\n" + std::to_string(m.v.size()) + " " + std::to_string(m.f.size()) + " 12\n";
    for (auto p : m.v) s += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
    for (auto t : m.f) s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
    return s;
}

std::string as_ply(const Octahedron& m, const std::string& format) {
    std::string s = "ply\nformat " + format + " 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
                    "property float z\nproperty uchar red\nelement face 8\nproperty list uchar int vertex_indices\nend_header\n";
    bool be = format == "binary_big_endian";
    for (auto p : m.v) {
        if (format == "ascii") {
            s += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + " 255\n";
            continue;
        }
        for (double x : p) be ? test::put_be(s, float(x)) : test::put(s, float(x));
        s.push_back(char(255));
    }
    for (auto t : m.f) {
        if (format == "ascii") {
            s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
            continue;
        }
        s.push_back(3);
        for (int i : t) be ? test::put_be(s, std::int32_t(i)) : test::put(s, std::int32_t(i));
    }
    return s;
}

}  // namespace

TEST_CASE("the same mesh in STL ascii/binary, OBJ, OFF and PLY ascii/LE/BE reads identically", "[formats]") {
    Octahedron m;
    std::vector<std::pair<std::string, std::string>> files = {
        {"octa_ascii.stl", as_stl_ascii(m)},  {"octa_binary.stl", as_stl_binary(m)},
        {"octa.obj", as_obj(m)},              {"octa.off", as_off(m)},
        {"octa_ascii.ply", as_ply(m, "ascii")}, {"octa_le.ply", as_ply(m, "binary_little_endian")},
        {"octa_be.ply", as_ply(m, "binary_big_endian")}};
    const std::vector<std::string> formats = {"stl-ascii", "stl-binary", "obj", "off", "ply-ascii", "ply-binary-le",
                                              "ply-binary-be"};
    for (std::size_t i = 0; i < files.size(); ++i) {
        INFO(files[i].first);
        auto in = meshbrep::read_mesh(test::temp_file(files[i].first, files[i].second));
        CHECK(in.report.format == formats[i]);
        auto r = surface_from_soup(test::soup_of(in));
        REQUIRE(r.mesh.num_vertices() == 6);
        REQUIRE(r.mesh.num_triangles() == 8);
        for (std::uint32_t v = 0; v < 6; ++v) CHECK(r.mesh.points[MeshVertexId(v)] == m.v[v]);
        for (std::uint32_t f = 0; f < 8; ++f)
            for (int k = 0; k < 3; ++k) CHECK(r.mesh.triangles[MeshFaceId(f)][k] == MeshVertexId(m.f[f][k]));
        CHECK_FALSE(r.mesh.has_surface_tags());
    }
}

TEST_CASE("format by content when the extension says nothing; --format overrides", "[formats]") {
    Octahedron m;
    CHECK(meshbrep::read_mesh(test::temp_file("octa_stl_bin.dat", as_stl_binary(m))).report.format == "stl-binary");
    CHECK(meshbrep::read_mesh(test::temp_file("octa_stl.dat", as_stl_ascii(m))).report.format == "stl-ascii");
    CHECK(meshbrep::read_mesh(test::temp_file("octa_off.dat", as_off(m))).report.format == "off");
    CHECK(meshbrep::read_mesh(test::temp_file("octa_ply.dat", as_ply(m, "ascii"))).report.format == "ply-ascii");
    CHECK(meshbrep::read_mesh(test::temp_file("octa_obj.dat", as_obj(m))).report.format == "obj");
    auto forced = test::temp_file("octa_off.stl", as_off(m));
    CHECK(test::read_surface(forced, "off").mesh.num_triangles() == 8);
}

TEST_CASE("a surface-only MSH (facets, no cells) takes the surface path with tags and names", "[formats][msh]") {
    //  4---3
    //  | / |   two triangles of the unit square: physical surfaces 7 "top" and 9 "side"
    //  1---2
    std::string text = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n2 7 \"top\"\n2 9 \"side\"\n"
                       "$EndPhysicalNames\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n"
                       "$Elements\n2\n1 2 2 7 1 1 2 3\n2 2 2 9 2 1 3 4\n$EndElements\n";
    auto path = test::temp_file("surface_only.msh", text);
    if (test::read_error(path).find("pending") != std::string::npos) {
        WARN("read_msh is not on this branch yet; the conversion is tested where it is");
        return;
    }
    auto in = meshbrep::read_mesh(path);
    REQUIRE_FALSE(in.is_volume());
    const auto& soup = test::soup_of(in);
    REQUIRE(soup.polygons.size() == 2);
    REQUIRE(soup.polygon_tag.size() == 2);
    CHECK(soup.polygon_tag[PolygonId(0)] == 7);
    CHECK(soup.polygon_tag[PolygonId(1)] == 9);
    CHECK(soup.tag_names.at(7) == "top");
    CHECK(soup.tag_names.at(9) == "side");
    auto r = surface_from_soup(soup);
    CHECK(r.mesh.num_vertices() == 4);
    CHECK(r.mesh.num_triangles() == 2);
    CHECK(r.mesh.surface_tag[MeshFaceId(1)] == 9);
}

// The unit cube as a VTK POLYDATA: four sides as POLYGONS (quads), two as TRIANGLE_STRIPS of 4
// points (2 triangles each), and a LINES cell first, which is skipped but still counts in the
// CELL_DATA order: the integer array gives the six sides the tags 1..6. Outward orientation
// throughout (the strips' second triangle reversed, as VTK does), so the cube bounds one region
// of volume 1.
TEST_CASE("VTK POLYDATA: polygons and strips, tags from CELL_DATA, classic and 5.1 layouts", "[vtk]") {
    const std::string head = "# vtk DataFile Version V\ncube\nASCII\nDATASET POLYDATA\nPOINTS 8 float\n"
                             "0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1 1 0 1 1 1 1 0 1 1\n";
    const std::string tail = "CELL_DATA 7\nSCALARS tag int 1\nLOOKUP_TABLE default\n0 1 2 3 4 5 6\n";
    const std::string classic = "LINES 1 3\n2 0 6\nPOLYGONS 4 20\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n"
                                "TRIANGLE_STRIPS 2 10\n4 1 2 5 6\n4 3 0 7 4\n";
    const std::string v51 = "LINES 2 2\nOFFSETS vtktypeint64\n0 2\nCONNECTIVITY vtktypeint64\n0 6\n"
                            "POLYGONS 5 16\nOFFSETS vtktypeint64\n0 4 8 12 16\nCONNECTIVITY vtktypeint64\n"
                            "0 3 2 1 4 5 6 7 0 1 5 4 2 3 7 6\n"
                            "TRIANGLE_STRIPS 3 8\nOFFSETS vtktypeint64\n0 4 8\nCONNECTIVITY vtktypeint64\n1 2 5 6 3 0 7 4\n";
    for (const auto& [version, cells] : {std::pair<std::string, std::string>{"3.0", classic}, {"5.1", v51}}) {
        INFO("version " << version);
        std::string text = head;
        text.replace(text.find(" V\n"), 3, " " + version + "\n");
        const auto path = test::temp_file("cube_poly_" + version + ".vtk", text + cells + tail);
        MeshInput in = read_mesh(path);
        REQUIRE_FALSE(in.is_volume());
        CHECK(in.report.elements.at("polygon") == 4);
        CHECK(in.report.elements.at("strip triangle") == 4);
        CHECK(in.report.elements.at("line (skipped)") == 1);
        const auto& soup = test::soup_of(in);
        CHECK(soup.polygon_tag.size() == 8);
        const auto r = extract_soup(soup);
        REQUIRE(r.verify.ok());
        CHECK(r.brep.num_faces() == 6);
        REQUIRE(r.brep.num_regions() == 1);
        CHECK(r.brep.region_volume[RegionId(0)] == Approx(1.0));
        std::set<Tag> tags(r.brep.face_surface_tag.begin(), r.brep.face_surface_tag.end());
        CHECK(tags == std::set<Tag>{1, 2, 3, 4, 5, 6});
    }
}

TEST_CASE("VTK POLYDATA: a point index out of range names the file and the section's line", "[vtk][bad]") {
    const auto path = test::temp_file("poly_bad.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
                                                      "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 7\n");
    CHECK_THROWS_WITH(read_mesh(path), Contains("poly_bad.vtk:7") && Contains("point index 7 out of range [0, 3)"));
}
