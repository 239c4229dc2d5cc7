// The CLI's subcommands: each file registers one on the app; the action runs in its callback and
// throws on failure (main turns that into "meshbrep: error: ..." and a non-zero status).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "meshbrep/extract.hpp"

namespace meshbrep::cli {

void add_info_command(CLI::App& app);
void add_extract_command(CLI::App& app);
void add_remesh_command(CLI::App& app);

// --order input|morton (ExtractOptions::order) into NAME, the same on every command that builds a
// BRep; triangle_order(NAME) is the option (CLI11 has checked the name).
inline void add_order_option(CLI::App* cmd, std::string& name) {
    cmd->add_option("--order", name,
                    "polygon input: build the BRep on the triangles in the input's order (input, the default), or "
                    "sorted along a Morton curve of their centroids first (morton: faster on large files whose "
                    "triangles are not in a spatially coherent order; MF and MV ids then follow the new order, and "
                    "the JSON's mesh.triangle_polygon maps each triangle back to its input polygon)")
        ->check(CLI::IsMember({"input", "morton"}));
}

}  // namespace meshbrep::cli
