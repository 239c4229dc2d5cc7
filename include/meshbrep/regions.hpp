// Shells and regions. Sides known (paper §7.1, MAKE_TR / MAKE_TS): from face_regions. Sides
// unknown (§7.2): RADIAL_ORDER around non-manifold TEs, MAKE_TS_G, then the containment tree of
// shells and regions from it. Both fill shell_uses, shell_region, region_shells, region_tag and
// region_volume (and call check_shells).
#pragma once

#include "meshbrep/brep.hpp"

namespace meshbrep {

// Sides known: brep.face_regions is filled; REGION_TAG and REGION_VOLUME (from cells) are per TR.
void make_regions_known(Brep& brep, const IdVector<RegionId, Tag>& region_tag,
                        const IdVector<RegionId, double>& region_volume);

struct ShellOptions {
    bool group_levels = false;  // regions on the same level of the containment tree share one id
};

// Sides unknown: fills face_regions too.
void make_regions_from_surface(Brep& brep, const ShellOptions& options = {});

}  // namespace meshbrep
