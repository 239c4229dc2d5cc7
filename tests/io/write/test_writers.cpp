// Writers of remesh output, read back by independent readers: Gmsh's own (gmsh.open) for MSH 4.1
// and 2.2, meshio for VTU, Medit and TetGen files (tests/cli/remesh_summary.py), and the tag of
// each triangle through meshbrep's readers; and a .poly /
// .smesh meshed by the `tetgen` program into tets whose attributes are the region tags.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "meshbrep/errors.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/remesh.hpp"
#include "meshbrep/write.hpp"
#include "io/write/text_out.hpp"
#include "remesh_fixtures.hpp"
#include "run_command.hpp"

using namespace meshbrep;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("meshbrep_test_writers_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d / name;
}

std::string run(const std::string& cmd) { return test::run_command(cmd); }

nlohmann::json summary_of(const fs::path& file) {
    const std::string script = std::string(MESHBREP_SOURCE_DIR) + "/tests/cli/remesh_summary.py";
    return nlohmann::json::parse(run(std::string(MESHBREP_PYTHON) + " " + script + " " + file.string()));
}

// Two unit cubes, tags 1 and 2, sides cut 4 x 4, remeshed with a volume bound. TFs 0-4 are the
// sides of region 0 (tag 1), 5-9 those of region 1 (tag 2), 10 the interface; some carry input
// surface tags (10 "lo", 11, 20 "hi"), the others get 21 "1|2", 22 "1|outside", 23 "2|outside".
const Brep& two_cubes_brep() {
    static const Brep b = test::with_surface_tags(test::two_cubes_brep(4),
                                                  {10, 10, 11, kNoTag, kNoTag, 20, 20, kNoTag, kNoTag, kNoTag, kNoTag},
                                                  {{10, "lo"}, {20, "hi"}});
    return b;
}
const std::vector<Tag> kFaceTag = {10, 10, 11, 22, 22, 20, 20, 23, 23, 23, 21};

const RemeshResult& two_cubes() {
    static const RemeshResult r = [] {
        RemeshOptions o;
        o.plc.max_volume = 0.01;
        o.region_names = {{1, "left"}, {2, "right"}};
        return remesh(two_cubes_brep(), o);
    }();
    return r;
}

// Per surface tag: the TFs (unit squares of 32 triangles each) that carry it.
const std::map<Tag, int> kTagFaces = {{10, 2}, {11, 1}, {20, 2}, {21, 1}, {22, 2}, {23, 3}};

// Each output triangle, by its sorted corner coordinates, carries its TF's tag in the file read
// back (meshbrep's reader: MSH physical surface, Medit ref, TetGen marker).
void check_triangle_tags(const fs::path& file, const RemeshResult& r) {
    using Key = std::array<Point, 3>;
    auto key = [](const auto& pts, auto nodes) {
        Key k{pts[nodes[0]], pts[nodes[1]], pts[nodes[2]]};
        std::sort(k.begin(), k.end());
        return k;
    };
    std::map<Key, Tag> want;
    for (FacetId f : r.mesh.facet_ids()) want[key(r.mesh.points, r.mesh.facet_nodes[f])] = kFaceTag[r.facet_face[f].value];
    const MeshInput in = read_mesh(file.string());
    REQUIRE(in.is_volume());
    const VolumeMesh& m = std::get<VolumeMesh>(in.mesh);
    REQUIRE(m.num_facets() == r.mesh.num_facets());
    std::size_t same = 0;
    for (FacetId f : m.facet_ids()) {
        const auto it = want.find(key(m.points, m.facet_nodes[f]));
        REQUIRE(it != want.end());
        same += it->second == m.facet_tag[f];
    }
    CHECK(same == m.num_facets());
}

void check_summary(const nlohmann::json& s, const RemeshResult& r) {
    REQUIRE(s["regions"].size() == 2);
    for (const auto& rr : r.report.regions) {
        const auto& e = s["regions"][std::to_string(int(rr.attribute))];
        CHECK(e["tets"].get<std::size_t>() == rr.tets);
        CHECK(e["volume"].get<double>() == Approx(1.0).epsilon(1e-9));
        CHECK(e["negative"].get<int>() == 0);
    }
    // 11 TFs, each a unit square of 32 triangles, under 6 surface tags.
    REQUIRE(s["surfaces"].size() == kTagFaces.size());
    for (const auto& [tag, faces] : kTagFaces) {
        const auto& e = s["surfaces"][std::to_string(tag)];
        CHECK(e["triangles"].get<int>() == 32 * faces);
        CHECK(e["area"].get<double>() == Approx(faces).epsilon(1e-9));
    }
}

}  // namespace

TEST_CASE("MSH 4.1 and 2.2 open in Gmsh with physical volumes = region tags, surfaces = surface tags", "[writers][gmsh]") {
    const RemeshResult& r = two_cubes();
    REQUIRE(r.report.ok());
    for (bool with_brep : {false, true})
        for (const char* v : {"4.1", "2.2"}) {
            const fs::path f = scratch(std::string("two_cubes_") + v + (with_brep ? "_brep" : "") + ".msh");
            WriteOptions w;
            w.msh_version = v;
            if (with_brep) write_remesh(f.string(), two_cubes_brep(), r, w);
            else write_volume_mesh(f.string(), r.mesh, w);
            const auto s = summary_of(f);
            CHECK(s["reader"] == "gmsh");
            check_summary(s, r);
            check_triangle_tags(f, r);
            std::ifstream in(f);
            std::stringstream text;
            text << in.rdbuf();
            // $PhysicalNames
            CHECK(text.str().find("3 1 \"left\"") != std::string::npos);
            CHECK(text.str().find("2 10 \"lo\"") != std::string::npos);
            CHECK(text.str().find("2 21 \"1|2\"") != std::string::npos);
            CHECK(text.str().find("2 23 \"2|outside\"") != std::string::npos);
        }
}

TEST_CASE("write_remesh MSH 4.1: one surface entity per TF, one volume per TR, on their physical groups", "[writers][gmsh]") {
    // The hand-built BRep has no TEs or TVs: surfaces and volumes only.
    const RemeshResult& r = two_cubes();
    const fs::path f = scratch("two_cubes_entities.msh");
    write_remesh(f.string(), two_cubes_brep(), r);
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line) && line != "$Entities") {
    }
    std::size_t np = 0, nc = 0, ns = 0, nv = 0;
    in >> np >> nc >> ns >> nv;
    CHECK(np == 0);
    CHECK(nc == 0);
    REQUIRE(ns == 11);
    CHECK(nv == 2);
    std::getline(in, line);
    for (std::size_t tf = 0; tf < ns; ++tf) {
        std::getline(in, line);
        std::istringstream e(line);
        long tag;
        double box[6];
        std::size_t nphys;
        Tag phys = 0;
        e >> tag;
        for (double& x : box) e >> x;
        e >> nphys >> phys;
        CHECK(tag == long(tf) + 1);
        CHECK(nphys == 1);
        CHECK(phys == kFaceTag[tf]);
    }
}

TEST_CASE("VTU, Medit and TetGen files read back by meshio with their tags", "[writers][meshio]") {
    const RemeshResult& r = two_cubes();
    for (const char* name : {"two_cubes.vtu", "two_cubes.mesh"}) {
        const fs::path f = scratch(name);
        write_remesh(f.string(), two_cubes_brep(), r);
        check_summary(summary_of(f), r);
    }
    check_triangle_tags(scratch("two_cubes.mesh"), r);
    {
        // VTU cell data: the tets then the triangles; region, surface_tag, face (the TF id).
        std::ifstream in(scratch("two_cubes.vtu"));
        std::stringstream text;
        text << in.rdbuf();
        auto array = [&](const std::string& name) {
            const std::string t = text.str();
            const auto at = t.find("Name=\"" + name + "\"");
            REQUIRE(at != std::string::npos);
            const auto begin = t.find('>', at) + 1, end = t.find("</DataArray>", at);
            std::istringstream a(t.substr(begin, end - begin));
            std::vector<long> v;
            for (long x; a >> x;) v.push_back(x);
            return v;
        };
        const auto region = array("region"), surface_tag = array("surface_tag"), face = array("face");
        const std::size_t nc = r.mesh.num_cells(), nf = r.mesh.num_facets();
        REQUIRE(region.size() == nc + nf);
        REQUIRE(surface_tag.size() == nc + nf);
        REQUIRE(face.size() == nc + nf);
        for (CellId c : r.mesh.cell_ids()) {
            CHECK(region[c.value] == r.mesh.cell_tag[c]);
            CHECK(face[c.value] == -1);
        }
        for (FacetId f : r.mesh.facet_ids()) {
            CHECK(face[nc + f.value] == long(r.facet_face[f].value));
            CHECK(surface_tag[nc + f.value] == kFaceTag[r.facet_face[f].value]);
        }
    }
    // TetGen: meshio reads .node + .ele (no faces), the attribute is the region tag.
    const fs::path f = scratch("two_cubes.node");
    write_remesh(f.string(), two_cubes_brep(), r);
    check_triangle_tags(scratch("two_cubes.face"), r);
    CHECK(fs::exists(scratch("two_cubes.ele")));
    CHECK(fs::exists(scratch("two_cubes.face")));
    const auto s = summary_of(f);
    REQUIRE(s["regions"].size() == 2);
    CHECK(s["regions"]["1"]["volume"].get<double>() == Approx(1.0).epsilon(1e-9));
    CHECK(s["regions"]["2"]["tets"].get<std::size_t>() == r.report.regions[1].tets);
}

TEST_CASE("unknown extensions and MSH versions are refused", "[writers][bad]") {
    const RemeshResult& r = two_cubes();
    CHECK_THROWS_AS(write_volume_mesh(scratch("x.obj").string(), r.mesh), IoError);
    WriteOptions w;
    w.msh_version = "3.0";
    CHECK_THROWS_AS(write_volume_mesh(scratch("x.msh").string(), r.mesh, w), IoError);
    CHECK_THROWS_AS(write_volume_mesh("/nonexistent-dir/x.msh", r.mesh), IoError);
    CHECK_THROWS_AS(write_poly(scratch("x.txt").string(), build_plc(test::cube_brep())), IoError);
}

TEST_CASE("a .poly and a .smesh are meshed by the tetgen program with the region tags as attributes", "[writers][poly]") {
    // Box [0,3]^3 (tag 1) around [1,2]^3 (tag 2): volumes 26 and 1.
    const Brep b = test::nested_cubes_brep();
    const Plc plc = build_plc(b);
    for (const char* name : {"nested.poly", "nested.smesh"}) {
        const fs::path f = scratch(name);
        write_poly(f.string(), plc);
        run("cd " + f.parent_path().string() + " && /usr/bin/tetgen -pAQ " + f.filename().string());
        const fs::path node = f.parent_path() / (f.stem().string() + ".1.node");
        const auto s = summary_of(node);
        REQUIRE(s["regions"].size() == 2);
        CHECK(s["regions"]["1"]["volume"].get<double>() == Approx(26.0).epsilon(1e-9));
        CHECK(s["regions"]["2"]["volume"].get<double>() == Approx(1.0).epsilon(1e-9));
    }
}

TEST_CASE("TextOut replaces a file only when the text is complete", "[writers]") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "meshbrep_text_out";
    fs::create_directories(dir);
    const std::string path = (dir / "out.txt").string();
    auto read_all = [](const std::string& p) {
        std::ifstream in(p);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    {
        meshbrep::io::TextOut out(path);
        out << "old " << 1 << '\n';
        out.save();
    }
    CHECK(read_all(path) == "old 1\n");
    {  // abandoned after more than one buffer of text (so a partial file existed): the old file stays
        meshbrep::io::TextOut out(path);
        for (int i = 0; i < 100000; ++i) out << "new line " << i << '\n';
    }
    CHECK(read_all(path) == "old 1\n");
    CHECK_FALSE(fs::exists(path + ".part"));
    {
        meshbrep::io::TextOut out(path);
        out << "new\n";
        out.save();
    }
    CHECK(read_all(path) == "new\n");
    CHECK_FALSE(fs::exists(path + ".part"));
    fs::remove_all(dir);
}
