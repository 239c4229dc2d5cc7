// Shells and regions of real surfaces (tests/data/surface, provenance in SOURCES.md) through the
// whole surface path (read_mesh, extract_soup): nested spheres, disjoint bodies, embedded sheets, a
// Klein bottle and an open terrain.
#include <catch2/catch.hpp>

#include "meshbrep/regions.hpp"
#include "meshbrep/shell_checks.hpp"
#include "meshbrep/surface_shells.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/read.hpp"
#include "shell_fixtures.hpp"

using namespace meshbrep;
using namespace shells_test;

namespace {

const std::string data = std::string(MESHBREP_TEST_DATA) + "/surface/";

struct Outcome {
    Brep brep;
    SurfaceRegionsReport report;
};

PolygonSoup load(const std::string& name) {
    return std::get<PolygonSoup>(read_mesh(data + name).mesh);
}

// The soup's triangle list as a fixture Soup (for scrambling), and back.
Soup as_fixture(const PolygonSoup& p) {
    Soup s;
    for (const Point& x : p.points) s.points.push_back(x);
    for (std::uint32_t i = 0; i < p.polygons.size(); ++i) {
        auto c = p.polygons[PolygonId(i)];
        for (std::size_t j = 1; j + 1 < c.size(); ++j) s.tris.push_back({c[0].value, c[j].value, c[j + 1].value});
    }
    return s;
}
PolygonSoup as_soup(const Soup& s) {
    PolygonSoup p;
    for (const Point& x : s.points) p.points.push_back(x);
    for (const auto& t : s.tris)
        p.polygons.push_row(std::array<MeshVertexId, 3>{MeshVertexId(t[0]), MeshVertexId(t[1]), MeshVertexId(t[2])});
    return p;
}

// extract_soup, then the regions again with the report (deterministic: the same tables).
Outcome run(const PolygonSoup& soup, ShellOptions o = {}) {
    ExtractOptions options;
    options.group_levels = o.group_levels;
    auto result = extract_soup(soup, options);
    REQUIRE(result.verify.ok());
    Outcome out{result.brep, {}};
    out.report = make_regions_from_surface_reported(out.brep, o);
    CHECK(out.brep.num_shells() == result.brep.num_shells());
    CHECK(out.brep.region_volume == result.brep.region_volume);
    return out;
}
PolygonSoup concat(PolygonSoup a, const PolygonSoup& b) {
    const auto base = static_cast<std::uint32_t>(a.points.size());
    for (const Point& x : b.points) a.points.push_back(x);
    for (std::uint32_t i = 0; i < b.polygons.size(); ++i) {
        for (MeshVertexId v : b.polygons[PolygonId(i)]) a.polygons.push_item(MeshVertexId(v.value + base));
        a.polygons.close_row();
    }
    return a;
}

std::vector<double> sorted_volumes(const Brep& b) {
    std::vector<double> v(b.region_volume.begin(), b.region_volume.end());
    std::sort(v.begin(), v.end());
    return v;
}

}  // namespace

TEST_CASE("t5: a truncated cube with 5 spherical inclusions gives 6 regions", "[shells][real]") {
    // 6 closed components, 2 sides each = 12 shells; the outer side of the cube bounds the outside
    // (no TS): 11 TS. The cube's region has its own shell and the 5 spheres' outer sides (voids).
    auto o = run(load("t5_surfaces.stl"));
    CHECK(o.report.shells_found == 12);
    CHECK(o.report.outside_shells == 1);
    CHECK(o.brep.num_shells() == 11);
    REQUIRE(o.brep.num_regions() == 6);
    // volumes of the same model's tets in vol-tet/t5.msh (meshio), per physical volume
    auto v = sorted_volumes(o.brep);
    const double spheres[5] = {0.002722182276404718, 0.0027256371959765947, 0.0027258101333833607,
                               0.002728004665086853, 0.0027286514022890874};
    for (int i = 0; i < 5; ++i) CHECK(v[i] == Approx(spheres[i]).epsilon(1e-6));
    CHECK(v[5] == Approx(0.8613697143268595).epsilon(1e-6));
    int six = 0;
    for (std::uint32_t r = 0; r < 6; ++r) six += o.brep.region_shells.row_size(RegionId(r)) == 6;
    CHECK(six == 1);
    for (const auto& c : o.brep.shell_checks) {
        CHECK(c.closed);
        CHECK(c.orientable);
        CHECK(c.genus == 0);
    }
    auto g = run(load("t5_surfaces.stl"), {.group_levels = true});
    CHECK(g.brep.num_regions() == 2);  // the cube; the 5 inclusions on one level
}

TEST_CASE("abc5: 10 disjoint closed bodies give 10 regions", "[shells][real]") {
    auto o = run(load("abc5.stl"));
    CHECK(o.report.shells_found == 20);
    CHECK(o.report.outside_shells == 10);
    CHECK(o.brep.num_shells() == 10);
    CHECK(o.brep.num_regions() == 10);
    for (double v : o.brep.region_volume) CHECK(v > 0);
    for (const auto& c : o.brep.shell_checks) CHECK(c.genus == 0);
    auto g = run(load("abc5.stl"), {.group_levels = true});
    CHECK(g.brep.num_regions() == 1);
}

TEST_CASE("horizons inside their domain box: two sheets in one region", "[shells][real]") {
    // The horizons lie strictly inside the box (their bounding box is inside it) and share no mesh
    // edge with it: they do not split it, they are two open shells of the box's region.
    auto o = run(concat(load("horizons-domain.off"), load("horizons.off")));
    CHECK(o.report.shells_found == 4);
    CHECK(o.report.outside_shells == 1);
    REQUIRE(o.brep.num_regions() == 1);
    CHECK(o.brep.num_shells() == 3);
    const double box = (0.79704321809070222 + 1.1855500570497703) * (0.47597074519009164 + 0.076163891881438378) *
                       (1.0953134363531141 + 0.8013403915768772);
    CHECK(o.brep.region_volume[RegionId(0)] == Approx(box));
    int open = 0;
    for (const auto& c : o.brep.shell_checks) open += !c.closed;
    CHECK(open == 2);
}

TEST_CASE("kleine: a closed non-orientable surface bounds no region and is reported", "[shells][real]") {
    auto o = run(load("kleine.ply"));
    CHECK(o.report.non_orientable >= 1);
    CHECK(o.brep.num_shells() == 0);
    CHECK(o.brep.num_regions() == 0);
    CHECK_FALSE(o.report.notes.empty());
}

TEST_CASE("terrain: an open sheet is one face and no region", "[shells][real]") {
    auto o = run(load("terrain_stl_data.stl"));
    CHECK(o.report.shells_found == 1);
    CHECK(o.report.free_sheets == 1);
    CHECK(o.brep.num_shells() == 0);
    CHECK(o.brep.num_regions() == 0);
}

TEST_CASE("real surfaces: same regions for any triangle order and orientation", "[shells][real][property]") {
    for (const char* name : {"t5_surfaces.stl", "abc5.stl"}) {
        Soup s = as_fixture(load(name));
        auto ref = run(as_soup(s));
        for (unsigned seed : {7u, 8u}) {
            std::vector<std::uint32_t> perm;
            std::vector<char> flip;
            auto o = run(as_soup(scrambled(s, seed, perm, flip)));
            INFO(name << " seed " << seed);
            CHECK(o.brep.num_shells() == ref.brep.num_shells());
            CHECK(o.brep.num_regions() == ref.brep.num_regions());
            auto a = sorted_volumes(o.brep), b = sorted_volumes(ref.brep);
            REQUIRE(a.size() == b.size());
            for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] == Approx(b[i]));
        }
    }
}

// Timing of the stages of this area on a big input (hidden; run with
// MESHBREP_SHELLS_BENCH=FILE.stl test_shells_real "[.bench]").
#include <cstdlib>

#include "util/stopwatch.hpp"

TEST_CASE("bench: shells and regions of a big closed surface", "[.bench]") {
    const char* path = std::getenv("MESHBREP_SHELLS_BENCH");
    if (!path) return;
    const double c0 = cpu_now();
    auto input = read_mesh(path);
    auto result = extract_soup(std::get<PolygonSoup>(input.mesh));
    const double cpu = cpu_now() - c0;
    std::string stages;
    double total = input.report.seconds;
    for (const auto& t : result.timings) stages += t.stage + " " + std::to_string(t.seconds) + " s, ", total += t.seconds;
    Brep b = result.brep;
    auto report = make_regions_from_surface_reported(b);
    WARN("triangles " << b.mesh.num_triangles() << ": read " << input.report.seconds << " s, " << stages
                      << "total " << total << " s wall, " << cpu << " s CPU; regions again, CPU: MAKE_TS_G " << report.seconds_shells
                      << " + containment " << report.seconds_containment << " + types/regions/volumes "
                      << report.seconds_regions << " + check_shells " << report.seconds_checks << " ("
                      << report.ray_recasts << " recasts); shells found " << report.shells_found << " ts "
                      << b.num_shells() << " tr " << b.num_regions());
}
