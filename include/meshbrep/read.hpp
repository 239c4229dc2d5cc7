// Reading meshes: format by extension or content (or forced), `.gz` for every format.
// Every reader parses from memory and throws IoError("FILE", line, what) on bad input.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "meshbrep/mesh.hpp"

namespace meshbrep {

struct ReadOptions {
    std::string format;        // empty: by extension, then content; else one of format_names()
    std::string region_array;  // VTK/VTU cell-data array holding the region tag (empty: default)
    // Threads for parsing big ASCII tables (0: every hardware thread); the result is the same for
    // any count. Used by the MSH reader's ASCII tables (2.2 nodes and elements, 4.1 node and cell blocks).
    unsigned threads = 0;
    // Map large uncompressed files (read-only, private) instead of copying them into memory:
    // faster and no fresh memory for the bytes. A file truncated by another program while it is
    // read then raises SIGBUS (the CLI reports it as an error naming the file); false reads a copy.
    bool map_files = true;
};

// What a reader saw, for `meshbrep info` and for reporting anything that was dropped.
struct ReadReport {
    std::string path;
    std::string format;            // e.g. "stl-binary", "msh-4.1-ascii", "medit"
    std::uint64_t bytes = 0;       // uncompressed size
    std::map<std::string, std::uint64_t> elements;  // element counts per type name as read
    std::vector<std::string> notes;  // ignored sections, skipped elements and why
    double seconds = 0;
};

struct MeshInput {
    std::variant<PolygonSoup, VolumeMesh> mesh;  // surface formats give a soup, volume formats a VolumeMesh
    ReadReport report;
    bool is_volume() const { return std::holds_alternative<VolumeMesh>(mesh); }
};

// Names accepted by ReadOptions::format and `--format`.
const std::vector<std::string>& format_names();

MeshInput read_mesh(const std::string& path, const ReadOptions& options = {});

}  // namespace meshbrep
