// --features-from REF on the commands that build a BRep: a mesh with the same node ids (the
// undeformed mesh, or the previous cycle's output) lends its BRep to the input.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "meshbrep/extract.hpp"
#include "meshbrep/read.hpp"

namespace meshbrep::cli {

void add_features_option(CLI::App* cmd, std::string& reference);

// When REFERENCE is given: reads it, extracts its BRep (from its own entities where it has them,
// else by OPTIONS' angles) and sets IN's features to it. IN must be a volume mesh (its node ids
// are what the two share). Throws InvalidInput naming INPUT or REFERENCE on a mismatch.
void lend_features(const std::string& reference, const std::string& input, MeshInput& in, const ReadOptions& read,
                   const ExtractOptions& options);

// The line the commands print: where the TFs, TEs and TVs came from.
std::string features_line(const ExtractResult& result, const ExtractOptions& options);

}  // namespace meshbrep::cli
