// TetGen .node/.ele/.face reader: given any of X.node, X.ele, X.face, loads its siblings; 0- or
// 1-based numbering (the first .node index decides), first .ele attribute = region tag. O(file sizes).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "io/cell_kinds.hpp"
#include "io/read/file_bytes.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"

namespace meshbrep::io {

namespace {

// PATH with its extension (.node/.ele/.face, optionally + .gz) removed.
std::string tetgen_base(const std::string& path) {
    std::string p = path;
    if (p.size() > 3 && (p.ends_with(".gz") || p.ends_with(".GZ"))) p.resize(p.size() - 3);
    auto dot = p.rfind('.');
    auto slash = p.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return p;
    return p.substr(0, dot);
}

bool exists_file(const std::string& p) {
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec);
}

// The sibling X.EXT (or X.EXT.gz); empty when neither exists.
std::string sibling(const std::string& base, const char* ext) {
    std::string p = base + "." + ext;
    if (exists_file(p)) return p;
    if (exists_file(p + ".gz")) return p + ".gz";
    return {};
}

// Reads the remaining tokens of the current line (extra columns such as TetGen's -nn adjacency).
void skip_rest(Scanner& sc) {
    if (!sc.at_line_end()) sc.rest_of_line();
}

Tag tag_from_real(Scanner& sc, double v, const char* what) {
    if (v != std::floor(v) || v <= static_cast<double>(std::numeric_limits<Tag>::min()) ||
        v > static_cast<double>(std::numeric_limits<Tag>::max()))
        sc.fail(std::string(what) + " " + std::to_string(v) + " is not a 32-bit integer tag");
    return static_cast<Tag>(v);
}

}  // namespace

MeshInput read_tetgen(const std::string& file, std::string_view data, const ReadOptions& options) {
    std::string base = tetgen_base(file);
    std::string ext = extension_of(file);
    std::string node_path = ext == "node" ? file : sibling(base, "node");
    if (node_path.empty()) throw IoError(file, 0, "TetGen mesh needs its .node file (" + base + ".node not found)");
    std::string ele_path = ext == "ele" ? file : sibling(base, "ele");
    std::string face_path = ext == "face" ? file : sibling(base, "face");
    // the file given is DATA; its siblings are loaded here (the bytes live for the block reading them)
    auto load = [&](const std::string& p) { return p == file ? FileBytes() : load_file(p, options.map_files); };
    auto text_of = [&](const std::string& p, const FileBytes& bytes) { return p == file ? data : bytes.view(); };

    VolumeBuilder b;
    std::vector<std::string> notes;
    std::int64_t first = 0;
    std::uint64_t n = 0;
    {
        const FileBytes bytes = load(node_path);
        const std::string_view text = text_of(node_path, bytes);
        Scanner sc(node_path, text);
        sc.set_comment('#');
        if (sc.at_end()) sc.fail("empty .node file");
        n = static_cast<std::uint64_t>(sc.integer_in(0, static_cast<std::int64_t>(kMaxTableSize), "number of points"));
        auto dim = sc.integer_in(2, 3, "dimension");
        auto nattr = sc.integer_in(0, 1000, "number of point attributes");
        auto nmark = sc.integer_in(0, 1, "number of boundary markers");
        std::uint64_t width = 1 + static_cast<std::uint64_t>(dim + nattr + nmark);
        if (n > sc.remaining() / (2 * width) + 1)
            sc.fail("number of points " + std::to_string(n) + " is more than the remaining " + std::to_string(sc.remaining()) +
                    " bytes can hold");
        b.reserve_points(n);
        for (std::uint64_t i = 0; i < n; ++i) {
            auto idx = sc.integer("a point index");
            if (i == 0) {
                if (idx != 0 && idx != 1) sc.fail("the first point index must be 0 or 1, found " + std::to_string(idx));
                first = idx;
            } else if (idx != first + static_cast<std::int64_t>(i)) {
                sc.fail("point index " + std::to_string(idx) + " out of sequence (expected " +
                        std::to_string(first + static_cast<std::int64_t>(i)) + ")");
            }
            double x = sc.real("a coordinate"), y = sc.real("a coordinate"), z = dim == 3 ? sc.real("a coordinate") : 0.0;
            for (std::int64_t k = 0; k < nattr + nmark; ++k) sc.real("a point attribute or marker");
            b.add_point(x, y, z);
        }
    }
    auto vertex = [&](Scanner& sc, const char* what, std::uint64_t row) {
        auto v = sc.integer("a point index");
        if (v < first || static_cast<std::uint64_t>(v - first) >= n)
            sc.fail(std::string(what) + " " + std::to_string(row + static_cast<std::uint64_t>(first)) + ": point index " +
                    std::to_string(v) + " out of range [" + std::to_string(first) + ", " +
                    std::to_string(first + static_cast<std::int64_t>(n) - 1) + "]");
        return static_cast<std::uint32_t>(v - first);
    };
    std::uint32_t nodes[10];
    if (!ele_path.empty()) {
        const FileBytes bytes = load(ele_path);
        const std::string_view text = text_of(ele_path, bytes);
        Scanner sc(ele_path, text);
        sc.set_comment('#');
        if (sc.at_end()) sc.fail("empty .ele file");
        auto ne = static_cast<std::uint64_t>(sc.integer_in(0, static_cast<std::int64_t>(kMaxTableSize), "number of tetrahedra"));
        auto npt = sc.integer("nodes per tetrahedron");
        if (npt != 4 && npt != 10) sc.fail("nodes per tetrahedron must be 4 or 10, found " + std::to_string(npt));
        auto nattr = sc.integer_in(0, 1000, "number of tetrahedron attributes");
        ElementKind k = cell_kind(CellType::tet, static_cast<int>(npt), npt == 4 ? "tet4" : "tet10");
        if (ne > sc.remaining() / (2 * static_cast<std::uint64_t>(1 + npt + nattr)) + 1)
            sc.fail("number of tetrahedra " + std::to_string(ne) + " is more than the remaining " + std::to_string(sc.remaining()) +
                    " bytes can hold");
        b.reserve_cells(ne, 4);
        for (std::uint64_t e = 0; e < ne; ++e) {
            sc.integer("a tetrahedron index");
            for (int j = 0; j < npt; ++j) {
                auto v = vertex(sc, "tetrahedron", e);
                if (j < 4) nodes[j] = v;
            }
            Tag tag = kNoTag;
            for (std::int64_t a = 0; a < nattr; ++a) {
                double v = sc.real("a tetrahedron attribute");
                if (a == 0) tag = tag_from_real(sc, v, "region attribute");
            }
            skip_rest(sc);
            b.add(k, nodes, tag);
        }
    } else {
        notes.push_back("no .ele file: points" + std::string(face_path.empty() ? " only" : " and faces only"));
    }
    if (!face_path.empty()) {
        const FileBytes bytes = load(face_path);
        const std::string_view text = text_of(face_path, bytes);
        Scanner sc(face_path, text);
        sc.set_comment('#');
        if (sc.at_end()) sc.fail("empty .face file");
        auto nf = static_cast<std::uint64_t>(sc.integer_in(0, static_cast<std::int64_t>(kMaxTableSize), "number of faces"));
        auto nmark = sc.integer_in(0, 1, "number of boundary markers");
        if (nf > sc.remaining() / (2 * static_cast<std::uint64_t>(4 + nmark)) + 1)
            sc.fail("number of faces " + std::to_string(nf) + " is more than the remaining " + std::to_string(sc.remaining()) +
                    " bytes can hold");
        ElementKind k = facet_kind(3, 3, "tri3");
        for (std::uint64_t f = 0; f < nf; ++f) {
            sc.integer("a face index");
            for (int j = 0; j < 3; ++j) nodes[j] = vertex(sc, "face", f);
            Tag tag = kNoTag;
            if (nmark) tag = static_cast<Tag>(sc.integer_in(std::numeric_limits<Tag>::min() + 1, std::numeric_limits<Tag>::max(), "a boundary marker"));
            skip_rest(sc);
            b.add(k, nodes, tag);
        }
    }
    return b.finish("tetgen", std::move(notes));
}

}  // namespace meshbrep::io
