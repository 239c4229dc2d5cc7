// The conservation checks catch what they are for: each balance, broken on purpose in an
// otherwise good extraction, becomes a "conservation: ..." verifier problem naming the numbers.
#include <catch2/catch.hpp>

#include "robust_support.hpp"
#include "soup_builder.hpp"
#include "test_volume_meshes.hpp"

using namespace meshbrep;

namespace {

bool has_problem(const VerifyReport& r, const std::string& part) {
    for (const auto& p : r.problems)
        if (p.rfind("conservation: ", 0) == 0 && p.find(part) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST_CASE("a lost or invented triangle of a soup is a conservation problem", "[robust][conservation]") {
    const PolygonSoup soup = meshbrep::test::soup_of(meshbrep::test::box(1, 1, 1));
    const SoupResult welded = surface_from_soup(soup);
    const ExtractResult good = extract_soup(soup);
    REQUIRE(good.verify.ok());
    SECTION("a dropped triangle that was not counted") {
        SoupReport report = welded.report;
        report.degenerate_dropped += 1;  // claims a drop that did not happen: 12 != 12 + 1
        VerifyReport v;
        check_conservation(soup, report, welded.triangle_polygon, good.brep, v);
        CHECK(has_problem(v, "12 input triangles but 12 on TFs + 1 degenerate + 0 duplicate"));
    }
    SECTION("a polygon giving more MFs than it has triangles") {
        IdVector<MeshFaceId, PolygonId> tp = welded.triangle_polygon;
        tp[MeshFaceId(1)] = PolygonId(0);  // MFs 0 and 1 both from polygon 0, a triangle
        VerifyReport v;
        check_conservation(soup, welded.report, tp, good.brep, v);
        CHECK(has_problem(v, "polygon 0 gave 2 MFs, more than its 1 triangles"));
    }
    SECTION("a TF that lost an MF") {
        Brep b = good.brep;
        // rebuild the TF rows without the last MF of TF 0
        CsrList<FaceId, MeshFaceId> rows;
        for (std::uint32_t t = 0; t < b.num_faces(); ++t) {
            auto row = b.face_mesh_faces[FaceId(t)];
            rows.push_row(t == 0 ? row.first(row.size() - 1) : row);
        }
        b.face_mesh_faces = rows;
        VerifyReport v;
        check_conservation(soup, welded.report, welded.triangle_polygon, b, v);
        CHECK(has_problem(v, "the TFs hold 11 triangles, the mesh has 12"));
    }
}

TEST_CASE("the soup's balance from its polygon sizes alone, as extract_soup's rvalue overload keeps them", "[robust][conservation]") {
    // a quad, a pentagon, a 2-gon (one degenerate triangle) and a triangle: 2 + 3 + 1 + 1 candidates
    const PolygonSoup mixed = meshbrep::test::make_soup(
        {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}, {3, 0.5, 0}},
        {{0, 1, 2, 3}, {1, 4, 6, 5, 2}, {0, 1}, {4, 6, 5}});
    const PolygonSizes sizes(mixed);
    REQUIRE(sizes.size() == 4);
    CHECK(sizes.triangles(PolygonId(0)) == 2);
    CHECK(sizes.triangles(PolygonId(1)) == 3);
    CHECK(sizes.triangles(PolygonId(2)) == 1);
    CHECK(sizes.triangles(PolygonId(3)) == 1);
    const PolygonSoup box = meshbrep::test::soup_of(meshbrep::test::box(2, 2, 2));
    const PolygonSizes triangles(box);
    REQUIRE(triangles.size() == box.polygons.size());
    for (std::uint32_t p = 0; p < triangles.size(); ++p) CHECK(triangles.triangles(PolygonId(p)) == 1);
    // the rvalue overload frees the polygon table and balances as the const one
    for (const PolygonSoup* soup : {&mixed, &box}) {
        const ExtractResult kept = extract_soup(*soup);
        PolygonSoup owned = *soup;
        const ExtractResult freed = extract_soup(std::move(owned));
        CHECK(owned.polygons.size() == 0);
        CHECK(owned.points.size() == 0);
        CHECK(freed.conservation.input_triangles == kept.conservation.input_triangles);
        CHECK(freed.conservation.degenerate == kept.conservation.degenerate);
        CHECK(freed.notes == kept.notes);
        CHECK(freed.verify.problems == kept.verify.problems);
    }
    CHECK(extract_soup(mixed).conservation.input_triangles == 7);
}

TEST_CASE("a lost cell, face or volume of a volume mesh is a conservation problem", "[robust][conservation]") {
    const VolumeMesh m = ::test::tet_block({2, 1, 1}, [](int i, int, int) { return Tag(1 + i); });
    const ExtractResult good = extract_volume(m);
    REQUIRE(good.verify.ok());
    const VolumeBoundary vb = extract_boundary(m);
    SECTION("an interior face not counted") {
        BoundaryReport r = vb.report;
        r.interior_faces -= 1;
        VerifyReport v;
        check_conservation(m, r, good.cell_region, good.brep, v);
        CHECK(has_problem(v, "48 cell-face triangles but"));
    }
    SECTION("a cell in no TR") {
        IdVector<CellId, RegionId> cr = good.cell_region;
        cr[CellId(3)] = RegionId();
        VerifyReport v;
        check_conservation(m, vb.report, cr, good.brep, v);
        CHECK(has_problem(v, "cell 3 is in no TR"));
        CHECK(has_problem(v, "has volume"));  // its TR is now a cell short
    }
    SECTION("a cell in the TR of another tag") {
        IdVector<CellId, RegionId> cr = good.cell_region;
        cr[CellId(0)] = cr[CellId(11)];
        VerifyReport v;
        check_conservation(m, vb.report, cr, good.brep, v);
        CHECK(has_problem(v, "cell 0 of tag 1 is in TR"));
    }
    SECTION("a region volume off by more than rounding") {
        Brep b = good.brep;
        b.region_volume[RegionId(0)] *= 1 + 1e-9;
        VerifyReport v;
        check_conservation(m, vb.report, good.cell_region, b, v);
        CHECK(has_problem(v, "TR 0 has volume"));
        CHECK(has_problem(v, "the TRs' volumes add up to"));
    }
    SECTION("a tagged facet unaccounted for") {
        VolumeMesh with = m;
        ::test::add_facet(with, {0, 1, 4}, 5);
        BoundaryReport r = extract_boundary(with).report;
        r.matched_facets = 0;
        VerifyReport v;
        check_conservation(with, r, good.cell_region, good.brep, v);
        CHECK(has_problem(v, "1 tagged facets but 0 on TFs + 0 matching no cell face + 0 repeated"));
    }
}
