// How far a remeshed surface is from the one it replaces (the remeshing loop): per TF, the
// two-sided Hausdorff distance between its new triangles and its old ones, as a certified upper
// bound (surface_distance.cpp says how the sampling bounds the error). CGAL AABB trees per TF.
// O((#old MF + #new MF) log) per TF, times the subdivisions the bound needs.
#pragma once

#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/mesh.hpp"

namespace meshbrep {

struct FaceDistance {
    double new_to_old = 0;  // sup over the new triangles of the distance to the old TF
    double old_to_new = 0;  // sup over the old TF of the distance to the new triangles
    double old_area = 0, new_area = 0;
    double hausdorff() const { return new_to_old > old_to_new ? new_to_old : old_to_new; }
};

// For each TF of OLD (OLD's MFs on it against the MFs of NEW_MESH whose NEW_FACE is it). Each
// value is an upper bound of the true distance within 50% of it, or within 1e-3 of the median
// edge of the triangles measured against (and 1e-12 of the TF's size).
// A TF without triangles on one side gets 0. Runs on THREADS threads (0: every core), with the
// same result for any count.
std::vector<FaceDistance> face_distances(const Brep& old, const SurfaceMesh& new_mesh,
                                         const IdVector<MeshFaceId, FaceId>& new_face, unsigned threads = 1);

}  // namespace meshbrep
