// Sizes for surface remeshing (DESIGN.md, "The remeshing loop"): a target edge length per TF
// (CGAL remeshes each TF with one uniform length), per TE (its resampling can be graded along it)
// and, with a size field, per MV of the old mesh (the TF is then refined inside to the size at
// each point); from a base size, per-region sizes, a Hausdorff bound from the
// old triangles' curvature, a size field and a gradation bound; and the TetGen volume bound of
// each region that matches its size. O((#MF + #ME) log #MV + #TE * passes of the gradation).
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/ids.hpp"

namespace meshbrep {

struct SurfaceSizingOptions {
    double size = 0;                                  // base target edge length (> 0)
    std::vector<std::pair<Tag, double>> region_size;  // per region tag (region_attribute), > 0
    double hausdorff = 0;                             // > 0: the new surface within this of the old
    double gradation = 2;                             // > 1: TFs sharing a TE differ by at most this factor
    // Per MV of the BRep's mesh, a size from a field (`--size-field`; empty: none; NaN: none at
    // that MV): the surface is refined to it near that MV (point_size), a TE's pieces at most its
    // MVs'.
    std::vector<double> vertex_size;
};

// Target edge lengths. A TE's resampling follows edge_size in its middle and grows from the sizes
// of its TVs at its ends as h_v + s ln(gradation), so that its pieces grow by at most the gradation
// from one to the next; no piece is longer than edge_cap (the TE's own Hausdorff bound; +inf
// without one).
struct SurfaceSizes {
    IdVector<FaceId, double> face_size;
    IdVector<EdgeId, double> edge_size;
    IdVector<EdgeId, double> edge_cap;
    IdVector<VertexId, double> vertex_size;  // the smallest size of its TEs
    double gradation = 2;
    // Per MV of the BRep's mesh, the edge length wanted there: the least of its TFs' sizes
    // (regions, Hausdorff bound) and the size field's value, graded over the old surface
    // (h(q) <= h(p) + |pq| ln G along its MEs). Empty without a size field; then each TF is
    // remeshed to face_size. Else face_size is the largest point_size of the TF's MVs (at most G
    // times its TEs' pieces: the coarse pass) and each TF is then refined to its points' sizes.
    std::vector<double> point_size;

    // Why sizes went below the base or region size (counts of TFs), and the curvature found.
    std::size_t faces_by_hausdorff = 0, faces_by_gradation = 0, edges_by_hausdorff = 0;
    std::size_t faces_by_field = 0;  // TFs the size field made finer somewhere
    IdVector<FaceId, double> face_curvature;  // the largest 1 / R over the TF's inner MEs (0: flat)
    IdVector<EdgeId, double> edge_curvature;  // the largest 1 / R along the TE's chain (0: straight)
};

// The same size H everywhere (what remesh_surface uses without sizes).
SurfaceSizes uniform_sizes(const Brep& brep, double size);

// The sizes of every TF, TE and TV. Throws InvalidInput on a size, Hausdorff distance or gradation
// out of range; a tag of region_size that no TR has is not checked here (surface_sizing_problem).
SurfaceSizes surface_sizes(const Brep& brep, const SurfaceSizingOptions& options);

// A problem with the options (a value out of range, a region_size tag that no TR has), as a message
// naming the option; empty when there is none.
std::string surface_sizing_problem(const Brep& brep, const SurfaceSizingOptions& options);

// The size of each TR: its tag's region_size, else the base size.
IdVector<RegionId, double> region_sizes(const Brep& brep, const SurfaceSizingOptions& options);

// The volume of the regular tet with edge H: H^3 / (6 sqrt 2).
double regular_tet_volume(double h);

}  // namespace meshbrep
