// Umbrella header: the whole public API of meshbrep (readers, the BRep pipeline and its stages,
// writers, TetGen remeshing, and the in-memory API of api.hpp for a solver's remeshing loop).
#pragma once

#include "meshbrep/ids.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/mesh.hpp"
#include "meshbrep/brep.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/verify.hpp"
#include "meshbrep/shell_checks.hpp"
#include "meshbrep/plc.hpp"
#include "meshbrep/remesh.hpp"
#include "meshbrep/write.hpp"
#include "meshbrep/write_brep.hpp"
#include "meshbrep/json.hpp"
#include "meshbrep/api.hpp"
#include "meshbrep/features.hpp"
#include "meshbrep/surface_remesh.hpp"
#include "meshbrep/surface_distance.hpp"
#include "meshbrep/resurface.hpp"
#include "meshbrep/transfer.hpp"
#include "meshbrep/view.hpp"
