// Boundary and interface extraction from a tagged volume mesh (paper §2): a cell face is on the
// surface when one cell has it or two cells of different tags share it; tagged facets between cells
// of one region are kept as sheets. Regions (TRs) are the connected sets of cells of one tag,
// connected through faces not on the surface. Each MF faces out of its adjacent region of smaller
// id (DESIGN.md). Linear: cell faces are keyed and sorted once.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meshbrep/mesh.hpp"

namespace meshbrep {

// Face counts are MFs (triangles, a quad counts two); cell and node ids are 0-based input positions.
struct BoundaryReport {
    std::uint64_t cells = 0, boundary_faces = 0, interface_faces = 0, sheet_faces = 0;
    std::uint64_t inverted_cells = 0, degenerate_cells = 0, duplicate_cells = 0, unused_nodes = 0;
    std::uint64_t overshared_faces = 0;   // faces shared by 3+ cells
    std::uint64_t unmatched_facets = 0;   // tagged facets matching no cell face
    // Conservation (every cell face triangle and tagged facet accounted for; see conservation.hpp):
    std::uint64_t interior_faces = 0;     // shared by two cells of one region, no facet: not on the surface
    std::uint64_t matched_facets = 0;     // tagged facets on a boundary, interface or sheet face
    std::uint64_t repeated_facets = 0;    // tagged facets on the same nodes as another one (dropped)
    std::vector<std::uint32_t> dropped_cells;  // duplicated cells left out (ids from 0, ascending)
    // non-conforming interfaces (a cell face matched by no face of its neighbour), where detectable:
    std::uint64_t hanging_nodes = 0;  // surface MVs inside a surface ME whose ends are both their neighbours
    std::vector<std::string> notes;       // human-readable, with element ids
};

struct VolumeBoundary {
    SurfaceMesh surface;                    // triangle_regions and surface_tag filled
    IdVector<MeshVertexId, MeshVertexId> surface_node;  // the input node of each surface MV
    IdVector<CellId, RegionId> cell_region; // every cell in exactly one TR
    IdVector<RegionId, Tag> region_tag;
    IdVector<RegionId, double> region_volume;  // from the cells
    BoundaryReport report;
};

VolumeBoundary extract_boundary(const VolumeMesh& mesh);  // on one thread
// On THREADS threads (0: every core, as ExtractOptions::threads); the result is the same for any count.
VolumeBoundary extract_boundary(const VolumeMesh& mesh, unsigned threads);

}  // namespace meshbrep
