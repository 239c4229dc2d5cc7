// The volume front end on real tagged meshes of tests/data (expected counts from their SOURCES.md):
// boundary and interface MFs, regions, shells per region (MAKE_TR / MAKE_TS with one TF per MF),
// closed genus-0 inclusion shells, and the region volumes from the cells against the shells.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "meshbrep/boundary.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/regions.hpp"
#include "meshbrep/shell_checks.hpp"
#include "test_volume_meshes.hpp"

using namespace meshbrep;

namespace {

struct Volume {
    VolumeBoundary boundary;
    Brep brep;
};

Volume load(const std::string& rel) {
    MeshInput in = read_mesh(std::string(MESHBREP_TEST_DATA) + "/" + rel);
    REQUIRE(in.is_volume());
    Volume v{extract_boundary(std::get<VolumeMesh>(in.mesh)), {}};
    v.brep = test::brep_one_face_per_triangle(v.boundary);
    make_regions_known(v.brep, v.boundary.region_tag, v.boundary.region_volume);
    return v;
}

// Every shell closed and orientable, every region's volume from its cells equal to the one its
// shells enclose.
void check_consistent(const Volume& v) {
    const Brep& b = v.brep;
    for (const auto& c : b.shell_checks) {
        CHECK(c.closed);
        CHECK(c.orientable);
        CHECK(c.components == 1);
        CHECK(c.boundary_loops == 0);
    }
    for (std::uint32_t r = 0; r < b.num_regions(); ++r)
        CHECK(region_volume_from_shells(b, RegionId(r)) == Approx(b.region_volume[RegionId(r)]).epsilon(1e-9));
    CHECK(v.boundary.report.inverted_cells == 0);
    CHECK(v.boundary.report.hanging_nodes == 0);
}

// Regions by tag: tag -> number of shells of each region with that tag.
std::multimap<Tag, std::size_t> shells_by_tag(const Brep& b) {
    std::multimap<Tag, std::size_t> m;
    for (std::uint32_t r = 0; r < b.num_regions(); ++r) m.emplace(b.region_tag[RegionId(r)], b.region_shells.row_size(RegionId(r)));
    return m;
}

}  // namespace

TEST_CASE("nested_cubes.msh: 84 interface triangles, the inner cube a closed inclusion shell", "[volume][real]") {
    auto v = load("volume/nested_cubes.msh");
    CHECK(v.boundary.report.interface_faces == 84);
    CHECK(v.boundary.report.boundary_faces == 240 - 84);
    CHECK(v.boundary.report.unmatched_facets == 0);  // its 240 physical triangles are all on the surface
    CHECK(shells_by_tag(v.brep) == std::multimap<Tag, std::size_t>{{1, 2}, {2, 1}});
    check_consistent(v);
    for (const auto& c : v.brep.shell_checks) CHECK(c.genus == 0);
}

TEST_CASE("t5.msh and t5.vtu: identical surfaces, 6 regions, 5 closed genus-0 inclusion shells", "[volume][real]") {
    auto a = load("volume/t5.msh");
    auto b = load("volume/t5.vtu");
    CHECK(a.boundary.surface.triangles == b.boundary.surface.triangles);
    // meshio wrote the VTU's coordinates with fewer digits
    REQUIRE(a.boundary.surface.points.size() == b.boundary.surface.points.size());
    double worst = 0;
    for (std::uint32_t i = 0; i < a.boundary.surface.points.size(); ++i)
        for (int d = 0; d < 3; ++d)
            worst = std::max(worst, std::abs(a.boundary.surface.points[MeshVertexId(i)][d] -
                                             b.boundary.surface.points[MeshVertexId(i)][d]));
    CHECK(worst < 1e-9);
    CHECK(a.boundary.surface.triangle_regions == b.boundary.surface.triangle_regions);
    CHECK(a.brep.shell_uses == b.brep.shell_uses);
    CHECK(a.brep.region_tag == b.brep.region_tag);
    CHECK(shells_by_tag(a.brep) ==
          std::multimap<Tag, std::size_t>{{1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 1}, {10, 6}});
    check_consistent(a);
    for (const auto& c : a.brep.shell_checks) CHECK(c.genus == 0);
}

TEST_CASE("indheat.msh: coil and tube inside air, 3 regions, tagged skin triangles all matched", "[volume][real]") {
    auto v = load("volume/indheat.msh");
    REQUIRE(v.brep.num_regions() == 3);
    std::vector<Tag> tags(v.brep.region_tag.begin(), v.brep.region_tag.end());
    std::sort(tags.begin(), tags.end());
    CHECK(tags == std::vector<Tag>{1000, 1001, 1002});
    CHECK(v.boundary.report.unmatched_facets == 0);
    CHECK(v.boundary.surface.num_triangles() == 7102);
    check_consistent(v);
}

TEST_CASE("compsolid.mesh: a partial (T-junction) interface of 128 triangles", "[volume][real]") {
    auto v = load("volume/compsolid.mesh");
    CHECK(v.boundary.report.interface_faces == 128);
    CHECK(shells_by_tag(v.brep) == std::multimap<Tag, std::size_t>{{1, 1}, {2, 1}});
    check_consistent(v);
}

TEST_CASE("beam-tet.mesh and beam-tet.vtk give the same surface; beam-hex splits its quads", "[volume][real]") {
    auto mfem = load("volume/beam-tet.mesh");
    auto vtk = load("volume/beam-tet.vtk");
    CHECK(mfem.boundary.surface.triangles == vtk.boundary.surface.triangles);
    CHECK(mfem.boundary.surface.triangle_regions == vtk.boundary.surface.triangle_regions);
    CHECK(mfem.boundary.report.boundary_faces == 68);  // the file's 68 boundary triangles
    CHECK(mfem.boundary.report.unmatched_facets == 0);
    CHECK(mfem.boundary.surface.has_surface_tags());
    check_consistent(mfem);
    auto hex = load("volume/beam-hex.mesh");
    CHECK(hex.boundary.report.boundary_faces == 2 * 34);  // 34 boundary quads
    CHECK(hex.boundary.report.interface_faces == 2);      // one quad between the 4 + 4 hexes
    CHECK(hex.brep.region_volume[RegionId(0)] == Approx(4).epsilon(1e-12));
    check_consistent(hex);
}

TEST_CASE("mixed cells: fichera-mixed.mesh (volume 7) and pripyrtet.msh", "[volume][real]") {
    auto f = load("volume/fichera-mixed.mesh");
    CHECK(f.boundary.report.boundary_faces == 2 * 18 + 12);
    CHECK(f.brep.region_volume[RegionId(0)] == Approx(7).epsilon(1e-12));  // 2x2x2 cube minus an octant
    check_consistent(f);
    auto p = load("volume/pripyrtet.msh");
    CHECK(p.boundary.report.boundary_faces == 114 + 2 * 36);
    CHECK(p.boundary.report.unmatched_facets == 0);
    check_consistent(p);
}

TEST_CASE("as1-tu-203 assembly: 18 parts touching without shared faces are 18 regions of one shell",
          "[volume][real]") {
    auto v = load("volume/as1-tu-203_assembly.msh");
    CHECK(v.brep.num_regions() == 18);
    CHECK(v.brep.num_shells() == 18);
    CHECK(v.boundary.report.interface_faces == 0);
    check_consistent(v);
}

TEST_CASE("3d_test_cube_two_materials.inp: 8 unit hexes, 5 + 3, meeting on 5 quads", "[volume][real]") {
    // EB1: the 4 hexes of x < 0 and (x > 0, y < 0, z > 0); EB2: the other 3 of x > 0. Interfaces:
    // 3 quads on x = 0, one on z = 0 and one on y = 0 around EB1's fifth hex.
    auto v = load("volume/3d_test_cube_two_materials.inp");
    CHECK(v.boundary.report.boundary_faces == 2 * 24);
    CHECK(v.boundary.report.interface_faces == 2 * 5);
    CHECK(shells_by_tag(v.brep).size() == 2);
    std::vector<double> vols(v.brep.region_volume.begin(), v.brep.region_volume.end());
    std::sort(vols.begin(), vols.end());
    CHECK(vols[0] == Approx(3).epsilon(1e-12));
    CHECK(vols[1] == Approx(5).epsilon(1e-12));
    check_consistent(v);
}

TEST_CASE("TetGen example.1 (.node/.ele and its MSH copy): the same regions 10 and 20", "[volume][real]") {
    auto a = load("volume/example.1.ele");
    auto b = load("volume/example.1.msh");
    CHECK(a.boundary.surface.triangles == b.boundary.surface.triangles);
    CHECK(a.brep.shell_uses == b.brep.shell_uses);
    std::vector<Tag> tags(a.brep.region_tag.begin(), a.brep.region_tag.end());
    std::sort(tags.begin(), tags.end());
    CHECK(tags == std::vector<Tag>{10, 20});
    CHECK(a.boundary.report.unmatched_facets == 0);  // every .face triangle is on the surface
    check_consistent(a);
}
