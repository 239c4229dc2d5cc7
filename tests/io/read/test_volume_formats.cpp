// Volume-mesh readers on real files (counts from tests/data/volume/SOURCES.md) and cross-format
// identity: the same mesh written in several formats must read to the same tables.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>
#include <sstream>
#include <string>

#include "io/read/readers.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/read.hpp"

using namespace meshbrep;

namespace {

const std::string kDir = std::string(MESHBREP_TEST_DATA) + "/volume/";

VolumeMesh read_volume(const std::string& name, ReadReport* report = nullptr, const ReadOptions& opt = {}) {
    MeshInput in = read_mesh(kDir + name, opt);
    REQUIRE(in.is_volume());
    if (report) *report = in.report;
    return std::get<VolumeMesh>(std::move(in.mesh));
}

std::map<Tag, std::size_t> cells_per_tag(const VolumeMesh& m) {
    std::map<Tag, std::size_t> out;
    for (Tag t : m.cell_tag) ++out[t];
    return out;
}
std::map<Tag, std::size_t> facets_per_tag(const VolumeMesh& m) {
    std::map<Tag, std::size_t> out;
    for (Tag t : m.facet_tag) ++out[t];
    return out;
}
std::map<CellType, std::size_t> cells_per_type(const VolumeMesh& m) {
    std::map<CellType, std::size_t> out;
    for (CellType t : m.cell_type) ++out[t];
    return out;
}
std::size_t facets_with_corners(const VolumeMesh& m, std::size_t n) {
    std::size_t c = 0;
    for (std::uint32_t f = 0; f < m.facet_nodes.size(); ++f) c += m.facet_nodes.row_size(FacetId(f)) == n;
    return c;
}

// Points equal up to the last printed digit (ASCII writers print 16 significant digits, binary 17).
bool points_close(const VolumeMesh& a, const VolumeMesh& b, double rel = 1e-14) {
    if (a.points.size() != b.points.size()) return false;
    for (std::size_t i = 0; i < a.points.raw().size(); ++i)
        for (int k = 0; k < 3; ++k) {
            double x = a.points.raw()[i][k], y = b.points.raw()[i][k];
            if (std::abs(x - y) > rel * std::max({1.0, std::abs(x), std::abs(y)})) return false;
        }
    return true;
}

// Signed volume of the corner tet (0, a, b, c) of cell C: positive when the cell follows the
// Gmsh/VTK orientation (tet 0123; hex/pyramid 0,1,3,4; wedge 0,1,2,3).
double corner_volume(const VolumeMesh& m, std::uint32_t c) {
    auto n = m.cell_nodes[CellId(c)];
    int a = 1, bb = 2, cc = 3;
    if (m.cell_type[CellId(c)] == CellType::hex || m.cell_type[CellId(c)] == CellType::pyramid) bb = 3, cc = 4;
    const Point& p0 = m.points[n[0]];
    const Point& p1 = m.points[n[a]];
    const Point& p2 = m.points[n[bb]];
    const Point& p3 = m.points[n[cc]];
    double u[3], v[3], w[3];
    for (int k = 0; k < 3; ++k) u[k] = p1[k] - p0[k], v[k] = p2[k] - p0[k], w[k] = p3[k] - p0[k];
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}
std::size_t positive_cells(const VolumeMesh& m, CellType t) {
    std::size_t n = 0;
    for (std::uint32_t c = 0; c < m.num_cells(); ++c) n += m.cell_type[CellId(c)] == t && corner_volume(m, c) > 0;
    return n;
}

// Same points (to print precision), cells (types, nodes, tags).
void require_identical(const VolumeMesh& a, const VolumeMesh& b) {
    REQUIRE(a.points.size() == b.points.size());
    CHECK(points_close(a, b));
    CHECK(a.cell_type == b.cell_type);
    CHECK(a.cell_nodes == b.cell_nodes);
    CHECK(a.cell_tag == b.cell_tag);
}

}  // namespace

TEST_CASE("MSH 2.2 ascii: nested_cubes.msh", "[volume_formats][msh]") {
    ReadReport r;
    auto m = read_volume("nested_cubes.msh", &r);
    CHECK(r.format == "msh-2.2-ascii");
    CHECK(m.points.size() == 138);
    CHECK(m.num_cells() == 520);
    CHECK(cells_per_tag(m) == std::map<Tag, std::size_t>{{1, 350}, {2, 170}});
    CHECK(m.num_facets() == 240);
    CHECK(facets_per_tag(m).size() == 12);
}

TEST_CASE("MSH 2.2 ascii: indheat.msh with $PhysicalNames", "[volume_formats][msh]") {
    auto m = read_volume("indheat.msh");
    CHECK(m.points.size() == 6439);
    CHECK(cells_per_tag(m) == std::map<Tag, std::size_t>{{1000, 4468}, {1001, 3887}, {1002, 29884}});
    CHECK(m.num_facets() == 7102);
    CHECK(m.region_names.empty());  // the file has no $PhysicalNames (COIL/TUBE/AIR live in the .geo)
}

TEST_CASE("MSH 4.1 ascii: t5.msh physical tags from $Entities", "[volume_formats][msh]") {
    ReadReport r;
    auto m = read_volume("t5.msh", &r);
    CHECK(r.format == "msh-4.1-ascii");
    CHECK(m.points.size() == 2857);
    CHECK(cells_per_tag(m) ==
          std::map<Tag, std::size_t>{{10, 12839}, {1, 110}, {2, 110}, {3, 112}, {4, 112}, {5, 108}});
}

TEST_CASE("MSH 4.1 ascii: hex.msh without physical groups uses entity tags", "[volume_formats][msh]") {
    ReadReport r;
    auto m = read_volume("hex.msh", &r);
    CHECK(m.points.size() == 375);
    CHECK(cells_per_type(m) == std::map<CellType, std::size_t>{{CellType::hex, 192}});
    auto tags = cells_per_tag(m);
    REQUIRE(tags.size() == 3);
    for (auto [t, n] : tags) CHECK(n == 64);
    CHECK(facets_with_corners(m, 4) == 288);
    // lines and points are counted and reported, not silently dropped
    CHECK(r.elements.at("line2") == 144);
    CHECK(r.elements.at("point") == 24);
    CHECK(r.notes.size() >= 2);
}

TEST_CASE("MSH 4.1 ascii: pripyrtet.msh mixed cells", "[volume_formats][msh]") {
    auto m = read_volume("pripyrtet.msh");
    CHECK(m.points.size() == 133);
    CHECK(cells_per_type(m) ==
          std::map<CellType, std::size_t>{{CellType::tet, 12}, {CellType::wedge, 135}, {CellType::pyramid, 15}});
    CHECK(facets_with_corners(m, 3) == 114);
    CHECK(facets_with_corners(m, 4) == 36);
}

TEST_CASE("MSH 2.0 and 2.1 headers (Netgen, older Gmsh) read as 2.2", "[volume_formats][msh]") {
    // two_boxes_22a.msh with only its version changed: the 2.x layout is the same
    std::ifstream in(kDir + "two_boxes_22a.msh");
    std::stringstream text;
    text << in.rdbuf();
    const std::string original = text.str();
    const VolumeMesh a = read_volume("two_boxes_22a.msh");
    for (const char* version : {"2.0", "2.1"}) {
        INFO(version);
        std::string s = original;
        const auto at = s.find("2.2 0 8");
        REQUIRE(at != std::string::npos);
        s.replace(at, 3, version);
        MeshInput m = io::read_msh("old.msh", s, {});
        const auto& b = std::get<VolumeMesh>(m.mesh);
        CHECK(b.points == a.points);
        CHECK(b.cell_nodes == a.cell_nodes);
        CHECK(b.cell_tag == a.cell_tag);
        CHECK(b.region_names == a.region_names);
    }
}

TEST_CASE("MSH 2.2/4.1 ascii/binary of one mesh read identically", "[volume_formats][msh]") {
    ReadReport r;
    auto a = read_volume("two_boxes_22a.msh", &r);
    CHECK(r.format == "msh-2.2-ascii");
    CHECK(cells_per_tag(a).size() == 2);
    CHECK(facets_per_tag(a).size() == 1);
    CHECK(a.region_names.at(1) == "left");
    CHECK(a.surface_names.at(10) == "skin");
    for (const char* name : {"two_boxes_22b.msh", "two_boxes_41a.msh", "two_boxes_41b.msh"}) {
        INFO(name);
        auto b = read_volume(name);
        require_identical(a, b);
        CHECK(a.facet_nodes == b.facet_nodes);
        CHECK(a.facet_tag == b.facet_tag);
        CHECK(a.region_names == b.region_names);
    }
    read_volume("two_boxes_22b.msh", &r);
    CHECK(r.format == "msh-2.2-binary");
    read_volume("two_boxes_41b.msh", &r);
    CHECK(r.format == "msh-4.1-binary");
}

TEST_CASE("MSH: Gmsh prisms, pyramids and hexes are positively oriented", "[volume_formats][msh]") {
    auto m = read_volume("pripyrtet.msh");
    CHECK(positive_cells(m, CellType::wedge) == 135);
    CHECK(positive_cells(m, CellType::pyramid) == 15);
    CHECK(positive_cells(read_volume("hex.msh"), CellType::hex) == 192);
}

TEST_CASE("Medit: compsolid.mesh", "[volume_formats][medit]") {
    ReadReport r;
    auto m = read_volume("compsolid.mesh", &r);
    CHECK(r.format == "medit");
    CHECK(m.points.size() == 1703);
    CHECK(cells_per_tag(m) == std::map<Tag, std::size_t>{{1, 4935}, {2, 2055}});
    CHECK(m.num_facets() == 0);
}

TEST_CASE("MFEM: beam-tet.mesh and beam-hex.mesh", "[volume_formats][mfem]") {
    ReadReport r;
    auto m = read_volume("beam-tet.mesh", &r);
    CHECK(r.format == "mfem-1.0");
    CHECK(m.points.size() == 36);
    CHECK(cells_per_tag(m) == std::map<Tag, std::size_t>{{1, 24}, {2, 24}});
    CHECK(facets_per_tag(m) == std::map<Tag, std::size_t>{{1, 2}, {2, 2}, {3, 64}});
    auto h = read_volume("beam-hex.mesh");
    CHECK(h.points.size() == 36);
    CHECK(cells_per_type(h) == std::map<CellType, std::size_t>{{CellType::hex, 8}});
    CHECK(cells_per_tag(h) == std::map<Tag, std::size_t>{{1, 4}, {2, 4}});
    CHECK(facets_with_corners(h, 4) == 34);
    CHECK(positive_cells(h, CellType::hex) == 8);
}

TEST_CASE("MFEM: fichera-mixed.mesh, prisms reordered to the VTK/Gmsh orientation", "[volume_formats][mfem]") {
    auto m = read_volume("fichera-mixed.mesh");
    CHECK(m.points.size() == 26);
    CHECK(cells_per_type(m) ==
          std::map<CellType, std::size_t>{{CellType::tet, 5}, {CellType::hex, 3}, {CellType::wedge, 6}});
    CHECK(cells_per_tag(m) == std::map<Tag, std::size_t>{{1, 14}});
    CHECK(facets_with_corners(m, 4) == 18);
    CHECK(facets_with_corners(m, 3) == 12);
    CHECK(facets_per_tag(m).size() == 24);
    CHECK(positive_cells(m, CellType::hex) == 3);
    CHECK(positive_cells(m, CellType::wedge) == 6);
}

TEST_CASE("Medit dialects: Dimension on its own line, comments, skipped blocks, no End", "[volume_formats][medit]") {
    // unit tet 1234 (ref 7) with its bottom face 1 3 2 (ref 3); Corners and Normals are skipped
    const char* text =
        "# comment\nMeshVersionFormatted\n1\nDimension\n3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
        "Corners\n2\n1\n2\nNormals\n1\n0 0 1\nEdges\n1\n1 2 5\nTriangles\n1\n1 3 2 3\nTetrahedra\n1\n1 2 3 4 7\n";
    std::string path = "/tmp/meshbrep_medit_dialect_test.mesh";
    { FILE* f = std::fopen(path.c_str(), "w"); REQUIRE(f); std::fputs(text, f); std::fclose(f); }
    MeshInput in = read_mesh(path);
    auto& m = std::get<VolumeMesh>(in.mesh);
    CHECK(m.points.size() == 4);
    CHECK(cells_per_tag(m) == std::map<Tag, std::size_t>{{7, 1}});
    CHECK(facets_per_tag(m) == std::map<Tag, std::size_t>{{3, 1}});
    CHECK(m.facet_nodes[FacetId(0)][1] == MeshVertexId(2));
    CHECK(in.report.elements.at("line2") == 1);
    CHECK(in.report.notes.size() == 3);  // Corners, Normals, Edges
}

TEST_CASE("VTK legacy: beam-tet.vtk equals the MFEM beam-tet.mesh", "[volume_formats][vtk]") {
    ReadReport r;
    auto v = read_volume("beam-tet.vtk", &r);
    CHECK(r.format == "vtk-legacy-ascii");
    CHECK(v.points.size() == 36);
    CHECK(cells_per_tag(v) == std::map<Tag, std::size_t>{{1, 24}, {2, 24}});
    auto m = read_volume("beam-tet.mesh");
    // MFEM's VTK writer starts each tet at another corner (an even permutation): same cells, same
    // orientation, same tags, same order.
    REQUIRE(v.num_cells() == m.num_cells());
    CHECK(v.points == m.points);
    CHECK(v.cell_tag == m.cell_tag);
    std::size_t same = 0;
    for (std::uint32_t c = 0; c < v.num_cells(); ++c) {
        auto a = v.cell_nodes[CellId(c)], b = m.cell_nodes[CellId(c)];
        std::vector<MeshVertexId> sa(a.begin(), a.end()), sb(b.begin(), b.end());
        std::sort(sa.begin(), sa.end());
        std::sort(sb.begin(), sb.end());
        same += sa == sb && (corner_volume(v, c) > 0) == (corner_volume(m, c) > 0);
    }
    CHECK(same == 48);
}

TEST_CASE("VTU ascii: t5.vtu equals t5.msh", "[volume_formats][vtu]") {
    ReadReport r;
    auto v = read_volume("t5.vtu", &r);
    CHECK(r.format == "vtu-ascii");
    CHECK(v.points.size() == 2857);
    CHECK(cells_per_tag(v) ==
          std::map<Tag, std::size_t>{{10, 12839}, {1, 110}, {2, 110}, {3, 112}, {4, 112}, {5, 108}});
    auto m = read_volume("t5.msh");
    REQUIRE(points_close(v, m, 1e-11));  // t5.vtu prints 12 significant digits
    CHECK(v.cell_type == m.cell_type);
    CHECK(v.cell_nodes == m.cell_nodes);
    CHECK(v.cell_tag == m.cell_tag);
}

// t5.msh's tets written here as a VTU of three <Piece>s, each with only the points its cells use
// (so the points on the pieces' common boundaries are repeated, as a parallel writer does), and
// its region tags and a point field per piece. Read back, every cell has the MSH's corners (by
// coordinates) and tag in order, the repeated points are joined (the BRep is t5.msh's: no cut
// between the pieces), and the field is the MSH's coordinates at each node.
TEST_CASE("VTU with several pieces reads like one mesh, their repeated points joined", "[volume_formats][vtu]") {
    const VolumeMesh m = read_volume("t5.msh");
    const std::size_t nc = m.num_cells(), pieces = 3;
    std::ostringstream out;
    out.precision(17);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">\n<UnstructuredGrid>\n";
    std::size_t repeated = 0;
    std::vector<int> seen(m.points.size(), 0);
    for (std::size_t p = 0; p < pieces; ++p) {
        const std::size_t c0 = nc * p / pieces, c1 = nc * (p + 1) / pieces;
        std::map<std::uint32_t, std::size_t> local;
        std::vector<std::uint32_t> used;
        for (std::size_t c = c0; c < c1; ++c)
            for (MeshVertexId v : m.cell_nodes[CellId(static_cast<std::uint32_t>(c))])
                if (local.emplace(v.value, used.size()).second) used.push_back(v.value);
        for (std::uint32_t v : used) repeated += seen[v]++ > 0;
        out << "<Piece NumberOfPoints=\"" << used.size() << "\" NumberOfCells=\"" << c1 - c0 << "\">\n<Points>\n"
            << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (std::uint32_t v : used) out << m.points[MeshVertexId(v)][0] << ' ' << m.points[MeshVertexId(v)][1] << ' ' << m.points[MeshVertexId(v)][2] << '\n';
        out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
        for (std::size_t c = c0; c < c1; ++c)
            for (MeshVertexId v : m.cell_nodes[CellId(static_cast<std::uint32_t>(c))]) out << local[v.value] << ' ';
        out << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
        for (std::size_t c = c0; c < c1; ++c) out << 4 * (c - c0 + 1) << ' ';
        out << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
        for (std::size_t c = c0; c < c1; ++c) out << "10 ";
        out << "\n</DataArray>\n</Cells>\n<CellData>\n<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n";
        for (std::size_t c = c0; c < c1; ++c) out << m.cell_tag[CellId(static_cast<std::uint32_t>(c))] << ' ';
        out << "\n</DataArray>\n</CellData>\n<PointData>\n<DataArray type=\"Float64\" Name=\"xyz\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (std::uint32_t v : used) out << m.points[MeshVertexId(v)][0] << ' ' << m.points[MeshVertexId(v)][1] << ' ' << m.points[MeshVertexId(v)][2] << '\n';
        out << "</DataArray>\n</PointData>\n</Piece>\n";
    }
    out << "</UnstructuredGrid>\n</VTKFile>\n";
    REQUIRE(repeated > 0);
    const std::string path = (std::filesystem::temp_directory_path() / ("meshbrep_pieces_" + std::to_string(::getpid()) + ".vtu")).string();
    std::ofstream(path) << out.str();
    MeshInput in = read_mesh(path);
    std::filesystem::remove(path);
    const auto& v = std::get<VolumeMesh>(in.mesh);
    REQUIRE(v.num_cells() == nc);
    CHECK(v.cell_tag == m.cell_tag);
    for (CellId c : m.cell_ids())
        for (std::size_t k = 0; k < 4; ++k) REQUIRE(v.points[v.cell_nodes[c][k]] == m.points[m.cell_nodes[c][k]]);
    bool noted = false;
    for (const auto& n : in.report.notes) noted = noted || n.find("3 pieces: " + std::to_string(repeated) + " points repeated") != std::string::npos;
    CHECK(noted);
    const MeshField& xyz = v.node_fields.at("xyz");
    for (CellId c : v.cell_ids())
        for (MeshVertexId n : v.cell_nodes[c])
            for (int k = 0; k < 3; ++k) REQUIRE(xyz.values[3 * n.value + k] == v.points[n][k]);
    const auto a = extract_volume(v), b = extract_volume(m);
    REQUIRE(a.verify.ok());
    CHECK(summary(a.brep) == summary(b.brep));
    CHECK(a.brep.region_tag == b.brep.region_tag);
}

TEST_CASE("VTK 5.1 ascii, VTK 4.2 binary and VTU of pripyrtet.msh read like the MSH", "[volume_formats][vtk][vtu]") {
    auto m = read_volume("pripyrtet.msh");
    for (const char* name : {"pripyrtet_51.vtk", "pripyrtet_42b.vtk", "pripyrtet.vtu"}) {
        INFO(name);
        ReadReport r;
        auto v = read_volume(name, &r);
        // meshio writes Gmsh's entity tags as gmsh:geometrical, the first integer array here
        REQUIRE(points_close(m, v, 1e-11));  // meshio's ASCII writers print 12 digits
        CHECK(m.cell_type == v.cell_type);
        CHECK(m.cell_nodes == v.cell_nodes);
        CHECK(m.cell_tag == v.cell_tag);
        CHECK(m.facet_nodes == v.facet_nodes);
        CHECK(m.facet_tag == v.facet_tag);
        CHECK(positive_cells(v, CellType::wedge) == 135);  // VTK wedges were reordered to Gmsh's
        CHECK(r.elements.at("line2") == 38);
        CHECK(r.elements.at("point") == 6);
    }
    ReadReport r;
    read_volume("pripyrtet_42b.vtk", &r);
    CHECK(r.format == "vtk-legacy-binary");
}

TEST_CASE("VTU base64 (UInt64 headers), zlib and appended raw read like the MSH", "[volume_formats][vtu]") {
    auto m = read_volume("two_boxes_41b.msh");
    for (const char* name : {"two_boxes_b64.vtu", "two_boxes_zlib.vtu", "two_boxes_raw.vtu"}) {
        INFO(name);
        ReadReport r;
        auto v = read_volume(name, &r);
        require_identical(m, v);
        CHECK(v.points == m.points);
        if (std::string(name) != "two_boxes_raw.vtu") {
            CHECK(m.facet_nodes == v.facet_nodes);
            CHECK(m.facet_tag == v.facet_tag);
        }
    }
    ReadReport r;
    read_volume("two_boxes_zlib.vtu", &r);
    CHECK(r.format == "vtu-base64-zlib");
    read_volume("two_boxes_b64.vtu", &r);
    CHECK(r.format == "vtu-base64");
    read_volume("two_boxes_raw.vtu", &r);
    CHECK(r.format == "vtu-appended");
}

TEST_CASE("VTK: --region-array selects the array; a missing name is an error", "[volume_formats][vtk]") {
    ReadOptions opt;
    opt.region_array = "gmsh:geometrical";
    auto v = read_volume("pripyrtet_51.vtk", nullptr, opt);
    CHECK(v.num_cells() == 162);
    CHECK(cells_per_tag(v) == cells_per_tag(read_volume("pripyrtet.msh")));
    opt.region_array = "nosuch";
    CHECK_THROWS_AS(read_mesh(kDir + "pripyrtet_51.vtk", opt), IoError);
}

TEST_CASE("VTK 5.1: the fixed-width vtktype* names (meshio writes int32 cell data as vtktypeint32)", "[volume_formats][vtk]") {
    // The same file with its cell-data array declared as each 32/16-bit vtktype name: the values are
    // small integers, so every integer width must give the tags of the int64 original.
    std::FILE* in = std::fopen((kDir + "pripyrtet_51.vtk").c_str(), "rb");
    REQUIRE(in);
    std::string text;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, in)) > 0;) text.append(buf, n);
    std::fclose(in);
    const std::string decl = "gmsh:geometrical 1 356 vtktypeint64";
    REQUIRE(text.find(decl) != std::string::npos);
    auto original = read_volume("pripyrtet_51.vtk");
    for (const char* type : {"vtktypeint32", "vtktypeuint32", "vtktypeint16", "vtktypeuint16"}) {
        INFO(type);
        std::string t = text;
        t.replace(t.find(decl), decl.size(), std::string("gmsh:geometrical 1 356 ") + type);
        auto v = std::get<VolumeMesh>(io::read_vtk("variant.vtk", t, ReadOptions{}).mesh);
        CHECK(v.cell_tag == original.cell_tag);
        CHECK(v.cell_nodes == original.cell_nodes);
    }
}

TEST_CASE("TetGen: example.1.* from any of its three files, equal to its MSH export", "[volume_formats][tetgen]") {
    ReadReport r;
    auto t = read_volume("example.1.ele", &r);
    CHECK(r.format == "tetgen");
    CHECK(t.points.size() == 6704);
    CHECK(cells_per_tag(t) == std::map<Tag, std::size_t>{{10, 27129}, {20, 3258}});
    CHECK(t.num_facets() == 8260);
    for (const char* name : {"example.1.node", "example.1.face"}) {
        INFO(name);
        auto u = read_volume(name);
        require_identical(t, u);
        CHECK(t.facet_nodes == u.facet_nodes);
    }
    auto m = read_volume("example.1.msh");  // written by gen_tetgen_msh.py with meshio
    require_identical(t, m);
    CHECK(t.points == m.points);
    CHECK(t.facet_nodes == m.facet_nodes);
    CHECK(t.facet_tag == m.facet_tag);
}

TEST_CASE("Abaqus: 3d_test_cube_two_materials.inp, ELSETs as regions", "[volume_formats][abaqus]") {
    ReadReport r;
    auto m = read_volume("3d_test_cube_two_materials.inp", &r);
    CHECK(r.format == "abaqus");
    CHECK(m.points.size() == 27);
    CHECK(cells_per_type(m) == std::map<CellType, std::size_t>{{CellType::hex, 8}});
    CHECK(cells_per_tag(m) == std::map<Tag, std::size_t>{{1, 5}, {2, 3}});
    CHECK(m.region_names == std::map<Tag, std::string>{{1, "EB1"}, {2, "EB2"}});
    CHECK(positive_cells(m, CellType::hex) == 8);
    bool surface_noted = false;
    for (const auto& n : r.notes) surface_noted = surface_noted || n.find("*SURFACE") != std::string::npos;
    CHECK(surface_noted);
}

TEST_CASE("Abaqus: continuation lines, *ELSET lists and GENERATE, suffixed types, comments", "[volume_formats][abaqus]") {
    // Two unit tets sharing face 2-3-4: tet 1 = (1,2,3,4), tet 2 = (5,2,4,3) with node 5 at (1,1,1).
    // Element 1 is C3D4 written over two lines; element 2 is a C3D10M reduced to its 4 corners.
    // *ELEMENT gives no ELSET: regions come from *ELSET (A: element 1 by GENERATE; B: element 2).
    const char* text =
        "** comment\n*Heading\n two tets\n*Node\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n4, 0, 0, 1\n5, 1, 1, 1\n"
        "6, .5, 0, 0\n7, .5, .5, 0\n8, 0, .5, 0\n9, 0, 0, .5\n10, .5, 0, .5\n11, 0, .5, .5\n"
        "*element, type=C3D4H\n1, 1, 2,\n 3, 4\n*ELEMENT, TYPE=C3D10M\n2, 5, 2, 4, 3, 6, 7, 8, 9, 10,\n11\n"
        "*ELSET, ELSET=A, GENERATE\n1, 1, 1\n*Elset, elset=B\n2,\n";
    std::string path = "/tmp/meshbrep_abaqus_test.inp";
    { FILE* f = std::fopen(path.c_str(), "w"); REQUIRE(f); std::fputs(text, f); std::fclose(f); }
    MeshInput in = read_mesh(path);
    auto& m = std::get<VolumeMesh>(in.mesh);
    REQUIRE(m.num_cells() == 2);
    CHECK(m.cell_tag[CellId(0)] == 1);
    CHECK(m.cell_tag[CellId(1)] == 2);
    CHECK(m.region_names == std::map<Tag, std::string>{{1, "A"}, {2, "B"}});
    CHECK(m.cell_nodes[CellId(1)][0] == MeshVertexId(4));
    CHECK(in.report.elements.at("tet10") == 1);
    CHECK(in.report.elements.at("tet4") == 1);
}

TEST_CASE("Abaqus: *INCLUDE reads the named files in place, relative to the including file", "[volume_formats][abaqus]") {
    // The two tets of the test above, split over three files: the nodes in parts/nodes.inp (its
    // lines continue the *NODE block of main.inp), the elements in parts/elements.inp, which
    // includes sets.inp from its own folder. The whole must read as the one file does.
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("meshbrep_abaqus_include_" + std::to_string(::getpid()));
    fs::create_directories(dir / "parts");
    auto put = [](const fs::path& p, const char* text) { std::ofstream(p) << text; };
    put(dir / "main.inp", "*Heading\n*NODE\n1, 0, 0, 0\n*INCLUDE, INPUT=parts/nodes.inp\n*Include, input=\"parts/elements.inp\"\n");
    put(dir / "parts" / "nodes.inp", "2, 1, 0, 0\n3, 0, 1, 0\n4, 0, 0, 1\n5, 1, 1, 1\n");
    put(dir / "parts" / "elements.inp", "*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 4\n2, 5, 2, 4, 3\n*INCLUDE, INPUT=sets.inp\n");
    put(dir / "parts" / "sets.inp", "*ELSET, ELSET=A\n1\n*ELSET, ELSET=B\n2\n");
    MeshInput in = read_mesh((dir / "main.inp").string());
    auto& m = std::get<VolumeMesh>(in.mesh);
    REQUIRE(m.points.size() == 5);
    REQUIRE(m.num_cells() == 2);
    CHECK(m.points[MeshVertexId(4)] == Point{1, 1, 1});
    CHECK(m.cell_tag[CellId(0)] == 1);
    CHECK(m.cell_tag[CellId(1)] == 2);
    CHECK(m.region_names == std::map<Tag, std::string>{{1, "A"}, {2, "B"}});

    // A defect inside an included file is reported at its own file and line.
    put(dir / "parts" / "elements.inp", "*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 4\n2, 9, 2, 4, 3\n");
    try {
        read_mesh((dir / "main.inp").string());
        FAIL("no error for an undefined node in an included file");
    } catch (const IoError& e) {
        CHECK(e.file() == (dir / "parts" / "elements.inp").string());
        CHECK(e.line() == 3);
        CHECK(std::string(e.what()).find("element 2 references undefined node 9") != std::string::npos);
    }
    // A file that includes itself stops with a message, not a stack overflow.
    put(dir / "parts" / "elements.inp", "*INCLUDE, INPUT=elements.inp\n");
    try {
        read_mesh((dir / "main.inp").string());
        FAIL("no error for a file that includes itself");
    } catch (const IoError& e) {
        CHECK(std::string(e.what()).find("nested more than 16 deep") != std::string::npos);
        CHECK(e.line() == 1);
    }
    fs::remove_all(dir);
}

TEST_CASE("MSH 4.1 binary: as1-tu-203_assembly.msh, 5 named physical volumes over 18 entities", "[volume_formats][msh]") {
    ReadReport r;
    auto m = read_volume("as1-tu-203_assembly.msh", &r);
    CHECK(r.format == "msh-4.1-binary");
    CHECK(m.points.size() == 11888);
    CHECK(m.num_cells() == 43924);
    auto tags = cells_per_tag(m);
    REQUIRE(tags.size() == 5);
    CHECK(tags.begin()->first == 1);
    CHECK(tags.rbegin()->first == 5);
    CHECK(m.region_names == std::map<Tag, std::string>{
                                {1, "Rod"}, {2, "Nuts and bolts"}, {3, "Left bracket"}, {4, "Right bracket"}, {5, "Plate"}});
}

TEST_CASE("surface-only MSH gives a VolumeMesh without cells (reader level)", "[volume_formats][msh]") {
    // two triangles of the unit square, physical surface 5; one line element (skipped, counted)
    std::string text =
        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n10 0 0 0\n20 1 0 0\n30 1 1 0\n40 0 1 0\n$EndNodes\n"
        "$Elements\n3\n1 1 2 0 1 10 20\n2 2 2 5 1 10 20 30\n3 2 2 5 1 10 30 40\n$EndElements\n";
    MeshInput in = io::read_msh("square.msh", text, {});
    auto& m = std::get<VolumeMesh>(in.mesh);
    CHECK(m.num_cells() == 0);
    CHECK(facets_per_tag(m) == std::map<Tag, std::size_t>{{5, 2}});
    CHECK(m.facet_nodes[FacetId(1)][2] == MeshVertexId(3));  // node 40 is the 4th point (sparse tags mapped)
    CHECK(in.report.elements.at("line2") == 1);
}

TEST_CASE("VTK/VTU: dataset field data, point data and extra arrays are skipped", "[volume_formats][vtk][vtu]") {
    std::string vtk =
        "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nFIELD FieldData 1\nTIME 1 1 double\n0.5\n"
        "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\nPOINT_DATA 4\n"
        "SCALARS p float\nLOOKUP_TABLE default\n1 2 3 4\nCELL_DATA 1\nSCALARS q float 1\nLOOKUP_TABLE default\n0.5\n"
        "FIELD f 1\nmat 1 1 int\n7\n";
    MeshInput a = io::read_vtk("a.vtk", vtk, {});
    CHECK(std::get<VolumeMesh>(a.mesh).cell_tag[CellId(0)] == 7);  // first integer array (q is float)
    std::string vtu =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n<UnstructuredGrid>\n"
        "<FieldData><DataArray type=\"String\" Name=\"s\" format=\"ascii\">65 0</DataArray></FieldData>\n"
        "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n<PointData><DataArray type=\"Float32\" Name=\"p\">1 2 3 4"
        "</DataArray></PointData>\n<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\">0 0 0 1 0 0 0 1 0 0 0 1"
        "</DataArray></Points>\n<Cells><DataArray type=\"Int32\" Name=\"connectivity\">0 1 2 3</DataArray>"
        "<DataArray type=\"Int32\" Name=\"offsets\">4</DataArray><DataArray type=\"UInt8\" Name=\"types\">10</DataArray>"
        "</Cells>\n<CellData><DataArray type=\"Int32\" Name=\"material\">3</DataArray></CellData>\n</Piece>\n"
        "</UnstructuredGrid>\n</VTKFile>\n";
    MeshInput b = io::read_vtu("b.vtu", vtu, {});
    CHECK(std::get<VolumeMesh>(b.mesh).cell_tag[CellId(0)] == 3);
}
