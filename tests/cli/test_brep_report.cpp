// The §10.4 summary box of `meshbrep info` on a hand-made BRep: a cube with a void.
#include <catch2/catch.hpp>

#include <sstream>

#include "cli/brep_report.hpp"
#include "meshbrep/regions.hpp"
#include "test_volume_meshes.hpp"

using namespace meshbrep;

TEST_CASE("the summary box names totals, limits, orientability and each shell's invariants", "[report]") {
    auto vb = extract_boundary(test::hex_block(
        test::Grid{3, 3, 3}, [](int i, int j, int k) { return i == 1 && j == 1 && k == 1 ? test::kHole : 100; }));
    ExtractResult result;
    result.brep = test::brep_one_face_per_triangle(vb);
    make_regions_known(result.brep, vb.region_tag, vb.region_volume);
    std::ostringstream out;
    ExtractOptions options;
    options.crease_deg = 60;
    cli::write_brep_report(out, "cube-with-void", result, options);
    const std::string s = out.str();
    INFO(s);
    CHECK(s.find("TOPOLOGICAL DATA STRUCTURE for cube-with-void:") != std::string::npos);
    CHECK(s.find("Totals: #tv 0, #te 0, #tl 0, #tf 120, #ts 2, #tr 1\n") != std::string::npos);
    CHECK(s.find("Limits: crease angle = 60, corner angle = 45\n") != std::string::npos);
    CHECK(s.find("Mesh is orientable\n") != std::string::npos);
    CHECK(s.find("TR 0: tag 100, volume 26 (from its shells 26), TS (0 1)\n") != std::string::npos);
    CHECK(s.find("TS 1 (bounds TR 0)\nTS is closed.\n") != std::string::npos);
    CHECK(s.find("Euler characteristic, chi: 2") != std::string::npos);
    CHECK(s.find("Genus [= (2 - chi - b) / 2]: 0\n") != std::string::npos);
    CHECK(s.find("Verified: ok\n") != std::string::npos);
}
