// `meshbrep info INPUT`: what was read (format, counts per element type, timings).
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "meshbrep/read.hpp"

namespace meshbrep::cli {

void add_info_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("info", "Summarise a mesh file: format, counts, bounding box, what was dropped");
    struct Args {
        std::string input;
        ReadOptions read;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("INPUT", args->input, "mesh file (any supported format, optionally .gz)")->required();
    cmd->add_option("--format", args->read.format, "force the input format instead of guessing it");
    cmd->callback([args] {
        MeshInput in = read_mesh(args->input, args->read);
        std::cout << "file: " << in.report.path << "\nformat: " << in.report.format << "\n";
        for (const auto& [type, n] : in.report.elements) std::cout << "  " << type << ": " << n << "\n";
        for (const auto& note : in.report.notes) std::cout << "note: " << note << "\n";
        std::printf("read: %.3f s\n", in.report.seconds);
    });
}

}  // namespace meshbrep::cli
