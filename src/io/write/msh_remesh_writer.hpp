// Internal: the MSH 4.1 remesh output whose $Entities are the BRep (write_remesh's MSH 4.1 part).
#pragma once

#include <string>

#include "meshbrep/brep.hpp"
#include "meshbrep/remesh.hpp"

namespace meshbrep::io {

// False (nothing written) when an output triangle has no TF or a tet no TR: such a mesh cannot be
// classified on the BRep, and the caller writes it without.
bool write_msh4_remesh(const std::string& path, const Brep& brep, const RemeshResult& result);

}  // namespace meshbrep::io
