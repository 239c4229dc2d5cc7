// The pictures extract and remesh write (--png, --view; --html and remesh's --report): their
// options and what goes into them.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "meshbrep/remesh.hpp"
#include "meshbrep/view.hpp"

namespace meshbrep::cli {

// --png F and --view DIR on cmd; `what` says what the picture shows ("the BRep").
void add_png_options(CLI::App* cmd, std::string& png, std::string& view, const std::string& what);

// The file name without its folder: the HTML page's title.
std::string file_title(const std::string& path);

// remesh --report: the quality of the input's tets (input: null for a surface) and of the output's,
// the regions before and after, the verification's checks and problems, and the `worst` output
// tets of the smallest dihedral angle (ties: the lower index first). O(#tets log worst).
HtmlReport remesh_html_report(const VolumeMesh* input, const RemeshResult& result, std::size_t worst = 50);

}  // namespace meshbrep::cli
