// Fields out: every node and cell field of a volume mesh written by write_volume_mesh and
// write_remesh (MSH 2.2, MSH 4.1, VTU) and read back by meshbrep's readers bit for bit, NaN
// included; Gmsh sees them as views and meshio as point_data / cell_data; the formats that hold
// no fields say which were left out. And the Abaqus deck: nodes, tets and regions read back, the
// facets' element faces, the initial temperature.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>

#include "meshbrep/errors.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/remesh.hpp"
#include "meshbrep/write.hpp"
#include "remesh_fixtures.hpp"
#include "run_command.hpp"

using namespace meshbrep;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

fs::path scratch(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("meshbrep_test_fields_write_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d / name;
}

std::string text_of(const fs::path& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Values that print and parse differently in every way: thirds, tiny and huge magnitudes, negative
// zero, and NaN in some components only (node 1) and in all (node 2).
MeshField field(std::size_t count, int components, double seed) {
    MeshField f;
    f.components = components;
    for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < components; ++c) f.values.push_back(seed * (double(i) + 1) / 3.0 * std::pow(10.0, (c % 5) * 70 - 140));
    if (count > 2) {
        f.values[std::size_t(components)] = -0.0;
        if (components > 1) f.values[std::size_t(components) + 1] = kNaN;
        for (int c = 0; c < components; ++c) f.values[2 * std::size_t(components) + c] = kNaN;
    }
    return f;
}

void add_fields(VolumeMesh& m) {
    m.node_fields["temperature"] = field(m.points.size(), 1, 1.5);
    m.node_fields["displacement"] = field(m.points.size(), 3, -2.25);
    m.node_fields["stress tensor"] = field(m.points.size(), 9, 7.0);
    m.cell_fields["damage"] = field(m.num_cells(), 1, 0.1);
    m.cell_fields["strain"] = field(m.num_cells(), 9, 3.0);
}

// Two unit cubes, tags 1 and 2, remeshed; with fields on its nodes and tets.
const RemeshResult& two_cubes() {
    static const RemeshResult r = [] {
        RemeshOptions o;
        o.plc.max_volume = 0.05;
        o.region_names = {{1, "left"}, {2, "right side"}};
        RemeshResult res = remesh(test::with_surface_tags(test::two_cubes_brep(2), {10, 10, 11}, {{10, "lo"}}), o);
        add_fields(res.mesh);
        return res;
    }();
    return r;
}
const Brep& two_cubes_brep() {
    static const Brep b = test::with_surface_tags(test::two_cubes_brep(2), {10, 10, 11}, {{10, "lo"}});
    return b;
}

bool same_bits(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::signbit(a) == std::signbit(b) && a == b; }

// The fields of READ equal those of WANT, bit for bit, matched through the node coordinates (the
// writers may reorder nodes and cells: the MSH 4.1 BRep output groups them by entity).
void check_fields(const VolumeMesh& want, const VolumeMesh& got) {
    REQUIRE(got.points.size() == want.points.size());
    REQUIRE(got.num_cells() == want.num_cells());
    std::map<Point, std::uint32_t> node_of;
    for (MeshVertexId v : want.points.ids()) node_of[want.points[v]] = v.value;
    std::vector<std::uint32_t> node(got.points.size());
    for (MeshVertexId v : got.points.ids()) node[v.value] = node_of.at(got.points[v]);
    std::map<std::array<std::uint32_t, 4>, std::uint32_t> cell_of;
    auto key = [](const VolumeMesh& m, CellId c, auto&& map) {
        std::array<std::uint32_t, 4> k{};
        for (int i = 0; i < 4; ++i) k[i] = map(m.cell_nodes[c][i].value);
        std::sort(k.begin(), k.end());
        return k;
    };
    for (CellId c : want.cell_ids()) cell_of[key(want, c, [](std::uint32_t v) { return v; })] = c.value;
    std::vector<std::uint32_t> cell(got.num_cells());
    for (CellId c : got.cell_ids()) cell[c.value] = cell_of.at(key(got, c, [&](std::uint32_t v) { return node[v]; }));
    auto compare = [](const auto& wf, const auto& gf, const std::vector<std::uint32_t>& to_want) {
        for (const auto& [name, f] : gf) {
            INFO(name);  // besides the fields: the VTU's own arrays
            CHECK((wf.count(name) || name == "region" || name == "surface_tag" || name == "face"));
        }
        for (const auto& [name, f] : wf) {
            INFO(name);
            REQUIRE(gf.count(name));
            const MeshField& g = gf.at(name);
            REQUIRE(g.components == f.components);
            REQUIRE(g.values.size() == f.values.size());
            const auto k = std::size_t(f.components);
            std::size_t same = 0;
            for (std::size_t i = 0; i < to_want.size(); ++i)
                for (std::size_t c = 0; c < k; ++c) same += same_bits(g.values[i * k + c], f.values[to_want[i] * k + c]);
            CHECK(same == f.values.size());
        }
    };
    compare(want.node_fields, got.node_fields, node);
    compare(want.cell_fields, got.cell_fields, cell);
}

const VolumeMesh& volume(const MeshInput& in) {
    REQUIRE(in.is_volume());
    return std::get<VolumeMesh>(in.mesh);
}

std::string run(const std::string& cmd) { return test::run_command(cmd); }

}  // namespace

TEST_CASE("node and cell fields read back bit for bit from MSH 2.2, MSH 4.1 and VTU", "[writers][fields]") {
    const RemeshResult& r = two_cubes();
    REQUIRE(r.report.ok());
    for (bool with_brep : {false, true})
        for (const char* name : {"f41.msh", "f22.msh", "f.vtu"}) {
            INFO(name << (with_brep ? " (write_remesh)" : ""));
            const fs::path f = scratch(std::string(with_brep ? "brep_" : "") + name);
            WriteOptions w;
            w.msh_version = std::string(name) == "f22.msh" ? "2.2" : "4.1";
            const auto notes = with_brep ? write_remesh(f.string(), two_cubes_brep(), r, w) : write_volume_mesh(f.string(), r.mesh, w);
            CHECK(notes.empty());
            check_fields(r.mesh, volume(read_mesh(f.string())));
        }
}

// meshio reads an MSH $ElementData only when it has an entry for every element: the writers give
// the points, lines and triangles NaN, so meshio reads the cell fields of the MSH outputs too.
TEST_CASE("Gmsh opens the fields as views, meshio as point_data and cell_data", "[writers][fields][gmsh]") {
    const std::string script = std::string(MESHBREP_SOURCE_DIR) + "/tests/py/fields_seen.py";
    const std::map<std::string, int> kComponents = {
        {"temperature", 1}, {"displacement", 3}, {"stress tensor", 9}, {"damage", 1}, {"strain", 9}};
    RemeshResult nodes_only = two_cubes();
    nodes_only.mesh.cell_fields.clear();
    for (const RemeshResult* r : std::vector<const RemeshResult*>{&two_cubes(), &nodes_only})
        for (const char* name : {"g41.msh", "g22.msh", "g.vtu"}) {
            const bool msh = std::string(name).ends_with(".msh"), cells = !r->mesh.cell_fields.empty();
            INFO(name << (cells ? "" : " (node fields only)"));
            const fs::path f = scratch((cells ? "" : "n") + std::string(name));
            WriteOptions w;
            w.msh_version = std::string(name) == "g22.msh" ? "2.2" : "4.1";
            write_remesh(f.string(), two_cubes_brep(), *r, w);
            const auto s = nlohmann::json::parse(run(std::string(MESHBREP_PYTHON) + " " + script + " " + f.string()));
            INFO(s.dump());
            if (msh)
                for (const auto& [field, components] : kComponents) {
                    const bool on_nodes = field != "damage" && field != "strain";
                    if (!on_nodes && !cells) continue;
                    const auto& g = s["gmsh"][field];
                    CHECK(g["components"] == components);
                    CHECK(g["type"] == (on_nodes ? "NodeData" : "ElementData"));
                    if (on_nodes) CHECK(g["entries"] == r->mesh.points.size());
                    else CHECK(g["entries"].get<std::size_t>() > r->mesh.num_cells());  // every element
                }
            if (std::string(name) == "g22.msh" && cells) {
                // meshio 5's MSH 2.2 reader fails on any $ElementData, its own writer's too
                CHECK(s["meshio_error"].get<std::string>().find("cell data") != std::string::npos);
                continue;
            }
            for (const auto& [field, components] : kComponents) {
                const bool on_nodes = field != "damage" && field != "strain";
                if (!on_nodes && !cells) continue;
                const auto& m = s["meshio"][on_nodes ? "point_data" : "cell_data"];
                REQUIRE(m.contains(field));
                CHECK(m[field]["components"] == components);
                // The rows not all NaN: one less than the nodes or tets (the other elements carry NaN).
                CHECK(m[field]["count"] == (on_nodes ? r->mesh.points.size() : r->mesh.num_cells()) - 1);
            }
        }
}

TEST_CASE("Medit and TetGen outputs name the fields they cannot hold", "[writers][fields]") {
    const RemeshResult& r = two_cubes();
    for (const char* name : {"n.mesh", "n.node"}) {
        const auto notes = write_remesh(scratch(name).string(), two_cubes_brep(), r);
        REQUIRE(notes.size() == 1);
        CHECK(notes[0].find("node fields displacement, stress tensor, temperature and cell fields damage, strain not written") == 0);
    }
    RemeshResult bare = r;
    bare.mesh.node_fields.clear(), bare.mesh.cell_fields.clear();
    CHECK(write_remesh(scratch("bare.mesh").string(), two_cubes_brep(), bare).empty());
}

TEST_CASE("a field whose size does not fit the mesh is refused before anything is written", "[writers][fields]") {
    RemeshResult r = two_cubes();
    r.mesh.node_fields["short"] = MeshField{2, {1.0, 2.0}};
    for (const char* name : {"bad.msh", "bad.vtu"}) {
        CHECK_THROWS_AS(write_remesh(scratch(name).string(), two_cubes_brep(), r), IoError);
        CHECK(!fs::exists(scratch(name)));
    }
}

// The deck of the two cubes: 2 regions, surface tags 10 "lo" (two TFs), 11, and the generated ones.
TEST_CASE("Abaqus deck: nodes, tets and regions read back; every facet is a face of its tet", "[writers][abaqus]") {
    const RemeshResult& r = two_cubes();
    const fs::path f = scratch("deck.inp");
    WriteOptions w;
    w.temperature_field = "temperature";
    const auto notes = write_remesh(f.string(), two_cubes_brep(), r, w);
    REQUIRE(notes.size() == 2);
    CHECK(notes[0] == "1 nodes have no value of 'temperature': no initial temperature written for them");
    CHECK(notes[1].find("node fields displacement, stress tensor and cell fields damage, strain not written") == 0);

    const MeshInput in = read_mesh(f.string());
    const VolumeMesh& m = volume(in);
    REQUIRE(m.points.size() == r.mesh.points.size());
    for (MeshVertexId v : m.points.ids()) CHECK(m.points[v] == r.mesh.points[v]);
    REQUIRE(m.num_cells() == r.mesh.num_cells());
    // The reader numbers the sets 1, 2, ... in file order: here the tags themselves.
    CHECK(m.region_names == std::map<Tag, std::string>{{1, "left"}, {2, "right_side"}});
    std::map<std::array<std::uint32_t, 4>, Tag> want;
    for (CellId c : r.mesh.cell_ids()) {
        std::array<std::uint32_t, 4> k{};
        for (int i = 0; i < 4; ++i) k[i] = r.mesh.cell_nodes[c][i].value;
        want[k] = r.mesh.cell_tag[c];
    }
    std::size_t same = 0;
    for (CellId c : m.cell_ids()) {
        std::array<std::uint32_t, 4> k{};
        for (int i = 0; i < 4; ++i) k[i] = m.cell_nodes[c][i].value;
        const auto it = want.find(k);
        same += it != want.end() && it->second == m.cell_tag[c] && m.cell_type[c] == CellType::tet;
    }
    CHECK(same == m.num_cells());

    // Parse the *SURFACE blocks: each (element, S) names a tet face whose nodes are a facet of the
    // surface's tag; every facet appears once in NAME, interface facets once more in NAME_FRONT.
    const std::string text = text_of(f);
    std::map<std::string, std::vector<std::pair<std::uint32_t, int>>> surfaces;
    std::map<std::string, std::vector<std::uint32_t>> nsets;
    {
        std::istringstream in(text);
        std::string line, current, kind;
        while (std::getline(in, line)) {
            if (line.starts_with("*")) {
                kind.clear();
                if (line.starts_with("*SURFACE, NAME=")) kind = "s", current = line.substr(15, line.find(',', 15) - 15);
                if (line.starts_with("*NSET, NSET=")) kind = "n", current = line.substr(12);
                continue;
            }
            std::replace(line.begin(), line.end(), ',', ' ');
            std::istringstream ls(line);
            if (kind == "s") {
                std::uint32_t e;
                std::string face;
                ls >> e >> face;
                surfaces[current].emplace_back(e, std::stoi(face.substr(1)));
            } else if (kind == "n") {
                for (std::uint32_t n; ls >> n;) nsets[current].push_back(n);
            }
        }
    }
    constexpr int kFace[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
    std::map<Tag, std::string> name_of = {{10, "lo"}, {11, "SURFACE_11"}};
    for (const auto& [t, n] : r.mesh.surface_names)
        if (!name_of.count(t)) {
            std::string s;
            for (char c : n) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
            name_of[t] = "SURFACE_" + s;  // generated names start with a digit: 1_2, 1_outside
        }
    std::map<Tag, std::set<std::array<std::uint32_t, 3>>> facets;
    std::map<std::array<std::uint32_t, 3>, std::array<MeshVertexId, 3>> oriented;  // sorted nodes -> the facet
    std::map<Tag, std::set<std::uint32_t>> facet_nodes;
    for (FacetId fa : r.mesh.facet_ids()) {
        std::array<std::uint32_t, 3> k{};
        for (int i = 0; i < 3; ++i) k[i] = r.mesh.facet_nodes[fa][i].value, facet_nodes[r.mesh.facet_tag[fa]].insert(k[i] + 1);
        std::sort(k.begin(), k.end());
        facets[r.mesh.facet_tag[fa]].insert(k);
        const auto fn = r.mesh.facet_nodes[fa];
        oriented[k] = {fn[0], fn[1], fn[2]};
    }
    bool interface_seen = false;
    for (const auto& [tag, want_faces] : facets) {
        INFO("surface tag " << tag << " " << name_of[tag]);
        REQUIRE(surfaces.count(name_of[tag]));
        const std::set<std::uint32_t> ns(nsets[name_of[tag]].begin(), nsets[name_of[tag]].end());
        CHECK(ns == facet_nodes[tag]);
        for (const std::string& s : {name_of[tag], name_of[tag] + "_FRONT"}) {
            if (!surfaces.count(s)) continue;
            std::set<std::array<std::uint32_t, 3>> got;
            for (const auto& [e, face] : surfaces[s]) {
                const auto cn = r.mesh.cell_nodes[CellId(e - 1)];
                std::array<std::uint32_t, 3> k{};
                for (int i = 0; i < 3; ++i) k[i] = cn[kFace[face - 1][i]].value;
                std::sort(k.begin(), k.end());
                got.insert(k);
            }
            CHECK(got.size() == surfaces[s].size());
            // On an interface NAME takes the side the triangle's normal points out of, NAME_FRONT the other.
            if (surfaces.count(name_of[tag] + "_FRONT"))
                for (const auto& [e, face] : surfaces[s]) {
                    const auto cn = r.mesh.cell_nodes[CellId(e - 1)];
                    std::array<std::uint32_t, 3> k{};
                    for (int i = 0; i < 3; ++i) k[i] = cn[kFace[face - 1][i]].value;
                    std::sort(k.begin(), k.end());
                    const auto& tri = oriented.at(k);
                    const Point &a = r.mesh.points[tri[0]], &b = r.mesh.points[tri[1]], &c = r.mesh.points[tri[2]];
                    MeshVertexId apex;  // the tet's corner off the triangle
                    for (MeshVertexId v : cn)
                        if (std::find(tri.begin(), tri.end(), v) == tri.end()) apex = v;
                    const Point& d = r.mesh.points[apex];
                    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
                    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
                    const double side = n[0] * (d[0] - a[0]) + n[1] * (d[1] - a[1]) + n[2] * (d[2] - a[2]);
                    CHECK((s == name_of[tag] ? side < 0 : side > 0));
                }
            if (s == name_of[tag]) CHECK(got == want_faces);
            else CHECK(std::includes(want_faces.begin(), want_faces.end(), got.begin(), got.end()));
            interface_seen = interface_seen || s != name_of[tag];
        }
    }
    CHECK(interface_seen);  // the interface between the cubes has a second side
    CHECK(text.find("*INITIAL CONDITIONS, TYPE=TEMPERATURE\n") != std::string::npos);
    CHECK(text.find("\n1, 5e-141\n2, -0\n4, ") != std::string::npos);  // node 3 has none
}

TEST_CASE("an Abaqus temperature from a field the mesh lacks is an error, and nothing is written", "[writers][abaqus]") {
    const RemeshResult& r = two_cubes();
    WriteOptions w;
    for (const char* name : {"nothere", "displacement"}) {
        w.temperature_field = name;
        const fs::path f = scratch(std::string("none_") + name + ".inp");
        CHECK_THROWS_AS(write_remesh(f.string(), two_cubes_brep(), r, w), IoError);
        CHECK(!fs::exists(f));
    }
}
