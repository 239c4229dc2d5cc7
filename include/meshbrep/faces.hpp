// MAKE_TF (paper §4): triangles grouped into TFs across manifold, compatibly oriented, non-crease
// MEs; an ME where the region pair or the input surface tag changes always bounds TFs. Fills the
// TF tables of BREP (face_mesh_faces, face_bounding_edges, face_regions, face_surface_tag,
// mesh_face_face) from brep.mesh and brep.mesh_edges. O(#MF + #ME).
#pragma once

#include "meshbrep/brep.hpp"

namespace meshbrep {

struct FaceOptions {
    unsigned threads = 1;      // threads for the normals and the crease test (same TFs for any count)
    double crease_deg = 30.0;  // DESIGN.md: a manifold ME is a crease when the normals differ by more
};

// DIRECTIONS (optional): build_mesh_edges' directions of brep.mesh as it is now (orient_triangulation keeps
// them current), read instead of the triangles to tell compatible MFs; ignored when empty.
void make_faces(Brep& brep, const FaceOptions& options = {}, const EdgeDirections* directions = nullptr);

}  // namespace meshbrep
