// Internal: the fields of a VolumeMesh (node_fields, cell_fields) in the volume writers. MSH 2.2
// and 4.1 share $NodeData / $ElementData; VTU gets PointData / CellData arrays in base64 Float64
// (exact, NaN included). Formats without fields get a note naming what was left out. O(values).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "io/write/text_out.hpp"
#include "meshbrep/mesh.hpp"

namespace meshbrep::io {

// A name as MSH quotes it: in double quotes, a quote inside turned into ', a newline into a space.
std::string msh_quoted(std::string name);

// Every field as one $NodeData or $ElementData section (time 0, step 0). Node i is tag i + 1;
// cell c is element tag cell_element[c], of NUM_ELEMENTS tagged 1 to NUM_ELEMENTS. Every node and
// every element has an entry, a missing value (and every element that is not a cell: points,
// lines, triangles) written as `nan`: meshio reads a section only when it covers them all.
void write_msh_fields(TextOut& o, const VolumeMesh& m, std::span<const std::uint64_t> cell_element, std::uint64_t num_elements);

// <PointData>...</PointData> with every node field (nothing when there is none).
void write_vtu_point_fields(TextOut& o, const VolumeMesh& m);
// The cell fields as DataArrays inside <CellData>: the cells first, then `extra` more grid cells
// (the triangles written after them) whose values are NaN. A field named as one of the writer's
// own arrays (`taken`: region, surface_tag, ...) is left out, its name returned.
std::vector<std::string> write_vtu_cell_fields(TextOut& o, const VolumeMesh& m, std::size_t extra,
                                               const std::vector<std::string>& taken);

// Throws IoError when a field's size is not its components times the nodes (cells).
void check_fields(const std::string& path, const VolumeMesh& m);

// "node fields a, b and cell field c not written (WHY)" for the fields not named in `written`;
// empty when nothing is left out.
std::string fields_not_written(const std::string& why, const VolumeMesh& m,
                               const std::vector<std::string>& written = {});

}  // namespace meshbrep::io
