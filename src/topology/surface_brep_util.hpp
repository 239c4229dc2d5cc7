// Small inline helpers shared by the surface BRep stages (orient, faces, edges, loops, verify):
// corner/side access on an MF, the MF across a manifold ME, and vector geometry.
#pragma once

#include <array>
#include <cmath>

#include "meshbrep/mesh.hpp"
#include "meshbrep/mesh_edges.hpp"
#include "util/vec3.hpp"

namespace meshbrep::detail {

// Side k of MF f runs from corner k to corner k+1 (face_edges convention); -1 if E is not a side.
inline int side_of(const MeshEdges& edges, MeshFaceId f, MeshEdgeId e) {
    const auto& fe = edges.face_edges[f];
    return fe[0] == e ? 0 : fe[1] == e ? 1 : fe[2] == e ? 2 : -1;
}

inline MeshVertexId side_tail(const SurfaceMesh& mesh, MeshFaceId f, int k) { return mesh.triangles[f][k]; }
inline MeshVertexId side_head(const SurfaceMesh& mesh, MeshFaceId f, int k) { return mesh.triangles[f][(k + 1) % 3]; }

// +1 when MF f runs from U to V along one of its sides, -1 when from V to U, 0 when U-V is no side.
// Reads only the triangle (one cache line), which keeps the floods over shuffled input cheap.
inline int traverses(const SurfaceMesh& mesh, MeshFaceId f, MeshVertexId u, MeshVertexId v) {
    const auto& t = mesh.triangles[f];
    const int k = t[0] == u ? 0 : t[1] == u ? 1 : t[2] == u ? 2 : -1;
    if (k < 0) return 0;
    return t[(k + 1) % 3] == v ? 1 : t[(k + 2) % 3] == v ? -1 : 0;
}

// The other MF of a manifold ME (exactly two MFs).
inline MeshFaceId across(const MeshEdges& edges, MeshEdgeId e, MeshFaceId f) {
    const auto fs = edges.faces[e];
    return fs[0] == f ? fs[1] : fs[0];
}

// DIRECTIONS when it describes EDGES' rows (build_mesh_edges' EdgeDirections), else null.
template <class Directions>
inline Directions* directions_of(const MeshEdges& edges, Directions* directions) {
    return directions && directions->size() == edges.faces.items().size() ? directions : nullptr;
}

// The two MFs of manifold ME e run it in opposite directions (compatible), by DIRECTIONS.
inline bool opposite_directions(const MeshEdges& edges, const EdgeDirections& directions, MeshEdgeId e) {
    const std::uint32_t first = edges.faces.offsets()[e.value];
    return directions[first] != directions[first + 1];
}

// Unnormalised normal (b - a) x (c - a) of MF f.
inline Point raw_normal(const SurfaceMesh& mesh, MeshFaceId f) {
    const auto& t = mesh.triangles[f];
    const Point& a = mesh.points[t[0]];
    return cross(sub(mesh.points[t[1]], a), sub(mesh.points[t[2]], a));
}

}  // namespace meshbrep::detail
