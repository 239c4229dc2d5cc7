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
void add_transfer_command(CLI::App& app);

// --order auto|input|morton (ExtractOptions::order) into NAME, the same on every command that builds
// a BRep; triangle_order(NAME) is the option (CLI11 has checked the name).
inline void add_order_option(CLI::App* cmd, std::string& name) {
    cmd->add_option("--order", name,
                    "polygon input: build the BRep on the triangles sorted along a Morton curve of their centroids "
                    "(morton; auto, the default, is morton for polygon input and the cells' order for a volume "
                    "mesh), so that every stage walks its tables in a spatially coherent order, or in the file's "
                    "own order (input). With morton, MF and MV ids follow the new order, and the JSON's "
                    "mesh.triangle_polygon maps each triangle back to its input polygon")
        ->check(CLI::IsMember({"auto", "input", "morton"}));
}

}  // namespace meshbrep::cli
