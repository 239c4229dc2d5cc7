// Refinement of one remeshed TF to edge lengths that vary inside it (SurfaceSizes::point_size):
// after the TF's coarse pass at its largest size, every free edge longer than 4/3 of the size at
// its midpoint is split there (longest first, the new point projected onto the old TF), and
// edges that are not locally Delaunay are flipped, until no edge is too long. The TE edges (the
// constrained ones) and their points are never touched, so the TF's boundary stays the resampled
// TE chains. O(n log n) in the patch's triangles (the tree queries).
#pragma once

#include <array>
#include <vector>

#include "meshbrep/mesh.hpp"
#include "remesh/patch_mesh.hpp"

namespace meshbrep {

// The old TF: its triangles and the size wanted at each of their corners.
struct SizedPatch {
    std::vector<std::array<Point, 3>> triangles;
    std::vector<std::array<double, 3>> sizes;
};

// Refines MESH (the TF's remeshed patch; CONSTRAINED: its TE edges) to the sizes of OLD. Returns
// the number of edges split.
std::size_t refine_to_sizes(patch::Mesh& mesh, const patch::EdgeFlags& constrained, const SizedPatch& old);

}  // namespace meshbrep
