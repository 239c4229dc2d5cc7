// Conservation checks run by every extraction: nothing is lost between the input and the
// BRep. Surface input: every input triangle (n - 2 per n-gon) is on exactly one TF or dropped with a
// reason. Volume input: every cell-face triangle is on the surface, inside a region or on a dropped
// cell, every tagged facet is on a TF or dropped, every cell is in exactly one TR of its tag, and the
// region volumes add up to the volume of the cells. A failed balance is a verifier problem. O(n).
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "meshbrep/boundary.hpp"
#include "meshbrep/brep.hpp"
#include "meshbrep/surface_from_soup.hpp"
#include "meshbrep/verify.hpp"

namespace meshbrep {

// The ledger of one extraction; counts are triangles (a quad counts two) unless said otherwise.
struct Conservation {
    enum class Input : std::uint8_t { none, soup, surface, volume } input = Input::none;
    // Surface: input_triangles = on_faces + degenerate + duplicate (soup: n - 2 per n-gon).
    std::uint64_t input_triangles = 0, on_faces = 0, degenerate = 0, duplicate = 0;
    // Volume: cell_face_triangles = boundary + 2 (interface + sheet + interior) + of_dropped_cells,
    // with on_faces = boundary + interface + sheet.
    std::uint64_t cell_face_triangles = 0, boundary = 0, interface = 0, sheet = 0, interior = 0, of_dropped_cells = 0;
    // Volume: facets = on a TF + unmatched + repeated (the last two dropped).
    std::uint64_t facets = 0, facets_on_faces = 0, facets_unmatched = 0, facets_repeated = 0;
    // Volume: every cell in one TR (a dropped duplicate in the TR of the copy that was kept).
    std::uint64_t cells = 0, cells_in_regions = 0, dropped_cells = 0;
    // Volume: the sum of |signed volume| of the kept cells (inverted cells count positive, as in the
    // regions), the sum of the TR volumes, and the rounding bound their difference must stay under.
    double cells_volume = 0, regions_volume = 0, volume_tolerance = 0;
};

// What the soup's balance needs of its polygons: how many, and each one's corner count (n - 2
// triangles per n-gon, fewer than 3 corners one degenerate triangle). Taken from the soup before
// its polygon table is freed (extract_soup's rvalue overload); for a triangle soup (an STL) no
// more than the count.
class PolygonSizes {
public:
    explicit PolygonSizes(const PolygonSoup& soup);
    std::size_t size() const { return count_; }
    std::uint64_t triangles(PolygonId p) const {
        return corners_.empty() ? 1 : std::max<std::uint64_t>(corners_[p.value], 3) - 2;
    }

private:
    std::size_t count_ = 0;
    std::vector<std::uint32_t> corners_;  // per polygon; empty when every polygon has 3
};

// Each fills the ledger and appends a "conservation: ..." problem to REPORT for every balance that
// does not hold. TRIANGLE_POLYGON: the polygon of each MF (SoupResult).
Conservation check_conservation(const PolygonSizes& polygons, const SoupReport& soup_report,
                                const IdVector<MeshFaceId, PolygonId>& triangle_polygon, const Brep& brep,
                                VerifyReport& report);
Conservation check_conservation(const PolygonSoup& soup, const SoupReport& soup_report,
                                const IdVector<MeshFaceId, PolygonId>& triangle_polygon, const Brep& brep,
                                VerifyReport& report);
Conservation check_conservation(const SurfaceMesh& input, const Brep& brep, VerifyReport& report);
Conservation check_conservation(const VolumeMesh& mesh, const BoundaryReport& boundary,
                                const IdVector<CellId, RegionId>& cell_region, const Brep& brep, VerifyReport& report);

// The ledger as lines for `info` and `extract` ("balance: ..."), what was dropped and why included.
std::vector<std::string> conservation_lines(const Conservation& c);

}  // namespace meshbrep
