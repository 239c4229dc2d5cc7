// VTU writer on hand-built boxes: the arrays per cell and point, ASCII and base64 layouts.
#include <catch2/catch.hpp>

#include <sstream>

#include "meshbrep/errors.hpp"
#include "meshbrep/plc.hpp"
#include "test_msh_brep_fixtures.hpp"

using namespace meshbrep;

namespace {

std::string vtu_text(const Brep& b, const VtuOptions& o) {
    std::ostringstream out;
    write_vtu(out, b, o);
    return out.str();
}

// The whitespace-separated values of the ASCII DataArray called NAME.
std::vector<long long> ascii_array(const std::string& text, const std::string& name) {
    const auto at = text.find("Name=\"" + name + "\"");
    REQUIRE(at != std::string::npos);
    const auto begin = text.find('>', at) + 1, end = text.find("</DataArray>", at);
    std::istringstream in(text.substr(begin, end - begin));
    std::vector<long long> v;
    for (long long x; in >> x;) v.push_back(x);
    return v;
}

}  // namespace

TEST_CASE("two blocks VTU: faces, sides, shells, edges, vertices", "[vtu]") {
    // n = 1: 22 triangles (2 per TF, in TF order) then 20 lines (one ME per TE); 12 points.
    auto model = fixture::two_blocks(1);
    VtuOptions o;
    o.binary = false;
    const std::string t = vtu_text(model.brep, o);
    CHECK(t.find("NumberOfPoints=\"12\" NumberOfCells=\"42\"") != std::string::npos);
    const auto face = ascii_array(t, "face"), front = ascii_array(t, "front_region_index"),
               back = ascii_array(t, "back_region_index"), shell = ascii_array(t, "shell"),
               front_tag = ascii_array(t, "front_tag"), back_tag = ascii_array(t, "back_tag"),
               fshell = ascii_array(t, "front_shell"), bshell = ascii_array(t, "back_shell"),
               edge = ascii_array(t, "edge"), vertex = ascii_array(t, "vertex"), types = ascii_array(t, "types");
    REQUIRE(face.size() == 42);
    for (int c = 0; c < 22; ++c) {
        const int f = c / 2;
        CHECK(face[c] == f);
        CHECK(types[c] == 5);
        CHECK(edge[c] == -1);
        // the regions' tags (region_attribute), -1 outside
        CHECK(front_tag[c] == (front[c] < 0 ? -1 : long(region_attribute(model.brep, RegionId(std::uint32_t(front[c]))))));
        CHECK(back_tag[c] == long(region_attribute(model.brep, RegionId(std::uint32_t(back[c])))));
        if (f == 5) {  // the shared side: region 1 in front, region 0 behind
            CHECK(front[c] == 1);
            CHECK(back[c] == 0);
            CHECK(fshell[c] == 1);
            CHECK(bshell[c] == 0);
            CHECK(shell[c] == 0);
        } else {
            CHECK(front[c] == -1);
            CHECK(back[c] == (f < 5 ? 0 : 1));
            CHECK(fshell[c] == -1);
            CHECK(shell[c] == back[c]);
        }
    }
    for (int c = 22; c < 42; ++c) {
        CHECK(types[c] == 3);
        CHECK(edge[c] == c - 22);
        CHECK(face[c] == -1);
        CHECK(shell[c] == -1);
    }
    REQUIRE(vertex.size() == 12);
    for (std::uint32_t v = 0; v < 12; ++v) CHECK(vertex[model.brep.vertex_mesh_vertex[VertexId(v)].value] == v);
    CHECK(t.find("Name=\"region\"") == std::string::npos);
}

TEST_CASE("VTU with volume cells: hexes carry their region, wedges in VTK order", "[vtu][volume]") {
    auto model = fixture::two_blocks(1);
    VolumeMesh vol;
    VolumeCells cells;
    fixture::add_hexes(vol, cells.cell_region, model, {0, 0, 0}, {1, 1, 1}, 0, 100);
    fixture::add_hexes(vol, cells.cell_region, model, {1, 0, 0}, {2, 1, 1}, 1, 107);
    cells.mesh = &vol;
    VtuOptions o;
    o.binary = false;
    o.volume = &cells;
    std::string t = vtu_text(model.brep, o);
    auto region = ascii_array(t, "region_index"), tag = ascii_array(t, "region"), types = ascii_array(t, "types");
    REQUIRE(region.size() == 44);
    CHECK(region[42] == 0);
    CHECK(region[43] == 1);
    CHECK(tag[42] == long(region_attribute(model.brep, RegionId(0))));
    CHECK(tag[43] == long(region_attribute(model.brep, RegionId(1))));
    CHECK(types[43] == 12);
    CHECK(region[0] == -1);
    CHECK(tag[0] == -1);

    // One wedge (corners 0..5, Gmsh order) comes out as 0 2 1 3 5 4.
    vol.cell_type[CellId(1)] = CellType::wedge;
    auto row = vol.cell_nodes[CellId(1)];
    std::vector<MeshVertexId> six(row.begin(), row.begin() + 6);
    CsrList<CellId, MeshVertexId> nodes;
    nodes.push_row(vol.cell_nodes[CellId(0)]);
    nodes.push_row(six);
    vol.cell_nodes = nodes;
    t = vtu_text(model.brep, o);
    auto conn = ascii_array(t, "connectivity");
    std::vector<long long> tail(conn.end() - 6, conn.end());
    CHECK(tail == std::vector<long long>{six[0].value, six[2].value, six[1].value, six[3].value, six[5].value,
                                         six[4].value});
    CHECK(ascii_array(t, "types").back() == 13);
}

TEST_CASE("base64 VTU: arrays are one block of a UInt64 byte count and the values", "[vtu][binary]") {
    auto model = fixture::cube(1);
    const std::string t = vtu_text(model.brep, {});
    CHECK(t.find("header_type=\"UInt64\"") != std::string::npos);
    // vertex: 8 Int32 = 32 bytes: header 0x20 then values 0..7 (the TVs are the 8 MVs).
    const auto at = t.find("Name=\"vertex\" format=\"binary\">\n");
    REQUIRE(at != std::string::npos);
    const auto begin = t.find('\n', at) + 1;
    const std::string b64 = t.substr(begin, t.find('\n', begin) - begin);
    CHECK(b64.size() == 4 * ((8 + 32 + 2) / 3));
    CHECK(b64.substr(0, 12) == "IAAAAAAAAAAA");  // 0x20 then seven zero bytes, then the first value
}
