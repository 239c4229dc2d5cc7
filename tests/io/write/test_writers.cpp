// Writers of remesh output, read back by independent readers: Gmsh's own (gmsh.open) for MSH 4.1
// and 2.2, meshio for VTU, Medit and TetGen files (tests/cli/remesh_summary.py); and a .poly /
// .smesh meshed by the `tetgen` program into tets whose attributes are the region tags.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "meshbrep/errors.hpp"
#include "meshbrep/remesh.hpp"
#include "meshbrep/write.hpp"
#include "io/write/text_out.hpp"
#include "remesh_fixtures.hpp"

using namespace meshbrep;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("meshbrep_test_writers_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d / name;
}

std::string run(const std::string& cmd) {
    std::string out;
    std::FILE* p = ::popen(cmd.c_str(), "r");
    REQUIRE(p != nullptr);
    char buf[4096];
    std::size_t k;
    while ((k = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
    const int status = ::pclose(p);
    INFO(cmd << "\n" << out);
    REQUIRE(status == 0);
    return out;
}

nlohmann::json summary_of(const fs::path& file) {
    const std::string script = std::string(MESHBREP_SOURCE_DIR) + "/tests/cli/remesh_summary.py";
    return nlohmann::json::parse(run(std::string(MESHBREP_PYTHON) + " " + script + " " + file.string()));
}

// Two unit cubes, tags 1 and 2, sides cut 4 x 4, remeshed with a volume bound.
const RemeshResult& two_cubes() {
    static const RemeshResult r = [] {
        RemeshOptions o;
        o.plc.max_volume = 0.01;
        RemeshResult res = remesh(test::two_cubes_brep(4), o);
        res.mesh.region_names = {{1, "left"}, {2, "right"}};
        return res;
    }();
    return r;
}

void check_summary(const nlohmann::json& s, const RemeshResult& r) {
    REQUIRE(s["regions"].size() == 2);
    for (const auto& rr : r.report.regions) {
        const auto& e = s["regions"][std::to_string(int(rr.attribute))];
        CHECK(e["tets"].get<std::size_t>() == rr.tets);
        CHECK(e["volume"].get<double>() == Approx(1.0).epsilon(1e-9));
        CHECK(e["negative"].get<int>() == 0);
    }
    // 11 TFs, each a unit square: physical surface tag = TF id + 1.
    REQUIRE(s["surfaces"].size() == 11);
    for (int tf = 0; tf < 11; ++tf) {
        const auto& e = s["surfaces"][std::to_string(tf + 1)];
        CHECK(e["triangles"].get<int>() == 32);
        CHECK(e["area"].get<double>() == Approx(1.0).epsilon(1e-9));
    }
}

}  // namespace

TEST_CASE("MSH 4.1 and 2.2 open in Gmsh with physical volumes = region tags, surfaces = TF + 1", "[writers][gmsh]") {
    const RemeshResult& r = two_cubes();
    REQUIRE(r.report.ok());
    for (const char* v : {"4.1", "2.2"}) {
        const fs::path f = scratch(std::string("two_cubes_") + v + ".msh");
        WriteOptions w;
        w.msh_version = v;
        write_volume_mesh(f.string(), r.mesh, w);
        const auto s = summary_of(f);
        CHECK(s["reader"] == "gmsh");
        check_summary(s, r);
        std::ifstream in(f);
        std::stringstream text;
        text << in.rdbuf();
        CHECK(text.str().find("3 1 \"left\"") != std::string::npos);  // $PhysicalNames
    }
}

TEST_CASE("VTU, Medit and TetGen files read back by meshio with their tags", "[writers][meshio]") {
    const RemeshResult& r = two_cubes();
    for (const char* name : {"two_cubes.vtu", "two_cubes.mesh"}) {
        const fs::path f = scratch(name);
        write_volume_mesh(f.string(), r.mesh);
        check_summary(summary_of(f), r);
    }
    // TetGen: meshio reads .node + .ele (no faces), the attribute is the region tag.
    const fs::path f = scratch("two_cubes.node");
    write_volume_mesh(f.string(), r.mesh);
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
