// Writing volume meshes (remesh output) and TetGen PLCs. Cells carry their region tag (MSH physical
// volume, Medit ref, VTU cell data `region`, TetGen .ele attribute); facets carry their tag (MSH
// physical surface, Medit ref, VTU cell data `surface_tag`, TetGen .face marker). Throws IoError.
#pragma once

#include <string>
#include <vector>

#include "meshbrep/mesh.hpp"
#include "meshbrep/plc.hpp"

namespace meshbrep {

struct WriteOptions {
    std::string format;           // empty: from the extension (.msh .mesh .vtu .inp .node/.ele/.face)
    std::string msh_version = "4.1";  // "4.1" or "2.2"
    // Abaqus .inp: the node field (one component) written as *INITIAL CONDITIONS, TYPE=TEMPERATURE;
    // empty: none. A name the mesh does not have is an IoError (nothing written).
    std::string temperature_field;
};

// The formats write_volume_mesh knows, by extension.
bool is_volume_output(const std::string& path);

// Every node and cell field goes out too: MSH $NodeData / $ElementData, VTU PointData / CellData.
// Returns notes: the fields a format cannot hold (Medit, TetGen; .inp keeps only the temperature).
// .inp: an Abaqus / CalculiX mesh deck (*NODE, *ELEMENT per region, *NSET and *SURFACE per
// surface tag; docs/formats.md), to *INCLUDE in an analysis deck.
std::vector<std::string> write_volume_mesh(const std::string& path, const VolumeMesh& mesh,
                                           const WriteOptions& options = {});

struct Brep;
struct RemeshResult;

// The output of remesh (meshbrep/remesh.hpp) from this BRep, as write_volume_mesh writes its mesh
// plus the BRep: MSH 4.1 has the BRep as $Entities (point i+1 = TV i, curve = TE, surface = TF,
// volume = TR, bounded as write_msh bounds them) with a point element on each TV, the line
// elements of each TE's chain, the triangles on their TFs and the tets on their TRs; physical
// volumes = the region tags, physical surfaces = the facets' surface tags (positive ones), with
// their names. The VTU also gets cell data `face` (the TF id of each triangle, -1 on tets).
// The fields of result.mesh as write_volume_mesh writes them (MSH: $ElementData on the tets only);
// returns its notes.
std::vector<std::string> write_remesh(const std::string& path, const Brep& brep, const RemeshResult& result,
                                      const WriteOptions& options = {});

// TetGen PLC files: `.poly` (nodes inline) or `.smesh` (nodes in the `.node` beside it, written
// too). Facet markers, holes and the region list (seed, attribute, max volume) as TetGen reads them.
void write_poly(const std::string& path, const Plc& plc);

}  // namespace meshbrep
