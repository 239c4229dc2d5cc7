// remesh with the surface refined by TetGen (RemeshOptions::refine_surface) on curved TFs: the
// boundary triangles are only split, never merged and retriangulated, so every region keeps its
// BRep volume and every TF its area to rounding; and the tolerances are rounding, not slack: a
// boundary moved by far less than the mesh's size is caught.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "meshbrep/extract.hpp"
#include "meshbrep/features.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/remesh.hpp"
#include "remesh_fixtures.hpp"

using namespace meshbrep;
using meshbrep::test::problems;

namespace {

VolumeMesh volume(const std::string& rel) {
    MeshInput in = read_mesh(std::string(MESHBREP_TEST_DATA) + "/" + rel);
    REQUIRE(in.is_volume());
    return std::get<VolumeMesh>(std::move(in.mesh));
}

void check_refined(const Brep& b) {
    RemeshOptions o;
    o.refine_surface = true;
    o.quality = 1.5;
    const RemeshResult r = remesh(b, o);
    INFO(problems(r.report));
    REQUIRE(r.report.ok());
    CHECK(r.report.switches.find('M') != std::string::npos);
    CHECK(r.mesh.num_facets() > b.mesh.num_triangles());  // TetGen did split boundary triangles
    for (const RegionReport& rr : r.report.regions)
        CHECK(std::abs(rr.volume - rr.brep_volume) <= 1e-10 * rr.brep_volume);
}

}  // namespace

TEST_CASE("refine on t5's curved interfaces keeps every region's volume and TF's area", "[remesh][refine]") {
    // Five small cylinders in a box: their interfaces are bent by fractions of a degree from one
    // triangle to the next, which TetGen would merge into one facet and retriangulate without M.
    const ExtractResult e = extract_volume(volume("volume/t5.msh"));
    REQUIRE(e.verify.ok());
    check_refined(e.brep);
}

TEST_CASE("refine on the twisted two cubes with their features lent", "[remesh][refine]") {
    VolumeMesh in = volume("loop/two_cubes_twisted/input.msh");
    lend_features(in, "input.msh", volume("loop/two_cubes_twisted/reference.msh"), "reference.msh", {});
    const ExtractResult e = extract_volume(in);
    REQUIRE(e.verify.ok());
    REQUIRE(e.brep.num_faces() == 11);
    check_refined(e.brep);
}

TEST_CASE("a boundary point moved by 1e-9 of the size fails the volume and area checks", "[remesh][refine]") {
    //   the cube [0,1]^3 kept; then one corner of its output moved along the diagonal by 1e-9:
    //   the tets' volume changes by some 1e-10, far above rounding (some 1e-15) yet far below the
    //   old fixed 1e-7 relative tolerance of refine.
    const Brep b = test::cube_brep();
    RemeshOptions o;
    RemeshResult r = remesh(b, o);
    REQUIRE(r.report.ok());
    const Plc plc = build_plc(b, o.plc);
    Point& p = r.mesh.points.raw()[0];
    for (double& x : p) x += (x > 0.5 ? 1 : -1) * 1e-9;
    r.report = {};
    verify_remesh(b, plc, false, r);
    INFO(problems(r.report));
    CHECK(!r.report.ok());
    bool volume = false, area = false;
    for (const auto& s : r.report.problems) {
        volume = volume || s.find("differs from the BRep's") != std::string::npos;
        area = area || s.find("not covered exactly") != std::string::npos;
    }
    CHECK(volume);
    CHECK(area);
}
