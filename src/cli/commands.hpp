// The CLI's subcommands: each file registers one on the app; the action runs in its callback and
// throws on failure (main turns that into "meshbrep: error: ..." and a non-zero status).
#pragma once

#include <CLI/CLI.hpp>

namespace meshbrep::cli {

void add_info_command(CLI::App& app);
void add_extract_command(CLI::App& app);
void add_remesh_command(CLI::App& app);

}  // namespace meshbrep::cli
