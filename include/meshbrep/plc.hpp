// BRep -> TetGen piecewise linear complex (PLC) as plain tables, and the checks run on it before
// TetGen sees it. One facet per MF (marker = TF index + 1, never 0), one seed point strictly inside
// each meshed TR (attribute = its region tag, TR index + 1 when it has none), one hole point inside
// each TR left out, and per-region maximum tet volumes.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "meshbrep/brep.hpp"

namespace meshbrep {

// Attribute TetGen gives the tets of a TR: its input tag, or TR index + 1 when it has none.
double region_attribute(const Brep& brep, RegionId region);

// A size over the volume for TetGen (`-m` with a background mesh): tets over the domain (e.g. the
// input's own) and a target edge length at each of their points, which TetGen interpolates.
struct BackgroundSizes {
    std::vector<Point> points;
    std::vector<std::array<std::uint32_t, 4>> tets;
    std::vector<double> size;  // per point, > 0
};

struct PlcOptions {
    std::vector<Tag> only_regions;  // non-empty: mesh only the TRs with these tags
    std::vector<Tag> skip_regions;  // leave the TRs with these tags out (they become holes)
    double max_volume = 0;          // > 0: global maximum tet volume
    std::vector<std::pair<Tag, double>> region_max_volume;  // per region tag, > 0
    // Optional seed point per TR (e.g. the centroid of one of its cells); empty = found from the
    // surface. A given seed must lie strictly inside its TR.
    IdVector<RegionId, Point> region_seed;
    std::shared_ptr<const BackgroundSizes> background;  // set: TetGen -m with it
};

struct PlcRegion {
    RegionId region;
    Point seed{};             // strictly inside the TR
    double attribute = 0;     // region tag (or TR index + 1)
    double max_volume = -1;   // <= 0: no limit for this region
    double clearance = 0;     // distance from the seed to the TR's boundary (quality of the seed)
};

struct Plc {
    IdVector<MeshVertexId, Point> points;                    // the surface's MVs (all of them)
    std::vector<std::array<MeshVertexId, 3>> facets;         // one triangle per kept MF
    std::vector<MeshFaceId> facet_mesh_face;                 // its MF
    std::vector<int> facet_marker;                           // TF index + 1
    std::vector<PlcRegion> regions;                          // TRs to mesh, ascending id
    std::vector<Point> holes;                                // one point inside each TR left out
    IdVector<RegionId, std::uint8_t> meshed;                        // per TR: part of the PLC's volume
    double max_volume = 0;                                   // > 0: global limit (TetGen -a)
    std::shared_ptr<const BackgroundSizes> background;       // PlcOptions::background
    bool has_region_max_volume() const {
        for (const auto& r : regions)
            if (r.max_volume > 0) return true;
        return false;
    }
};

// A tag in only_regions, skip_regions or region_max_volume that no TR has (region_attribute), as a
// message naming the option, the tag and the tags there are; empty when every tag is a TR's.
std::string region_tags_problem(const Brep& brep, const PlcOptions& options);
// The same for one option's list of TAGS: the first that no TR has, named with OPTION.
std::string region_tag_problem(const Brep& brep, const std::string& option, const std::vector<Tag>& tags);

// Builds the PLC; throws InvalidInput when a tag of the options is no TR's (region_tags_problem),
// when there is nothing to mesh (no TR, or every TR left out) or when no seed can be found inside a TR. O(#MF) plus the seed search (a few rays per TR, each
// tested against the TR's own shells only).
Plc build_plc(const Brep& brep, const PlcOptions& options = {});

// Problems that would make TetGen fail or produce garbage: closed shells for every meshed region,
// finite coordinates, no duplicate or zero-area facets, non-degenerate extent, no self-intersecting
// facets. Each problem names the TFs / shells / MFs at fault.
struct PlcCheck {
    std::vector<std::string> problems;
    bool ok() const { return problems.empty(); }
    std::string summary(std::size_t max_lines = 8) const;  // problems joined with "; "
};

// Which of them: remesh runs the cheap ones before TetGen and the self-intersection test (the
// costly one) on a second core while TetGen runs, stopping TetGen when it finds one.
enum class PlcChecks { all, without_intersections, intersections_only };

PlcCheck check_plc(const Brep& brep, const Plc& plc, PlcChecks which = PlcChecks::all);

// Signed volume of each TR from its shells (divergence theorem over the TFUs' triangles).
IdVector<RegionId, double> region_volumes_from_surface(const Brep& brep);

}  // namespace meshbrep
