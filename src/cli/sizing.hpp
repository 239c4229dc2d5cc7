// The sizing options of `remesh`: --size, --region-size, --hausdorff, --gradation (the surface
// remeshing's target edge lengths) and --volume-sizing (TetGen's volume bound per region from its
// size), their checks, and the lines the report prints about them.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/plc.hpp"
#include "meshbrep/mesh.hpp"
#include "meshbrep/surface_sizing.hpp"

namespace meshbrep::cli {

struct SizingArgs {
    std::string size;                      // H, auto or empty
    std::vector<std::string> region_size;  // TAG=H
    double hausdorff = 0, gradation = 2;
    std::string size_field;                // NAME of a node field: the sizes
    std::string volume_sizing = "on", keep_volumes = "on";
    CLI::Option* hausdorff_option = nullptr;
    CLI::Option* gradation_option = nullptr;
    CLI::Option* volume_option = nullptr;
    CLI::Option* keep_option = nullptr;
};

void add_sizing_options(CLI::App* cmd, SizingArgs& args);

// "TAG=V" of OPTION (--region-size, --region-max-volume), V positive and finite; else a
// CLI::ValidationError naming OPTION (WHAT names V in it).
std::pair<Tag, double> parse_tag_value(const char* option, const char* what, const std::string& s);

struct Sizing {
    bool remesh = false;        // --size, --region-size, --hausdorff or --size-field: the surface is remeshed
    std::string size_field;     // --size-field NAME (empty: none)
    std::string only_remesh;    // an option given that means something only when it is (empty: none)
    double size = 0;            // --size H; 0: auto (the input's median edge length)
    SurfaceSizingOptions options;  // the size is set once the BRep is known
    bool volumes = true;        // --volume-sizing on
    bool keep_volumes = true;   // --keep-volumes on
};

// The values checked; a bad one is a CLI::ValidationError naming its option (status 2).
Sizing parse_sizing(const SizingArgs& args);


// The report's line on the sizes: their range and what made them smaller than asked.
std::string sizes_line(const Brep& brep, const SurfaceSizingOptions& options, const SurfaceSizes& sizes);

}  // namespace meshbrep::cli
