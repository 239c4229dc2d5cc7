// Shells and regions from a surface alone (paper §7.2): MAKE_TS_G and the report of
// make_regions_from_surface (regions.hpp), for callers that pass its findings on as notes.
//
// Which shells become TS (fixed by the surface_counts of every cad-truth truth.json: cube {ts 1,
// tr 1}, two_cubes {2, 2}, box_with_void {3, 2}, and by the terrain: no shell): MAKE_TS_G finds
// every shell, two per closed body; a shell is kept as a TS exactly when it bounds a region:
//   - a B shell (positive signed volume with `same` = normal out of its region) bounds its own
//     region, the bounded cell of space inside it;
//   - a U shell (negative volume: the outer side of a closed body) is a void of the region of the
//     innermost B shell containing it (ray parity), or, contained by none, bounds the unbounded
//     outside, which is no region: it is not a TS (the outer side of every outermost body);
//   - an open shell (both sides of every TF it uses, turning round at sheet MEs) is a sheet of the
//     innermost region containing it, or, in none, not a TS (a terrain: one TF, no TS, no TR);
//   - a shell on a non-orientable surface (touching a manifold ME whose two MFs run it the same
//     way, or using both sides of TFs without any sheet ME: a Klein bottle) bounds nothing and is
//     not a TS; it is reported.
// So from a surface alone a void is one more region (box_with_void: the solid with 2 shells, the
// void's inside with 1), and every kept TS has a valid shell_region.
// Region ids follow the smallest id of their B shell (with group_levels: one region per depth of
// B shells in the containment tree, outermost first).
#pragma once

#include <string>
#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/regions.hpp"

namespace meshbrep {

// MAKE_TS_G (§7.2.1) on the TF sides: every side of every TF is used by exactly one shell. Shells are
// the groups of TF sides that face one wedge of space across each ME (radial order, radial_order.hpp);
// ids follow the smallest (TF, side) they contain, with side 0 = back (use `same`), 1 = front
// (use `reversed`). Uses are sorted by (TF, reversed). Reads mesh, mesh_edges, mesh_face_face,
// mesh_edge_edge when filled (an ME on no TE is inside a TF and is skipped) and the number of TFs
// of BREP. O(#ME + sum k log k over non-manifold MEs with k MFs).
struct SurfaceShells {
    CsrList<ShellId, FaceUse> uses;
    std::vector<MeshEdgeId> coplanar_edges;      // two MFs in one half-plane: order is a guess
    std::vector<MeshEdgeId> incompatible_edges;  // manifold MEs whose MFs run them the same way
};
SurfaceShells make_shells_from_surface(const Brep& brep);

// What make_regions_from_surface found and left out, never silently.
struct SurfaceRegionsReport {
    std::size_t shells_found = 0;         // all shells of MAKE_TS_G (each side of each TF once)
    std::size_t outside_shells = 0;       // bound the unbounded outside: not kept as TS
    std::size_t free_sheets = 0;          // open shells in no region: not kept
    std::size_t non_orientable = 0;       // shells on a non-orientable surface: no region, not kept
    std::size_t ray_recasts = 0;          // containment rays cast again after touching an edge/vertex
    std::vector<MeshEdgeId> coplanar_edges;
    std::vector<std::string> notes;       // one line per finding
    // CPU seconds: MAKE_TS_G with radial ordering, containment rays, the rest (types,
    // regions, volumes), check_shells.
    double seconds_shells = 0, seconds_containment = 0, seconds_regions = 0, seconds_checks = 0;
};
SurfaceRegionsReport make_regions_from_surface_reported(Brep& brep, const ShellOptions& options = {});

}  // namespace meshbrep
