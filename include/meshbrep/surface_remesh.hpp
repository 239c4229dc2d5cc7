// Surface remeshing of a BRep ("The remeshing loop" of DESIGN.md): every TF remeshed to an edge
// length of about H (or its own size) inside its own loops, the BRep kept as the invariant. Each TE
// is resampled once (uniform in arc length, or graded from its ends' sizes; TVs kept exactly where
// they are) and shared by every TF it bounds; each TF is remeshed inside its own loops (split,
// collapse, flip, tangential relaxation with projection back onto the old TF); a vertex never
// leaves its TF or TE, a triangle never crosses a TE.
#pragma once

#include <string>
#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/ids.hpp"
#include "meshbrep/mesh.hpp"
#include "meshbrep/surface_sizing.hpp"

namespace meshbrep {

struct SurfaceRemeshOptions {
    double size = 0;       // target edge length H (> 0) where SIZES is empty
    SurfaceSizes sizes;    // per TF, TE and TV (surface_sizes); empty: SIZE everywhere
    int iterations = 3;    // isotropic remeshing iterations per TF
    unsigned threads = 1;  // TFs remeshed in parallel (0: every hardware thread); same result for any count
};

struct RemeshedSurface {
    // New MVs and MFs; triangle_regions and surface_tag per MF copied from its TF (face_regions,
    // face_surface_tag). MV ids: the TVs first (in TV order), then the TE points (TE by TE, in chain
    // order), then the points inside each TF (TF by TF).
    SurfaceMesh mesh;
    IdVector<MeshFaceId, FaceId> triangle_face;  // the TF of each new MF
    // Per TE of the BRep, its new MV chain (a cycle repeats its first MV), TVs at the ends.
    CsrList<EdgeId, MeshVertexId> edge_chain;
    IdVector<VertexId, MeshVertexId> vertex_mesh_vertex;  // each TV's new MV (same coordinates)
    // TFs that were not remeshed (kept their old triangles, boundary matched to the new TEs), and why.
    std::vector<std::string> notes;
};

// Throws InvalidInput when OPTIONS.size (without sizes) or a size is not positive, or naming the TF
// whose boundary cannot be made to match the resampled TEs (e.g. a TF that is not a manifold patch).
RemeshedSurface remesh_surface(const Brep& brep, const SurfaceRemeshOptions& options);

}  // namespace meshbrep

namespace meshbrep {

// What keep_region_volumes did: per TR its volume on the old surface, on the remeshed one before
// and after; per TF the offset its inside points moved by along their normals (toward the front
// region of its first triangle).
struct VolumeKeeping {
    std::vector<double> old_volume, remeshed_volume, kept_volume;  // per TR
    std::vector<double> face_offset;                               // per TF
};

// Gives every region of the remeshed surface its old volume back. The chords of a curved TF cut
// inside it (a convex region loses volume, a concave one gains), so the points inside the curved
// TFs move along their normals: per TF one offset, the smallest (in sum of area x offset^2 /
// flatness) that restores every region's volume, a TF weighted by how far it is from flat
// (1 - |sum of area x normal| / area: 0 for a plane, which never moves). TVs and TE points stay.
// Three Newton steps; an offset is at most a tenth of the TF's size (sizes.face_size). O(#MF + R^3).
VolumeKeeping keep_region_volumes(RemeshedSurface& surface, const Brep& old, const SurfaceSizes& sizes);

}  // namespace meshbrep
