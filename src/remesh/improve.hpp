// Improvement of TetGen's tets toward a dihedral angle bound: flips of inside faces and edges and
// smoothing of inside points, removal of inside points, and new points at the midpoints of inside edges (after Klingner &
// Shewchuk, "Aggressive tetrahedral mesh improvement", 2007). The boundary and interface triangles stay exactly as they are:
// no point on one moves, no face on one is flipped, no edge on one is removed, and a flip never
// mixes two regions, so each region keeps its volume and the BRep its triangles.
#pragma once

#include <cstddef>
#include <vector>

#include "meshbrep/ids.hpp"
#include "meshbrep/mesh.hpp"
#include "meshbrep/remesh.hpp"

namespace meshbrep::detail {

struct ImproveOptions {
    double min_dihedral = 10;  // degrees: tets whose dihedral angles are not all in [bound, 180 - bound] are worked on
    // > 0: no operation makes a tet with a radius-edge ratio above this, unless TetGen's tets
    // already have one
    double max_radius_edge = 0;
    int passes = 40;           // sweeps over the bad tets; stops earlier when a sweep changes nothing
};

using ImproveStats = ImprovementReport;

// The smallest sine of a tet's six dihedral angles; <= 0 for a flat or inverted tet (a, b, c, d
// positively oriented: (b - a) . ((c - a) x (d - a)) > 0).
double min_dihedral_sine(const Point& a, const Point& b, const Point& c, const Point& d);

// Improves the tets (4 nodes each, positively oriented) in place: tet_nodes and tet_region may
// change length (a flip changes the count), new points are appended to points and removed ones
// dropped (the rest keep their order; triangle_nodes follow the renumbering); points on the triangles (3 nodes each) and every face
// and edge of a triangle are kept. tet_region: one value per tet (empty: all in one region); a
// flip only joins tets of one value. O(#tets) to find the bad tets, then O(1) per operation.
ImproveStats improve_tets(std::vector<Point>& points, std::vector<MeshVertexId>& tet_nodes,
                          std::vector<double>& tet_region, std::vector<MeshVertexId>& triangle_nodes,
                          const ImproveOptions& options);

}  // namespace meshbrep::detail
