// The topological model of paper §1 / DESIGN.md as tables: TV, TE, TL (with TEUs), TF, TS (with
// TFUs), TR. Ids are dense and deterministic (they follow the smallest MF/ME id of each entity).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "meshbrep/ids.hpp"
#include "meshbrep/mesh.hpp"
#include "meshbrep/mesh_edges.hpp"

namespace meshbrep {

// Use of a TE in a loop: same or reversed with respect to the TE's own direction.
struct EdgeUse {
    EdgeId edge;
    bool reversed = false;
    friend bool operator==(const EdgeUse&, const EdgeUse&) = default;
};

// Use of a TF by a shell: not reversed ("same") = the TF's normal points out of the shell's region.
struct FaceUse {
    FaceId face;
    bool reversed = false;
    friend bool operator==(const FaceUse&, const FaceUse&) = default;
};

// Shell checks of paper §9, evaluated on the shell's mesh subcomplex (DESIGN.md formulas).
struct ShellCheck {
    int components = 0;          // connected components of the subcomplex (1 for a valid shell)
    bool orientable = false;
    bool closed = false;         // DESIGN.md: no TF is used by the shell twice (no sheet in it)
    long long mesh_vertices = 0, mesh_edges = 0, mesh_faces = 0;
    long long euler = 0;         // chi = #MV - #ME + #MF
    int boundary_loops = 0;      // b: boundary cycles of the subcomplex
    std::optional<long long> genus;  // (2 - chi - b) / 2 for an orientable shell
    friend bool operator==(const ShellCheck&, const ShellCheck&) = default;
};

struct Brep {
    // The oriented surface the BRep is built on (after welding, extraction, quad splitting and
    // orientation), and its edges. Every stage reads these; none changes them after orientation.
    SurfaceMesh mesh;
    MeshEdges mesh_edges;
    bool orientable = true;  // ORIENT_TRIANGULATION found no incompatible neighbours

    // TV
    IdVector<VertexId, MeshVertexId> vertex_mesh_vertex;
    // TE: ordered MV chain (a cycle repeats its first MV at the end), its TVs, its MEs in order
    CsrList<EdgeId, MeshVertexId> edge_chain;
    IdVector<EdgeId, std::array<VertexId, 2>> edge_ends;  // equal for a cycle
    CsrList<EdgeId, MeshEdgeId> edge_mesh_edges;           // in chain order
    // TL
    CsrList<LoopId, EdgeUse> loop_uses;  // head to tail; the face lies to the left
    IdVector<LoopId, FaceId> loop_face;
    // TF
    CsrList<FaceId, MeshFaceId> face_mesh_faces;
    CsrList<FaceId, LoopId> face_loops;   // may be empty (a sphere)
    CsrList<FaceId, MeshEdgeId> face_bounding_edges;  // MEs marked by MAKE_TF as bounding the TF
    IdVector<FaceId, RegionPair> face_regions;  // front (normal side), back; invalid = outside
    IdVector<FaceId, Tag> face_surface_tag;     // input surface tag of its MFs (kNoTag: none)
    // TS
    CsrList<ShellId, FaceUse> shell_uses;
    IdVector<ShellId, RegionId> shell_region;  // invalid: the shell bounds no region (outside)
    IdVector<ShellId, ShellCheck> shell_checks;
    // TR
    CsrList<RegionId, ShellId> region_shells;
    IdVector<RegionId, Tag> region_tag;        // kNoTag without input tags
    IdVector<RegionId, double> region_volume;

    // Classification of mesh entities
    IdVector<MeshFaceId, FaceId> mesh_face_face;   // every MF is on exactly one TF
    IdVector<MeshEdgeId, EdgeId> mesh_edge_edge;   // invalid when the ME is inside a TF
    IdVector<MeshVertexId, VertexId> mesh_vertex_vertex;  // invalid when not a TV

    std::size_t num_vertices() const { return vertex_mesh_vertex.size(); }
    std::size_t num_edges() const { return edge_ends.size(); }
    std::size_t num_loops() const { return loop_face.size(); }
    std::size_t num_faces() const { return face_regions.size(); }
    std::size_t num_shells() const { return shell_region.size(); }
    std::size_t num_regions() const { return region_tag.size(); }

    // The ids of each kind, for range-for: `for (FaceId f : brep.face_ids())`.
    IdRange<VertexId> vertex_ids() const { return IdRange<VertexId>(num_vertices()); }
    IdRange<EdgeId> edge_ids() const { return IdRange<EdgeId>(num_edges()); }
    IdRange<LoopId> loop_ids() const { return IdRange<LoopId>(num_loops()); }
    IdRange<FaceId> face_ids() const { return IdRange<FaceId>(num_faces()); }
    IdRange<ShellId> shell_ids() const { return IdRange<ShellId>(num_shells()); }
    IdRange<RegionId> region_ids() const { return IdRange<RegionId>(num_regions()); }
};

struct Summary {
    std::size_t tv = 0, te = 0, tl = 0, tf = 0, ts = 0, tr = 0;
    friend bool operator==(const Summary&, const Summary&) = default;
};

inline Summary summary(const Brep& b) {
    return {b.num_vertices(), b.num_edges(), b.num_loops(), b.num_faces(), b.num_shells(),
            b.num_regions()};
}

}  // namespace meshbrep
