// remesh's guards: option values TetGen cannot meet are refused before it runs, the tet limit
// (max_tets) is enforced before TetGen (volume bounds), during it (the child's memory) and after
// it (the count), unknown region tags are named, and a void a surface encloses is pointed out.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/remesh.hpp"
#include "remesh_fixtures.hpp"

using namespace meshbrep;
using Catch::Matchers::Contains;

namespace {

std::string invalid_input_of(const Brep& b, const RemeshOptions& o) {
    try {
        remesh(b, o);
    } catch (const InvalidInput& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("quality below 1.0, NaN or negative, and bad volumes are refused before TetGen", "[remesh][guards]") {
    const Brep b = test::cube_brep();
    RemeshOptions o;
    CHECK(remesh_options_problem(o).empty());
    o.quality = 1.0;
    CHECK(remesh_options_problem(o).empty());
    for (double q : {0.5, 0.999, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        o.quality = q;
        INFO(q);
        CHECK_THAT(remesh_options_problem(o), Contains("--quality") && Contains("at least 1.0"));
        // Refused at once: TetGen would run for minutes at 0.5.
        const auto t0 = std::chrono::steady_clock::now();
        CHECK_THAT(invalid_input_of(b, o), Contains("--quality"));
        CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
    }
    o.quality = 0;
    for (double v : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        o.plc.max_volume = v;
        CHECK_THAT(invalid_input_of(b, o), Contains("--max-volume") && Contains("positive and finite"));
    }
    o.plc.max_volume = 0;  // none
    CHECK(remesh_options_problem(o).empty());
    o.plc.region_max_volume = {{7, std::nan("")}};
    CHECK_THAT(invalid_input_of(b, o), Contains("--region-max-volume") && Contains("tag 7"));
}

TEST_CASE("the tet limit: default from the memory, budget growing with it", "[remesh][guards]") {
    CHECK(default_max_tets() >= 1000);
    CHECK(tetgen_memory_budget(1000, 12) >= kTetgenBaseBytes + 1000 * kTetgenBytesPerTet);
    CHECK(tetgen_memory_budget(2000000, 12) > tetgen_memory_budget(1000000, 12));
    const RemeshResult r = remesh(test::cube_brep());
    CHECK(double(r.report.max_tets) == Approx(double(default_max_tets())).epsilon(0.2));  // memory moves
    CHECK(r.report.tetgen_resident > 0);
}

TEST_CASE("max_tets before TetGen: the volume bounds already need more tets", "[remesh][guards]") {
    RemeshOptions o;
    o.plc.max_volume = 1e-6;  // the unit cube: at least 1e6 tets
    o.max_tets = 1000;
    const auto t0 = std::chrono::steady_clock::now();
    const std::string what = invalid_input_of(test::cube_brep(), o);
    CHECK_THAT(what, Contains("at least 1000000 tets") && Contains("--max-tets 1000 allows"));
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
    // The same bound per region.
    RemeshOptions per_region;
    per_region.plc.region_max_volume = {{2, 1e-5}};
    per_region.max_tets = 50000;
    CHECK_THAT(invalid_input_of(test::two_cubes_brep(), per_region), Contains("at least 100000 tets"));
    // A bound that fits goes through.
    o.plc.max_volume = 0.01;
    o.max_tets = 100000;
    CHECK(remesh(test::cube_brep(), o).report.ok());
}

TEST_CASE("max_tets during TetGen: a runaway run ends at its memory limit", "[remesh][guards][tetgen]") {
    // The raw switch hides the volume bound from the estimate: TetGen would make some 1e7 tets
    // (gigabytes) and runs into the address-space limit of 1000 tets instead.
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer's shadow memory is address space the child's RLIMIT_AS budget cannot
    // account for: under it the limit does not stop TetGen (a known limit of the guard).
    WARN("skipped under AddressSanitizer: RLIMIT_AS does not bound an instrumented process");
    return;
#endif
    RemeshOptions o;
    o.refine_surface = true;  // TetGen may split the 12 boundary triangles too
    o.tetgen = "a1e-7";
    o.max_tets = 1000;
    try {
        remesh(test::cube_brep(), o);
        FAIL("no error");
    } catch (const TetgenError& e) {
        CHECK(e.code() == 1);
        CHECK_THAT(std::string(e.what()), Contains("TetGen needed more memory than --max-tets 1000 allows (about ") &&
                                              Contains("GB); raise --max-tets or coarsen the sizes"));
    }
}

TEST_CASE("max_tets after TetGen: a result with more tets is refused", "[remesh][guards][tetgen]") {
    RemeshOptions o;
    o.refine_surface = true;
    o.tetgen = "a0.001";  // some 2000+ tets: within the memory limit's base, beyond the count
    o.max_tets = 100;
    CHECK_THAT(invalid_input_of(test::cube_brep(), o),
               Contains("TetGen made ") && Contains("tets, more than --max-tets 100 allows"));
}

TEST_CASE("unknown region tags are named with the tags there are", "[remesh][guards][plc]") {
    const Brep b = test::two_cubes_brep();
    PlcOptions o;
    o.only_regions = {99};
    CHECK(region_tags_problem(b, o) == "--only-regions: no region has tag 99 (the regions' tags: 1, 2)");
    CHECK_THROWS_WITH(build_plc(b, o), Contains("--only-regions: no region has tag 99"));
    o.only_regions = {};
    o.skip_regions = {3};
    CHECK_THAT(region_tags_problem(b, o), Contains("--skip-regions: no region has tag 3"));
    o.skip_regions = {2};
    o.region_max_volume = {{5, 0.1}};
    CHECK_THAT(region_tags_problem(b, o), Contains("--region-max-volume: no region has tag 5"));
    o.region_max_volume = {{1, 0.1}};
    CHECK(region_tags_problem(b, o).empty());
}

TEST_CASE("a void a surface encloses is named, with the tag to skip", "[remesh][guards]") {
    ReadOptions ro;
    MeshInput in = read_mesh(std::string(MESHBREP_TEST_DATA) + "/cad-truth/box_with_void/surface.stl", ro);
    const ExtractResult ex = extract_soup(std::get<PolygonSoup>(in.mesh), ExtractOptions{});
    REQUIRE(ex.brep.num_regions() == 2);
    // The untagged regions' tags are their ids + 1.
    PlcOptions unknown;
    unknown.skip_regions = {3};
    CHECK_THAT(region_tags_problem(ex.brep, unknown), Contains("the input has no region tags, so a region's tag is its id + 1"));
    const RemeshResult r = remesh(ex.brep);
    std::string notes;
    for (const auto& n : r.report.notes) notes += n + "\n";
    INFO(notes);
    // Which TR is the void depends on the shell ids; its note names its tag.
    const RegionId inner = r.report.regions[0].brep_volume < r.report.regions[1].brep_volume ? RegionId(0) : RegionId(1);
    const std::string tag = std::to_string(inner.value + 1);
    CHECK_THAT(notes, Contains("region " + std::to_string(inner.value) + " (tag " + tag) &&
                          Contains("leave it out with --skip-regions " + tag));
    RemeshOptions skip;
    skip.plc.skip_regions = {Tag(inner.value + 1)};
    const RemeshResult s = remesh(ex.brep, skip);
    REQUIRE(s.report.ok());
    REQUIRE(s.report.regions.size() == 1);
    CHECK(s.report.notes.size() < r.report.notes.size());
}
