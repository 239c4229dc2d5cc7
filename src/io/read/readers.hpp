// One reader per format. Each takes the file's name (for errors) and its whole content, fills the
// mesh and the report's format/elements/notes, and throws IoError(file, line, what) on bad input.
// Allocation is bounded by what the remaining bytes can hold, never by an unchecked header count.
#pragma once

#include <string>
#include <string_view>

#include "meshbrep/read.hpp"

namespace meshbrep::io {

// Surface formats -> PolygonSoup
MeshInput read_stl(const std::string& file, std::string_view data, const ReadOptions& options);
MeshInput read_obj(const std::string& file, std::string_view data, const ReadOptions& options);
MeshInput read_off(const std::string& file, std::string_view data, const ReadOptions& options);
MeshInput read_ply(const std::string& file, std::string_view data, const ReadOptions& options);

// Volume formats -> VolumeMesh (a surface-only MSH/VTK file gives a VolumeMesh with no cells and
// its triangles/quads as facets; read_mesh turns that into a PolygonSoup).
MeshInput read_msh(const std::string& file, std::string_view data, const ReadOptions& options);
MeshInput read_medit(const std::string& file, std::string_view data, const ReadOptions& options);
MeshInput read_meshb(const std::string& file, std::string_view data, const ReadOptions& options);
MeshInput read_mfem(const std::string& file, std::string_view data, const ReadOptions& options);
MeshInput read_vtk(const std::string& file, std::string_view data, const ReadOptions& options);
MeshInput read_vtu(const std::string& file, std::string_view data, const ReadOptions& options);
MeshInput read_abaqus(const std::string& file, std::string_view data, const ReadOptions& options);
// TetGen: FILE is any of X.node / X.ele / X.face; the siblings are loaded by the reader.
MeshInput read_tetgen(const std::string& file, std::string_view data, const ReadOptions& options);

}  // namespace meshbrep::io
