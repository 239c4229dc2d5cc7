#include "cli/commands.hpp"

namespace meshbrep::cli {

void add_extract_command(CLI::App& app) {
    (void)app;  // registered by the surface-BRep work
}

}  // namespace meshbrep::cli
