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
    // Pieces glued into one surface through non-manifold MEs with an even number 2m of MFs, the MF
    // at radial position i continuing into the one at i + m (sheets crossing there, as at the
    // self-intersection of an immersed Klein bottle), or with 3 MFs, the two whose radial gap is
    // closest to 180 degrees continuing into each other (a sheet with a fin): such surfaces that are
    // not orientable although each of their pieces is. Reported only; nothing is flipped for it.
    std::size_t non_orientable_through_crossings = 0;
    bool orientable() const { return non_orientable_pieces == 0 && non_orientable_through_crossings == 0; }
};

// Reverses triangles of MESH in place (swapping corners 1 and 2, which keeps edge ids valid once
// face_edges is rebuilt by the caller or updated here). EDGES must have been built from MESH;
// face_edges is updated to the new corner order. DIRECTIONS (optional): build_mesh_edges' directions of MESH
// as it is; read instead of the triangles, and kept current with the flips (emptied when a piece
// is not orientable and the flood flips instead).
OrientResult orient_triangulation(SurfaceMesh& mesh, MeshEdges& edges, EdgeDirections* directions = nullptr);

// Same flood without flipping anything (input already oriented, e.g. by region on the volume
// path): counts the pieces where two manifold neighbours disagree. flipped is always 0.
OrientResult check_orientation(const SurfaceMesh& mesh, const MeshEdges& edges);

// True when the MFs a and b, sharing ME e, traverse e in opposite directions (compatible).
bool compatibly_oriented(const SurfaceMesh& mesh, const MeshEdges& edges, MeshEdgeId e, MeshFaceId a, MeshFaceId b);

}  // namespace meshbrep
