// The in-memory API for a solver's remeshing loop: meshes from plain arrays (any index base),
// extract and remesh with one options struct and an optional log callback, BRep queries, and the
// new mesh back as plain arrays with region tags, boundary patch tags and the TF of each triangle.
//
//   meshbrep::Options opt;                                  // defaults: crease 30 deg, keep boundary
//   opt.log = [](std::string_view stage, std::string_view msg) { std::clog << stage << ": " << msg << '\n'; };
//   auto mesh = meshbrep::volume_mesh_from_arrays(xyz, {{meshbrep::CellType::tet, tets, tags}}, {}, {});
//   auto out = meshbrep::remesh_volume(mesh, opt);          // throws InvalidInput / TetgenError / RemeshError
//   auto arrays = meshbrep::to_arrays(out);                 // points, tets, tet tags, triangles, ...
//
// Nothing is printed unless Options::log is set. Errors: InvalidInput (bad arrays, naming the
// element and its index as the caller gave it; bad topology), TetgenError (TetGen failed),
// RemeshError (TetGen's mesh fails the verification).
// Wraps the stages (extract.hpp, remesh.hpp); every table they return stays reachable.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/mesh.hpp"
#include "meshbrep/remesh.hpp"

namespace meshbrep {

// ---- options ----

// Called with a stage name ("extract", "remesh", ...) and one line of text: timings, notes on what
// was dropped or repaired, TetGen's verification lines. Null (default): the library stays silent.
using LogCallback = std::function<void(std::string_view stage, std::string_view message)>;

struct Options {
    ExtractOptions extract;  // crease/corner angles (DESIGN.md), weld tolerance for soups
    RemeshOptions remesh;    // default: keep the boundary triangles exactly (TetGen -Y), no -q
    // Tags of the new mesh's boundary triangles: true = those remesh gives (the input surface tag
    // of the TF they lie on, else the generated tag of its region pair: output_face_tags in
    // remesh.hpp); false = TF index + 1.
    bool carry_surface_tags = true;
    LogCallback log;
};

// ---- meshes from arrays ----

// Connectivity in the caller's numbering: node n of the arrays is point (n - index_base).
// Index is std::int32_t, std::int64_t or std::uint32_t (explicitly instantiated).
template <class Index>
struct CellBlock {
    CellType type = CellType::tet;      // corner order as in mesh.hpp (Gmsh/VTK)
    std::span<const Index> nodes;       // corner_count(type) * cells, row-major
    std::span<const Tag> tags;          // one region/material tag per cell, or empty (all kNoTag)
};

template <class Index>
struct FacetBlock {
    int corners = 3;                    // 3 (triangles) or 4 (quads)
    std::span<const Index> nodes;       // corners * facets, row-major
    std::span<const Tag> tags;          // one surface (patch) tag per facet, or empty (all 0)
};

// points: 3 * #points coordinates (x0 y0 z0 x1 ...), finite. cells: one or more blocks, in order;
// cell ids follow the blocks. facets: tagged surface elements (boundary patches, interfaces) whose
// tags become the TFs' surface tags; may be empty. index_base: 0 (C), 1 (Fortran, Abaqus, Medit)
// or any offset. Throws InvalidInput naming the first bad element: "cell 12 (block 0, tet 12):
// node 99 out of range [1, 64]", a non-finite coordinate, a repeated corner, a length that is not
// a multiple of the row size, a tag array of the wrong length. Copies the data; O(size).
template <class Index>
VolumeMesh volume_mesh_from_arrays(std::span<const double> points, std::span<const CellBlock<Index>> cells,
                                   std::span<const FacetBlock<Index>> facets, std::int64_t index_base = 0);

// points as above; triangles: 3 * #triangles corners; surface_tags: one per triangle or empty.
// Orientation is free (it is made consistent by the pipeline). Same checks and errors as above.
template <class Index>
SurfaceMesh surface_mesh_from_arrays(std::span<const double> points, std::span<const Index> triangles,
                                     std::span<const Tag> surface_tags = {}, std::int64_t index_base = 0);

// ---- extract ----

// extract_volume / extract_surface with the options, logging timings and notes. Throws InvalidInput.
ExtractResult extract(const VolumeMesh& mesh, const Options& options = {});
ExtractResult extract(const SurfaceMesh& mesh, const Options& options = {});

// ---- queries on the BRep (all O(answer) unless noted; ids are positions, see brep.hpp) ----

// The MFs (triangles of brep.mesh) of a TF; their corners are brep.mesh.triangles[mf].
std::span<const MeshFaceId> face_triangles(const Brep& brep, FaceId face);
// Region tags in front of (normal side) and behind a TF; kNoTag for the outside or an untagged TR.
std::pair<Tag, Tag> face_side_tags(const Brep& brep, FaceId face);
// TFs between the regions tagged a and b, in either order (kNoTag = outside); O(#TF).
std::vector<FaceId> faces_between(const Brep& brep, Tag a, Tag b);
// TFs whose input surface tag is `tag` (a boundary patch); O(#TF).
std::vector<FaceId> faces_with_surface_tag(const Brep& brep, Tag tag);
// The TEs bounding a TF with their orientation in its loops (the face lies to the left).
std::vector<EdgeUse> face_boundary(const Brep& brep, FaceId face);
// The TFUs of a shell (reversed = the TF's normal points into the shell's region) and its §9 check.
std::span<const FaceUse> shell_faces(const Brep& brep, ShellId shell);
const ShellCheck& shell_check(const Brep& brep, ShellId shell);
// Every shell closed, orientable and connected, every region's shells found: remeshable.
bool shells_ok(const Brep& brep);

// ---- remesh ----

struct RemeshOutput {
    Brep brep;                         // the BRep of the input the new mesh was built from
    // Tets (positively oriented). cell_tag = the region's input tag (TR index + 1 when untagged);
    // facets = the new boundary and interface triangles, facet_tag per Options::carry_surface_tags.
    VolumeMesh mesh;
    IdVector<CellId, RegionId> cell_region;  // the TR of brep each tet fills
    IdVector<FacetId, FaceId> facet_face;    // the TF of brep each new triangle lies on
    RemeshReport report;                     // quality, region volumes, verification
    std::vector<std::string> notes;          // extraction notes
};

// Extracts the BRep of a tagged volume mesh and remeshes it with TetGen. The boundary and the
// interfaces are kept (unless options.remesh.refine_surface), so each region's volume is kept.
// Throws InvalidInput (bad input, options or PLC), TetgenError, RemeshError (the result failed
// verification, naming what failed).
RemeshOutput remesh_volume(const VolumeMesh& mesh, const Options& options = {});
// Remeshes the regions of a BRep already extracted (e.g. from a surface). Same errors.
RemeshOutput remesh_brep(Brep brep, const Options& options = {});

// ---- results as plain arrays ----

// The new mesh for a solver: indices start at index_base. Vectors so that bindings can hand them
// over without a copy.
struct MeshArrays {
    std::vector<double> points;             // 3 * #points
    std::vector<std::int64_t> tets;         // 4 * #tets
    std::vector<Tag> tet_tags;              // #tets: region tag
    std::vector<std::int64_t> triangles;    // 3 * #triangles (boundary and interface triangles)
    std::vector<Tag> triangle_tags;         // #triangles: patch tag (see carry_surface_tags)
    std::vector<std::int32_t> triangle_face;  // #triangles: TF index (0-based) of brep
};
MeshArrays to_arrays(const RemeshOutput& out, std::int64_t index_base = 0);

// Quality of a tet mesh: per-tet minimum dihedral angle (degrees) and radius-edge ratio
// (circumradius / shortest edge, 0.612 for the regular tet). Tets other than `tet` are skipped.
struct Quality {
    double min_dihedral = 0, median_min_dihedral = 0;
    double max_radius_edge = 0, median_radius_edge = 0;
    std::size_t tets = 0, inverted = 0;  // inverted: non-positive signed volume
};
Quality tet_quality(const VolumeMesh& mesh);
// The same per tet, in the order of the tet cells (others skipped): the smallest dihedral angle
// (degrees, 0 when inverted) and the radius-edge ratio (infinite when inverted).
struct TetMeasures {
    std::vector<double> min_dihedral, radius_edge;
    std::size_t inverted = 0;
};
TetMeasures tet_measures(const VolumeMesh& mesh);
// Sum of |signed volume| of the cells of each tag; hexes/wedges/pyramids split as the boundary does.
std::vector<std::pair<Tag, double>> tag_volumes(const VolumeMesh& mesh);

}  // namespace meshbrep
