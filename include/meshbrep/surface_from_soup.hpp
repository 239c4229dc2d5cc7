// Polygon model -> raw triangulation (paper §2): weld coincident vertices, triangulate polygons
// (non-convex ones too), drop degenerate triangles and merge duplicates. O(n log n).
#pragma once

#include <cstdint>
#include <vector>

#include "meshbrep/mesh.hpp"

namespace meshbrep {

struct WeldOptions {
    double tolerance = 0.0;  // relative to the bounding-box diagonal; 0 = exact coordinates
    unsigned threads = 1;    // threads for the exact weld (the result is the same for any count)
};

struct SoupReport {
    std::uint64_t input_points = 0, welded_points = 0;  // welded = merged away
    std::uint64_t input_polygons = 0, triangles = 0;
    // The triangles the polygons amount to: n - 2 for an n-gon, 1 for one with fewer than 3 corners.
    // Conservation: input_triangles = triangles + degenerate_dropped + duplicate_merged.
    std::uint64_t input_triangles = 0;
    std::uint64_t degenerate_dropped = 0;   // zero-area or repeated-vertex triangles
    std::uint64_t duplicate_merged = 0;     // same three vertices (any orientation) as another
    std::uint64_t unused_points = 0;        // referenced by no triangle (removed)
    // Polygons that are not simple in their best-fit plane (self-intersecting, folded, or without a
    // plane): triangulated as a fan from their first corner instead, and listed here.
    std::uint64_t nonsimple_polygons = 0;
    std::vector<PolygonId> nonsimple_polygon_ids;
};

struct SoupResult {
    SurfaceMesh mesh;
    SoupReport report;
    // For each output triangle, the polygon it came from (so tags and reports map back).
    IdVector<MeshFaceId, PolygonId> triangle_polygon;
};

// Throws InvalidInput, naming the place, unless every corner names a point, every point is finite,
// the tags (if any) are one per polygon and the points fit 32-bit ids. surface_from_soup calls it.
void validate_soup(const PolygonSoup& soup);

SoupResult surface_from_soup(const PolygonSoup& soup, const WeldOptions& options = {});
// The same, emptying SOUP's points as soon as they are welded (its polygons, tags and names stay):
// the tables built after the weld take their place, so the peak memory is lower.
SoupResult surface_from_soup(PolygonSoup&& soup, const WeldOptions& options = {});

// The polygons taken in ORDER (a permutation; e.g. morton_polygon_order): the same mesh as from the
// soup with its polygons in that order (reorder_polygons), but triangle_polygon and the report's
// polygon ids are the input's. A soup with STL's layout (every polygon a triangle with its own
// three points, in order) is welded through the order, without a reordered copy of its points.
SoupResult surface_from_soup(const PolygonSoup& soup, const WeldOptions& options, const std::vector<PolygonId>& order);
SoupResult surface_from_soup(PolygonSoup&& soup, const WeldOptions& options, const std::vector<PolygonId>& order);

}  // namespace meshbrep
