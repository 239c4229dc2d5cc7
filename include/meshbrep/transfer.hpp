// Transfer of the fields of one tagged volume mesh onto another of the same body (the state a
// solver carries from the old mesh to the remeshed one), region by region: a new node or cell takes
// values only from old cells with a region tag of its own (docs/design.md, "Fields").
// - Node fields (P1): each new node interpolated barycentrically in an old tet of one of the regions
//   of its new cells that contains it; a node outside them (the remeshed surface lies a little off
//   the old one) extrapolates from the nearest old tet of those regions, so a field linear in space
//   is reproduced to rounding at every node.
// - Cell fields (piecewise constant), `average`: each new tet takes the mean of the old field at a
//   fixed 5-point rule located in old cells of its region (the nearest one for a point outside).
//   `conservative`: the L2 projection, from exact tet-tet overlap volumes (a supermesh, Farrell &
//   Maddison 2011), then one constant added per region and component so that the field's integral
//   over each region is the old one exactly: the two domains differ slightly after a surface
//   remesh, so the projection alone keeps the integral only to the volume change.
// - Integer fields (every finite value integral: material ids, flags) are never averaged: a new
//   cell takes the value of the old cell of its region holding its centroid (nearest if outside), a
//   new node the value of the old node nearest it among the corners of the tet it is located in.
// - Multi-component fields component by component; NaN (no value) is carried: an interpolation
//   touching it gives NaN, an average skips it (NaN when every point has none), counted in the report.
// Old hexes, wedges and pyramids are split into tets. Cost: O(n log n) to build one BVH per region,
// then about O(log n) per new node or quadrature point; conservative adds the overlaps of each new
// tet with the old tets its box touches. Threads as ExtractOptions::threads (same result for any).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "meshbrep/mesh.hpp"

namespace meshbrep {

enum class CellTransfer { average, conservative };

struct TransferOptions {
    std::vector<std::string> fields;  // names to carry (node or cell fields); empty: every field
    CellTransfer cell_mode = CellTransfer::average;
    // A new node farther than this from the old cells of its regions means the meshes are of
    // different bodies (an error): max_outside x the old mesh's bounding-box diagonal.
    double max_outside = 0.02;
    unsigned threads = 0;  // 0: every hardware thread
};

// One field component over one region, before (old mesh) and after (new mesh). Integrals: node
// fields of the P1 interpolant, cell fields piecewise constant; NaN values are left out of min,
// max and integrals and counted.
struct FieldRegionReport {
    std::string field;
    int component = 0;
    bool cell = false;     // a cell field (else a node field)
    bool integer = false;  // carried by the holding cell / nearest node, never averaged
    Tag region = kNoTag;
    double min_before = 0, max_before = 0, integral_before = 0;
    double min_after = 0, max_after = 0, integral_after = 0;
    std::size_t nan_before = 0, nan_after = 0;
};

struct TransferReport {
    std::vector<FieldRegionReport> rows;  // by field name, component, then region tag
    std::size_t nodes_outside = 0;        // new nodes extrapolated from outside the old cells
    double max_outside_distance = 0;      // the farthest of them
    double seconds = 0;
};

// Fills NEW_MESH's node_fields and cell_fields (replacing fields of the same names) from OLD_MESH's.
// Throws InvalidInput for a field name that does not exist, a field of the wrong size, a region tag
// of NEW_MESH that OLD_MESH lacks, or new nodes farther than max_outside outside the old cells.
TransferReport transfer_fields(const VolumeMesh& old_mesh, VolumeMesh& new_mesh, const TransferOptions& options = {});

// The volume of the intersection of two tets (corners in any orientation): one clipped by the four
// planes of the other. Exposed for its tests.
double tet_overlap_volume(const std::array<Point, 4>& a, const std::array<Point, 4>& b);

}  // namespace meshbrep
