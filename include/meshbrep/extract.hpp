// The whole pipeline (DESIGN.md data flow): surface or volume mesh in, verified BRep out.
#pragma once

#include <string>
#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/conservation.hpp"
#include "meshbrep/mesh.hpp"
#include "meshbrep/spatial_order.hpp"
#include "meshbrep/surface_from_soup.hpp"
#include "meshbrep/verify.hpp"

namespace meshbrep {

struct ExtractOptions {
    double crease_deg = 30.0;
    double corner_deg = 45.0;
    WeldOptions weld;               // polygon soups only
    bool group_levels = false;      // surface path: one region id per level of the containment tree
    // Threads the stages may use (0: every hardware thread). The BRep is the same for any count.
    unsigned threads = 0;
    // Polygon soups only: the MFs in the input's order, or sorted along a Morton curve first
    // (faster on large inputs whose order is not spatially coherent; MF and MV ids, and the
    // choices that follow them, then follow the new order: triangle_polygon maps back). The
    // default, automatic, is morton for a soup; a surface or volume mesh keeps its order.
    TriangleOrder order = TriangleOrder::automatic;
    // The input's name in messages about its features (a file name; empty: the caller adds it).
    std::string input_name;
};

struct StageTime {
    std::string stage;  // read, weld, adjacency, orient, faces, edges, loops, shells, regions, verify, balance, write
    double seconds = 0;
};

struct ExtractResult {
    Brep brep;
    VerifyReport verify;
    std::vector<StageTime> timings;
    std::vector<std::string> notes;  // what was dropped or repaired, and why (never silent)
    IdVector<CellId, RegionId> cell_region;  // volume path: the TR of every cell (empty otherwise)
    IdVector<MeshVertexId, MeshVertexId> mesh_vertex_node;  // volume path: the input node of every MV
    // Where the TFs, TEs and TVs came from: "angles" (crease and corner), or the source of the
    // features given with the mesh (a file's entities, a reference mesh).
    std::string features = "angles";
    // Soup path: the input polygon of every MF (empty otherwise). In input order it is ascending.
    IdVector<MeshFaceId, PolygonId> triangle_polygon;
    // The order the MFs are in: input or morton (never automatic); input for a surface or volume mesh.
    TriangleOrder order = TriangleOrder::input;
    // What came in, what is on the BRep and what was dropped (its lines are also in notes); a balance
    // that does not hold is a problem in verify.
    Conservation conservation;
};

// Surface path. When mesh.triangle_regions is filled (it came from a volume), shells and regions
// come from the known sides (§7.1); otherwise from radial ordering and containment (§7.2).
ExtractResult extract_surface(const SurfaceMesh& mesh, const ExtractOptions& options = {});
// Polygon soup: weld, triangulate, drop degenerate/duplicate triangles, then the surface path.
ExtractResult extract_soup(const PolygonSoup& soup, const ExtractOptions& options = {});
// The same, freeing the soup's points once they are welded and its polygons and polygon tags after
// the weld (lower peak memory); its tag names stay.
ExtractResult extract_soup(PolygonSoup&& soup, const ExtractOptions& options = {});
// Volume path: boundary and interface faces, regions from the cell tags (§2, §7.1).
ExtractResult extract_volume(const VolumeMesh& mesh, const ExtractOptions& options = {});

}  // namespace meshbrep
