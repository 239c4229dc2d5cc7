// Mesh data model (DESIGN.md): a polygon soup, an (oriented or raw) surface triangulation, and a
// volume mesh with region-tagged cells. Plain tables; no behaviour beyond accessors.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "meshbrep/ids.hpp"

namespace meshbrep {

using Point = std::array<double, 3>;

// Input tags (region/material tags of cells, surface tags of faces). Not ids: any int32 value.
using Tag = std::int32_t;
inline constexpr Tag kNoTag = std::numeric_limits<Tag>::min();

using PolygonId = Id<struct PolygonTag>;
using FacetId = Id<struct FacetTag>;  // tagged surface element given with a volume mesh

// The region (TR) on each side of a mesh triangle; an invalid id means "outside".
struct RegionPair {
    RegionId front;  // the side the triangle's normal points to
    RegionId back;
    friend bool operator==(const RegionPair&, const RegionPair&) = default;
};

// Polygons given by the coordinates of their corners (paper §2: "polygonal surface model").
// Corners may be shared through indices (OBJ, OFF, PLY) or not at all (STL).
struct PolygonSoup {
    IdVector<MeshVertexId, Point> points;
    CsrList<PolygonId, MeshVertexId> polygons;  // >= 3 corners each
    IdVector<PolygonId, Tag> polygon_tag;       // empty, or one per polygon (kNoTag: none)
    std::map<Tag, std::string> tag_names;       // STL solid names, OBJ group names, ...
};

// Features given with a surface, in place of the crease and corner angles (a deformed mesh's
// angles no longer show them): the feature face of every MF, the MEs on feature curves (their two
// MVs, smaller first) and the MVs that are TVs. Empty: the features come from the angles.
struct SurfaceFeatures {
    IdVector<MeshFaceId, std::uint32_t> face;               // one per MF
    std::vector<std::array<MeshVertexId, 2>> curve_edges;   // sorted, no repeats
    std::vector<MeshVertexId> corners;                      // sorted, no repeats
    std::string source;                                     // where they came from, for the report
    bool empty() const { return face.empty(); }
};

// A surface triangulation: MV coordinates and MF triangles (paper §1).
struct SurfaceMesh {
    IdVector<MeshVertexId, Point> points;
    IdVector<MeshFaceId, std::array<MeshVertexId, 3>> triangles;
    IdVector<MeshFaceId, Tag> surface_tag;  // empty, or one per MF (kNoTag: none)
    IdVector<MeshFaceId, RegionPair> triangle_regions;  // empty (unknown), or the regions on each side of each MF
    std::map<Tag, std::string> tag_names;
    SurfaceFeatures features;  // empty unless given

    std::size_t num_vertices() const { return points.size(); }
    std::size_t num_triangles() const { return triangles.size(); }
    IdRange<MeshVertexId> vertex_ids() const { return points.ids(); }
    IdRange<MeshFaceId> triangle_ids() const { return triangles.ids(); }
    bool has_triangle_regions() const { return !triangle_regions.empty(); }
    bool has_surface_tags() const { return !surface_tag.empty(); }
};

// Linear cell kinds. Quadratic cells are read and reduced to their corner nodes.
// Corner order is the Gmsh/VTK one: tet 0-3; hex bottom 0-3, top 4-7 (4 above 0);
// wedge triangles 0-2 and 3-5 (3 above 0); pyramid base 0-3, apex 4.
enum class CellType : std::uint8_t { tet, hex, wedge, pyramid };

inline constexpr int corner_count(CellType t) {
    switch (t) {
        case CellType::tet: return 4;
        case CellType::hex: return 8;
        case CellType::wedge: return 6;
        case CellType::pyramid: return 5;
    }
    return 0;
}

inline constexpr const char* cell_type_name(CellType t) {
    switch (t) {
        case CellType::tet: return "tet";
        case CellType::hex: return "hex";
        case CellType::wedge: return "wedge";
        case CellType::pyramid: return "pyramid";
    }
    return "?";
}

// A BRep classification of a volume mesh's boundary by node ids, from the file's own entities or
// lent by a reference mesh with the same nodes: the feature face of each boundary triangle (its
// three nodes, ascending), the node pairs on feature curves and the nodes that are TVs.
struct NodeFeatures {
    std::vector<std::array<MeshVertexId, 3>> triangles;    // ascending nodes
    std::vector<std::uint32_t> triangle_face;              // one per triangle
    std::vector<std::array<MeshVertexId, 2>> curve_edges;  // ascending nodes
    std::vector<MeshVertexId> corners;
    std::string source;
    // A reference must match exactly; a file's own entities may cover only part of the boundary
    // (then the angles decide, with a note).
    bool strict = false;
    bool empty() const { return triangles.empty(); }
};

// A field the file carried: per node (NodeData / VTU PointData) or per cell (ElementData / CellData).
struct MeshField {
    int components = 1;           // values per node or cell
    std::vector<double> values;   // components x (num nodes or num cells), in the mesh's node / cell order; NaN where the file gave none
};

// A volume mesh: nodes, cells with one region tag each, and optional tagged surface elements
// (triangles and quads, corner nodes only) such as Gmsh physical surfaces or MFEM boundary elements.
struct VolumeMesh {
    IdVector<MeshVertexId, Point> points;
    IdVector<CellId, CellType> cell_type;
    CsrList<CellId, MeshVertexId> cell_nodes;  // corner nodes, order as in CellType
    IdVector<CellId, Tag> cell_tag;            // one per cell (kNoTag when the file had none)
    CsrList<FacetId, MeshVertexId> facet_nodes; // 3 or 4 corner nodes
    IdVector<FacetId, Tag> facet_tag;
    std::map<Tag, std::string> region_names;   // e.g. $PhysicalNames of dimension 3
    std::map<Tag, std::string> surface_names;  // dimension 2
    NodeFeatures features;                     // empty unless the file or a reference gave them
    std::map<std::string, MeshField> node_fields;  // by name
    std::map<std::string, MeshField> cell_fields;

    std::size_t num_cells() const { return cell_type.size(); }
    std::size_t num_facets() const { return facet_tag.size(); }
    IdRange<CellId> cell_ids() const { return cell_type.ids(); }
    IdRange<FacetId> facet_ids() const { return facet_tag.ids(); }
};

}  // namespace meshbrep
