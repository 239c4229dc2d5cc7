// Mesh edges (ME) of a surface triangulation with ALL their incident triangles (paper §1):
// built once by a counting sort of integer edge keys, so non-manifold edges keep every face. O(#MF).
#pragma once

#include <array>

#include "meshbrep/ids.hpp"
#include "meshbrep/mesh.hpp"

namespace meshbrep {

struct MeshEdges {
    IdVector<MeshEdgeId, std::array<MeshVertexId, 2>> ends;      // ends[0] < ends[1]
    CsrList<MeshEdgeId, MeshFaceId> faces;                        // incident MFs, ascending
    IdVector<MeshFaceId, std::array<MeshEdgeId, 3>> face_edges;   // edge k joins corners k, k+1

    std::size_t size() const { return ends.size(); }
    std::size_t face_count(MeshEdgeId e) const { return faces.row_size(e); }
};

// Edge ids follow the sorted (min MV, max MV) key order, so they are deterministic: the same for
// any THREADS (the threads that count, scatter and sort the sides). Throws InvalidInput naming the
// first triangle that refers to a missing vertex or repeats one.
MeshEdges build_mesh_edges(const SurfaceMesh& mesh, unsigned threads = 1);

}  // namespace meshbrep
