// RADIAL_ORDER (paper §7.2.1, Fig. 9): the cyclic order of the MFs around an ME, by the angle of
// their opposite vertices about the axis ends[0] -> ends[1]. Exact predicates (CGAL, orientation of
// 4 points) decide every comparison, so faces 1e-12 rad apart still order correctly. O(k log k).
#pragma once

#include <vector>

#include "meshbrep/ids.hpp"
#include "meshbrep/mesh.hpp"
#include "meshbrep/mesh_edges.hpp"

namespace meshbrep {

// Fills ORDER with the MFs of ME E sorted by increasing angle, turning counterclockwise when looking
// against the axis a -> b (a = ends[0], b = ends[1]; the right-hand rotation about b - a), starting
// from the smallest MF id. Returns false when two MFs lie in one half-plane around E (coplanar on
// the same side: overlapping faces, a degenerate input); they are then kept in MF id order.
bool radial_order(const SurfaceMesh& mesh, const MeshEdges& edges, MeshEdgeId e,
                  std::vector<MeshFaceId>& order);

// True when MF F runs along ME E from ends[0] to ends[1] (its corner k is ends[0] where E is its
// edge k). Its normal then points towards increasing angle in the order above.
bool runs_forward(const SurfaceMesh& mesh, const MeshEdges& edges, MeshEdgeId e, MeshFaceId f);

}  // namespace meshbrep
