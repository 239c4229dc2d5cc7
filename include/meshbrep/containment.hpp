// Containment of shells (paper §7.2.2) by ray parity: a ray from a point beside a triangle of the
// tested shell crosses each closed candidate surface an odd number of times exactly when the point
// is inside it. Rays that touch an edge or a vertex, or lie in a triangle's plane, are cast again in
// a new direction (exact predicates decide), so no crossing is ever miscounted. The rays of one
// round share a direction; the T candidate triangles are binned on a grid in the plane normal to it:
// O(T) per round (one round unless a ray touches), O(triangles in the ray's cell) per ray.
#pragma once

#include <cstddef>

#include "meshbrep/ids.hpp"
#include "meshbrep/mesh.hpp"

namespace meshbrep {

// A place to test: a point just beside MF `face`, on its normal side (front) or the other side.
struct RayOrigin {
    MeshFaceId face;
    bool front = true;
};

struct ContainmentResult {
    CsrList<ShellId, ShellId> containers;  // per tested shell: candidates containing it, ascending
    std::size_t rays = 0;                  // rays cast, re-casts included
    std::size_t recasts = 0;               // rays cast again after touching an edge, a vertex or a plane
    std::size_t undecided = 0;             // shells for which every try touched something (then: none)
};

// CANDIDATES[s]: the MFs of shell s that count for parity (each MF once; empty: s contains nothing).
// ORIGINS[s]: places beside shell s to cast from, tried in turn (empty: s is not tested). A ray
// from beside MF t ignores t itself, so a shell sharing t with a candidate is tested correctly.
// Shell s is never reported as its own container.
ContainmentResult shell_containment(const SurfaceMesh& mesh, const CsrList<ShellId, MeshFaceId>& candidates,
                                    const CsrList<ShellId, RayOrigin>& origins);

}  // namespace meshbrep
