// Mesh edges (ME) of a surface triangulation with ALL their incident triangles (paper §1):
// built once by a counting sort of integer edge keys, so non-manifold edges keep every face. O(#MF).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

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

// Which way each MF runs each of its MEs: directions[i] = 1 when the MF at MeshEdges::faces.items()[i]
// runs that row's ME from ends[0] to ends[1]. A side table for the stages right after
// build_mesh_edges in one pipeline (orient_triangulation keeps it current as it flips triangles,
// make_faces reads it): the compatibility of two MFs is then a comparison of two adjacent bytes
// instead of two triangles read at random. It is not part of MeshEdges, so that nothing that
// changes the triangles later can leave it stale for another reader. Empty: not known.
using EdgeDirections = std::vector<std::uint8_t>;

// Edge ids follow the sorted (min MV, max MV) key order, so they are deterministic: the same for
// any THREADS (the threads that count, scatter and sort the sides). With DIRECTIONS, also fills it (left
// empty beyond 715,827,882 triangles). Throws InvalidInput naming the first triangle that refers to
// a missing vertex or repeats one.
MeshEdges build_mesh_edges(const SurfaceMesh& mesh, unsigned threads = 1, EdgeDirections* directions = nullptr);

}  // namespace meshbrep
