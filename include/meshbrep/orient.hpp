// ORIENT_TRIANGULATION (paper §3): on each connected piece, an iterative flood over manifold MEs
// flips triangles to agree with their oriented neighbours; non-manifold and sheet MEs stop the
// flood. A piece is non-orientable when two oriented neighbours disagree. O(#MF + #ME).
#pragma once

#include "meshbrep/mesh.hpp"
#include "meshbrep/mesh_edges.hpp"

namespace meshbrep {

struct OrientResult {
    std::size_t pieces = 0;          // flood-connected pieces
    std::size_t flipped = 0;         // triangles whose corner order was reversed
    std::size_t non_orientable_pieces = 0;
    bool orientable() const { return non_orientable_pieces == 0; }
};

// Reverses triangles of MESH in place (swapping corners 1 and 2, which keeps edge ids valid once
// face_edges is rebuilt by the caller or updated here). EDGES must have been built from MESH;
// face_edges is updated to the new corner order.
OrientResult orient_triangulation(SurfaceMesh& mesh, MeshEdges& edges);

// Same flood without flipping anything (input already oriented, e.g. by region on the volume
// path): counts the pieces where two manifold neighbours disagree. flipped is always 0.
OrientResult check_orientation(const SurfaceMesh& mesh, const MeshEdges& edges);

// True when the MFs a and b, sharing ME e, traverse e in opposite directions (compatible).
bool compatibly_oriented(const SurfaceMesh& mesh, const MeshEdges& edges, MeshEdgeId e, MeshFaceId a, MeshFaceId b);

}  // namespace meshbrep
