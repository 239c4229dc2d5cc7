// The BRep on a remeshed surface (the remeshing loop): the new triangles of remesh_surface take
// the old BRep's TFs, TEs and TVs as given features, the BRep is rebuilt on them and verified, and
// it must be the old one: the same counts, every new TF on the regions and surface tag of its old
// TF. The regions keep their tags; their volumes are those the new shells enclose.
#pragma once

#include <string>
#include <vector>

#include "meshbrep/extract.hpp"
#include "meshbrep/surface_remesh.hpp"

namespace meshbrep {

struct Resurfaced {
    ExtractResult result;                       // the BRep on the new surface, verified
    IdVector<FaceId, FaceId> old_face;          // the old TF of each new TF
    std::vector<double> region_volume_change;   // per TR: new volume / old - 1
};

// Throws InvalidInput when the rebuilt BRep is not the old one (naming what differs).
Resurfaced rebuild_on_surface(const RemeshedSurface& surface, const Brep& old, const ExtractOptions& options);

// The median length of the MEs of a BRep's surface (the size of `--size auto`).
double median_edge_length(const Brep& brep);

}  // namespace meshbrep
