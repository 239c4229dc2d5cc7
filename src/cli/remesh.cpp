#include "cli/commands.hpp"

namespace meshbrep::cli {

void add_remesh_command(CLI::App& app) {
    (void)app;  // registered by the TetGen remesh work
}

}  // namespace meshbrep::cli
