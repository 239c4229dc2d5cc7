// Format dispatch: forced (--format), else by extension, else by content. `.gz` is handled by
// load_file for every format.
#include <algorithm>
#include <cstring>

#include "io/read/file_bytes.hpp"
#include "io/read/readers.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/read.hpp"
#include "util/stopwatch.hpp"

namespace meshbrep {

namespace {

using Reader = MeshInput (*)(const std::string&, std::string_view, const ReadOptions&);

struct Format {
    const char* name;
    Reader reader;
};

const Format kFormats[] = {
    {"stl", io::read_stl},       {"obj", io::read_obj},       {"off", io::read_off},
    {"ply", io::read_ply},       {"msh", io::read_msh},       {"medit", io::read_medit},
    {"meshb", io::read_meshb},
    {"mfem", io::read_mfem},     {"vtk", io::read_vtk},       {"vtu", io::read_vtu},
    {"abaqus", io::read_abaqus}, {"tetgen", io::read_tetgen},
};

Reader reader_for(const std::string& name) {
    for (const auto& f : kFormats)
        if (name == f.name) return f.reader;
    return nullptr;
}

bool starts_with_word(std::string_view data, std::string_view word) {
    std::size_t i = 0;
    while (i < data.size() && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) ++i;
    return data.substr(i, word.size()) == word;
}

// A binary STL by the size rule: 84 + 50n bytes, n in bytes 80..83 (64-bit arithmetic).
bool binary_stl_size(std::string_view data) {
    if (data.size() < 84) return false;
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    return 84 + 50 * static_cast<std::uint64_t>(n) == data.size();
}

// A Medit binary header: the word 1 in either byte order, then a version from 1 to 4.
bool meshb_header(std::string_view data) {
    if (data.size() < 8) return false;
    std::uint32_t w[2];
    std::memcpy(w, data.data(), 8);
    if (w[0] == 0x01000000u) w[1] = __builtin_bswap32(w[1]);
    else if (w[0] != 1) return false;
    return w[1] >= 1 && w[1] <= 4;
}

// The first keyword of a text that looks like OBJ (comments skipped).
bool looks_like_obj(std::string_view data) {
    std::size_t i = 0;
    while (i < data.size()) {
        while (i < data.size() && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) ++i;
        if (i < data.size() && data[i] == '#') {
            while (i < data.size() && data[i] != '\n') ++i;
            continue;
        }
        break;
    }
    for (std::string_view kw : {"v ", "o ", "g ", "mtllib ", "vn ", "vt ", "usemtl "})
        if (data.substr(i, kw.size()) == kw) return true;
    return false;
}

// The format named by the content, or "" when the content says nothing clear.
std::string format_from_content(std::string_view data) {
    if (binary_stl_size(data)) return "stl";
    if (meshb_header(data)) return "meshb";
    if (starts_with_word(data, "MFEM mesh")) return "mfem";
    if (starts_with_word(data, "$MeshFormat")) return "msh";
    if (starts_with_word(data, "ply")) return "ply";
    if (starts_with_word(data, "# vtk DataFile")) return "vtk";
    if (data.find("<VTKFile") != std::string_view::npos && data.find("UnstructuredGrid") != std::string_view::npos)
        return "vtu";
    if (starts_with_word(data, "OFF") || starts_with_word(data, "COFF") || starts_with_word(data, "NOFF"))
        return "off";
    if (data.find("MeshVersionFormatted") != std::string_view::npos) return "medit";
    if (starts_with_word(data, "*HEADING") || starts_with_word(data, "*Heading") || starts_with_word(data, "*NODE") ||
        starts_with_word(data, "*Node"))
        return "abaqus";
    if (starts_with_word(data, "solid")) return "stl";
    if (looks_like_obj(data)) return "obj";
    return "";
}

std::string format_from_extension(const std::string& ext, std::string_view data) {
    if (ext == "stl") return "stl";
    if (ext == "obj") return "obj";
    if (ext == "off") return "off";
    if (ext == "ply") return "ply";
    if (ext == "msh") return "msh";
    if (ext == "mesh") return starts_with_word(data, "MFEM mesh") ? "mfem" : "medit";
    if (ext == "meshb") return "meshb";
    if (ext == "vtk") return "vtk";
    if (ext == "vtu") return "vtu";
    if (ext == "inp") return "abaqus";
    if (ext == "node" || ext == "ele" || ext == "face") return "tetgen";
    return "";
}

// A volume-format file with facets but no cells (a surface-only MSH or VTK) takes the surface path:
// facets -> polygons, facet tags -> polygon tags, surface names -> tag names.
void surface_only_volume_to_soup(MeshInput& in) {
    auto* vol = std::get_if<VolumeMesh>(&in.mesh);
    if (!vol || vol->num_cells() != 0 || vol->num_facets() == 0) return;
    PolygonSoup soup;
    soup.points = std::move(vol->points);
    soup.polygons.offsets() = std::move(vol->facet_nodes.offsets());
    soup.polygons.items() = std::move(vol->facet_nodes.items());
    bool tagged = false;
    for (Tag t : vol->facet_tag) tagged |= t != kNoTag;
    if (tagged) soup.polygon_tag.raw() = std::move(vol->facet_tag.raw());
    soup.tag_names = std::move(vol->surface_names);
    in.report.notes.push_back("no volume cells: " + std::to_string(soup.polygons.size()) +
                              " surface elements read as a polygon surface");
    in.mesh = std::move(soup);
}

}  // namespace

const std::vector<std::string>& format_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const auto& f : kFormats) v.emplace_back(f.name);
        return v;
    }();
    return names;
}

MeshInput read_mesh(const std::string& path, const ReadOptions& options) {
    const Stopwatch watch;
    const io::FileBytes bytes = io::load_file(path, options.map_files);
    const std::string_view data = bytes.view();
    std::string name = options.format;
    if (name.empty()) name = format_from_extension(io::extension_of(path), data);
    if (name.empty()) name = format_from_content(data);
    if (name.empty())
        throw IoError(path, 0, "unknown mesh format (use --format: stl, obj, off, ply, msh, medit, meshb, mfem, vtk, vtu, "
                               "abaqus, tetgen)");
    Reader reader = reader_for(name);
    if (!reader) throw IoError(path, 0, "unknown format name '" + name + "'");
    MeshInput in = reader(path, data, options);
    surface_only_volume_to_soup(in);
    in.report.path = path;
    in.report.bytes = data.size();
    in.report.seconds = watch.seconds();
    return in;
}

}  // namespace meshbrep
