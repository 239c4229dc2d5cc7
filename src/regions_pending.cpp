// Stand-ins for stages other branches implement (volume: extract_boundary, make_regions_known;
// shells: make_regions_from_surface), so that the pipeline links. Each author deletes theirs.
#include "meshbrep/boundary.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/regions.hpp"

namespace meshbrep {

VolumeBoundary extract_boundary(const VolumeMesh&) { throw InvalidInput("volume input pending"); }

void make_regions_known(Brep&, const IdVector<RegionId, Tag>&, const IdVector<RegionId, double>&) {}

void make_regions_from_surface(Brep&, const ShellOptions&) {}

}  // namespace meshbrep
