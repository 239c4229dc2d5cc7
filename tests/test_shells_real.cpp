// Shells and regions of real surfaces (tests/data/shells, provenance in SOURCES.md): nested
// spheres, disjoint bodies, embedded sheets, a Klein bottle and an open terrain.
#include <catch2/catch.hpp>

#include "meshbrep/regions.hpp"
#include "meshbrep/shell_checks.hpp"
#include "meshbrep/surface_shells.hpp"
#include "shell_loaders.hpp"

using namespace meshbrep;
using namespace shells_test;

namespace {

const std::string data = std::string(MESHBREP_TEST_DATA) + "/shells/";

struct Outcome {
    Brep brep;
    SurfaceRegionsReport report;
};

Outcome run(const Soup& s, ShellOptions o = {}) {
    Outcome out{brep_of(s), {}};
    out.report = make_regions_from_surface_reported(out.brep, o);
    return out;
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
    auto o = run(read_stl(data + "t5_surfaces.stl"));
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
    auto g = run(read_stl(data + "t5_surfaces.stl"), {.group_levels = true});
    CHECK(g.brep.num_regions() == 2);  // the cube; the 5 inclusions on one level
}

TEST_CASE("abc5: 10 disjoint closed bodies give 10 regions", "[shells][real]") {
    auto o = run(read_stl(data + "abc5.stl"));
    CHECK(o.report.shells_found == 20);
    CHECK(o.report.outside_shells == 10);
    CHECK(o.brep.num_shells() == 10);
    CHECK(o.brep.num_regions() == 10);
    for (double v : o.brep.region_volume) CHECK(v > 0);
    for (const auto& c : o.brep.shell_checks) CHECK(c.genus == 0);
    auto g = run(read_stl(data + "abc5.stl"), {.group_levels = true});
    CHECK(g.brep.num_regions() == 1);
}

TEST_CASE("horizons inside their domain box: two sheets in one region", "[shells][real]") {
    // The horizons lie strictly inside the box (their bounding box is inside it) and share no mesh
    // edge with it: they do not split it, they are two open shells of the box's region.
    Soup h = read_off(data + "horizons-domain.off");
    h.add(read_off(data + "horizons.off"));
    auto o = run(h);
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
    auto o = run(read_ply(data + "kleine.ply"));
    CHECK(o.report.non_orientable >= 1);
    CHECK(o.brep.num_shells() == 0);
    CHECK(o.brep.num_regions() == 0);
    CHECK_FALSE(o.report.notes.empty());
}

TEST_CASE("terrain: an open sheet is one face and no region", "[shells][real]") {
    auto o = run(read_stl(data + "terrain_stl_data.stl"));
    CHECK(o.report.shells_found == 1);
    CHECK(o.report.free_sheets == 1);
    CHECK(o.brep.num_shells() == 0);
    CHECK(o.brep.num_regions() == 0);
}

TEST_CASE("real surfaces: same regions for any triangle order and orientation", "[shells][real][property]") {
    for (const char* name : {"t5_surfaces.stl", "abc5.stl"}) {
        Soup s = read_stl(data + name);
        auto ref = run(s);
        for (unsigned seed : {7u, 8u}) {
            std::vector<std::uint32_t> perm;
            std::vector<char> flip;
            auto o = run(scrambled(s, seed, perm, flip));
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
#include <ctime>
#include <cstdlib>

TEST_CASE("bench: shells and regions of a big closed surface", "[.bench]") {
    const char* path = std::getenv("MESHBREP_SHELLS_BENCH");
    if (!path) return;
    struct clock {  // CPU time: the machine is shared
        static std::clock_t now() { return std::clock(); }
    };
    auto t0 = clock::now();
    Soup s = read_stl(path);
    auto t1 = clock::now();
    Brep b = brep_of(s);
    auto t2 = clock::now();
    Brep b2 = b;
    auto t3 = clock::now();
    auto shells = make_shells_from_surface(b2);
    auto t4 = clock::now();
    auto report = make_regions_from_surface_reported(b);
    auto t5 = clock::now();
    auto sec = [](std::clock_t a, std::clock_t z) { return double(z - a) / CLOCKS_PER_SEC; };
    WARN("triangles " << b.mesh.num_triangles() << " read+weld " << sec(t0, t1) << " s, edges+orient+faces "
                      << sec(t1, t2) << " s, MAKE_TS_G alone " << sec(t3, t4) << " s, make_regions_from_surface "
                      << sec(t4, t5) << " s = shells " << report.seconds_shells << " + containment "
                      << report.seconds_containment << " + types/regions/volumes " << report.seconds_regions
                      << " + check_shells " << report.seconds_checks << " (" << report.ray_recasts
                      << " recasts); shells " << shells.uses.size() << " ts " << b.num_shells() << " tr "
                      << b.num_regions());
}
