// Internal: the Abaqus / CalculiX mesh deck of a volume mesh (write_volume_mesh's .inp).
#pragma once

#include <string>
#include <vector>

#include "meshbrep/mesh.hpp"

namespace meshbrep::io {

// Writes PATH; returns notes (without the path) (facets that bound no tet, nodes without a temperature). Throws
// IoError before writing anything when `temperature` names no one-component node field.
std::vector<std::string> write_abaqus(const std::string& path, const VolumeMesh& m, const std::string& temperature);

}  // namespace meshbrep::io
