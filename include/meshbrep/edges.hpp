// MAKE_TE and TVs (paper §5): bounding MEs chained into TEs, split at MVs where 1 or 3+ bounding
// MEs meet and at corners (turning angle > corner_deg); a cycle gets one TV at its smallest MV id.
// Fills vertex_*, edge_*, mesh_edge_edge and mesh_vertex_vertex of BREP. O(#bounding MEs).
#pragma once

#include "meshbrep/brep.hpp"

namespace meshbrep {

struct EdgeOptions {
    double corner_deg = 45.0;
};

void make_edges(Brep& brep, const EdgeOptions& options = {});

}  // namespace meshbrep
