// Writers of a BRep for the programs users already have: Gmsh MSH 4.1 whose $Entities are the BRep
// (points = TVs, curves = TEs, surfaces = TFs, volumes = TRs) and VTU for ParaView/meshio.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/mesh.hpp"

namespace meshbrep {

// The volume mesh a BRep was extracted from (volume path), so that writers can emit its cells on
// their TRs. What extract hands over: the VolumeMesh it read, VolumeBoundary::cell_region, and,
// when the surface's MVs are not the volume's nodes with the same ids, the map between them.
struct VolumeCells {
    const VolumeMesh* mesh = nullptr;            // null: no volume cells (surface path)
    IdVector<CellId, RegionId> cell_region;      // the TR of every cell (all valid)
    // Surface MV -> volume node. Empty: found by coordinates (identity when the surface MV i is
    // volume node i; InvalidInput when a surface point is no node or two coincident nodes).
    IdVector<MeshVertexId, MeshVertexId> surface_node;
};

struct MshOptions {
    bool binary = false;                  // MSH 4.1 binary (little-endian host) instead of ASCII
    const VolumeCells* volume = nullptr;  // cells to classify on the TRs (volume path)
    // $PhysicalNames of dimension 3, by region tag. Empty: volume->mesh->region_names if any.
    std::map<Tag, std::string> region_names;
    // Dimension 2, by input surface tag. Empty: brep.mesh.tag_names, then volume surface_names.
    std::map<Tag, std::string> surface_names;
};

// Gmsh MSH 4.1. Entity tags are ids + 1 (TV i -> point i+1, TE -> curve, TF -> surface, TR ->
// volume). Bounding lists carry signs as Gmsh writes them: a curve lists its start TV positive
// and its end TV negative (a cycle: v, -v); a surface lists the TEUs of its loops, negative when
// reversed; a volume lists the TFUs of its shells, positive when the TF's normal points out of
// the volume. Each node is written once, in the entity of lowest dimension holding it; node tags
// are MV ids + 1 (volume path: volume node ids + 1). Elements: points (15) on TVs, lines (1) on
// TEs in chain order, triangles (2) on TFs, cells (4 tet, 5 hex, 6 wedge, 7 pyramid) on TRs.
// Physical groups: dim 3 one per region tag (tag = region tag; without any input tags, TR id + 1),
// dim 2 one per input surface tag; only positive tags become groups (Gmsh's rule), others are
// reported in the returned notes. Returns notes on what was left out, never silently.
std::vector<std::string> write_msh(std::ostream& out, const Brep& brep, const MshOptions& options = {});
// Throws IoError when the file cannot be written.
std::vector<std::string> write_msh(const std::string& path, const Brep& brep,
                                   const MshOptions& options = {});

struct VtuOptions {
    bool binary = true;                   // base64-encoded inline data; false: ASCII
    const VolumeCells* volume = nullptr;  // non-null: also write the volume cells (--vtu-volume)
};

// VTK XML UnstructuredGrid. Points: brep.mesh.points (volume cells: the volume's nodes). Cells:
// the MFs (triangles), then one line per ME of every TE (in chain order), then the volume cells.
// Cell data (Int32, -1 where it does not apply):
//   face          TF of a triangle
//   front_region  TR the triangle's normal points into; back_region the TR behind (-1 outside)
//   front_shell   TS that uses the TF reversed (it bounds the front side); back_shell: uses it
//                 same (the normal points out of that shell's region). A TF used twice by one
//                 shell (a sheet) has both equal.
//   shell         back_shell when there is one, else front_shell
//   edge          TE of a line
//   region        TR of a volume cell (only with volume cells)
// Point data: vertex (TV of the MV, -1 when it is none).
// Wedges are written in VTK's corner order (base triangle 0,2,1 facing away from 3,5,4).
void write_vtu(std::ostream& out, const Brep& brep, const VtuOptions& options = {});
void write_vtu(const std::string& path, const Brep& brep, const VtuOptions& options = {});

}  // namespace meshbrep
