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
    std::string format;           // empty: from the extension (.msh .mesh .vtu .node/.ele/.face)
    std::string msh_version = "4.1";  // "4.1" or "2.2"
};

// The formats write_volume_mesh knows, by extension.
bool is_volume_output(const std::string& path);

void write_volume_mesh(const std::string& path, const VolumeMesh& mesh, const WriteOptions& options = {});

struct Brep;
struct RemeshResult;

// The output of remesh (meshbrep/remesh.hpp) from this BRep, as write_volume_mesh writes its mesh
// plus the BRep: MSH 4.1 has the BRep as $Entities (point i+1 = TV i, curve = TE, surface = TF,
// volume = TR, bounded as write_msh bounds them) with a point element on each TV, the line
// elements of each TE's chain, the triangles on their TFs and the tets on their TRs; physical
// volumes = the region tags, physical surfaces = the facets' surface tags (positive ones), with
// their names. The VTU also gets cell data `face` (the TF id of each triangle, -1 on tets).
void write_remesh(const std::string& path, const Brep& brep, const RemeshResult& result,
                  const WriteOptions& options = {});

// TetGen PLC files: `.poly` (nodes inline) or `.smesh` (nodes in the `.node` beside it, written
// too). Facet markers, holes and the region list (seed, attribute, max volume) as TetGen reads them.
void write_poly(const std::string& path, const Plc& plc);

}  // namespace meshbrep
