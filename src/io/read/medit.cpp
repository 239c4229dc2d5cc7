// Medit .mesh (ASCII) reader: keyword tokenizer over Vertices and the element blocks with refs,
// tolerant of its dialects (Dimension on one or two lines, missing End, skippable extras). O(file size).
#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "io/cell_kinds.hpp"
#include "io/read/medit_blocks.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"

namespace meshbrep::io {

namespace {

bool iequal(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
    return true;
}

// Keywords we do not use whose rows have a known number of tokens (dim: scaled by the dimension).
struct MeditSkip {
    const char* keyword;
    int tokens;
    bool per_dim;
};
const MeditSkip kSkips[] = {
    {"Corners", 1, false},          {"Ridges", 1, false},          {"RequiredVertices", 1, false},
    {"RequiredEdges", 1, false},    {"RequiredTriangles", 1, false}, {"RequiredQuadrilaterals", 1, false},
    {"RequiredTetrahedra", 1, false}, {"RequiredHexahedra", 1, false}, {"Normals", 1, true},
    {"Tangents", 1, true},          {"NormalAtVertices", 2, false}, {"TangentAtVertices", 2, false},
    {"NormalAtTriangleVertices", 3, false}, {"NormalAtQuadrilateralVertices", 3, false},
    {"TangentAtEdges", 3, false},
};

}  // namespace

MeshInput read_medit(const std::string& file, std::string_view data, const ReadOptions&) {
    Scanner sc(file, data);
    sc.set_comment('#');
    VolumeBuilder b;
    std::vector<std::string> notes;
    int dim = 3;
    bool have_version = false, have_vertices = false;
    std::uint64_t nverts = 0;
    std::uint32_t nodes[27];
    if (sc.at_end()) sc.fail("empty file (expected MeshVersionFormatted)");
    while (true) {
        auto kw = sc.token();
        if (kw.empty()) break;
        if (iequal(kw, "End")) break;
        if (iequal(kw, "MeshVersionFormatted")) {
            sc.integer_in(1, 4, "Medit version (MeshVersionFormatted)");
            have_version = true;
            continue;
        }
        if (!have_version && kw == "MFEM") {
            sc.skip_blanks();
            sc.fail("unsupported MFEM mesh variant 'MFEM " + Scanner::clip(sc.text().substr(sc.pos(), sc.text().find('\n', sc.pos()) - sc.pos())) +
                    "' (only 'MFEM mesh v1.0')");
        }
        if (!have_version) sc.fail("not a Medit mesh (expected MeshVersionFormatted, found '" + Scanner::clip(kw) + "')");
        if (iequal(kw, "Dimension")) {
            dim = static_cast<int>(sc.integer_in(2, 3, "Medit dimension"));
            continue;
        }
        if (iequal(kw, "Geometry")) {  // name of a geometry file
            sc.require_token("a geometry file name");
            continue;
        }
        if (iequal(kw, "Vertices")) {
            if (have_vertices) sc.fail("second Vertices block");
            have_vertices = true;
            auto n = static_cast<std::uint64_t>(sc.integer_in(0, static_cast<std::int64_t>(kMaxTableSize), "number of vertices"));
            if (n > sc.remaining() / (2 * (dim + 1)) + 1)
                sc.fail("number of vertices " + std::to_string(n) + " is more than the remaining " +
                        std::to_string(sc.remaining()) + " bytes can hold");
            nverts = n;
            b.reserve_points(n);
            for (std::uint64_t i = 0; i < n; ++i) {
                double x = sc.real("a vertex coordinate"), y = sc.real("a vertex coordinate");
                double z = dim == 3 ? sc.real("a vertex coordinate") : 0.0;
                sc.integer("a vertex ref");
                b.add_point(x, y, z);
            }
            continue;
        }
        const MeditBlock* blk = nullptr;
        for (const auto& k : kMeditBlocks)
            if (iequal(kw, k.keyword)) blk = &k;
        if (blk) {
            if (!have_vertices) sc.fail(std::string(blk->keyword) + " before Vertices");
            const ElementKind& k = blk->kind;
            auto n = static_cast<std::uint64_t>(sc.integer_in(0, static_cast<std::int64_t>(kMaxTableSize), std::string("number of ") + blk->keyword));
            if (n > sc.remaining() / (2 * (k.nodes + 1)) + 1)
                sc.fail(std::string("number of ") + blk->keyword + " " + std::to_string(n) + " is more than the remaining " +
                        std::to_string(sc.remaining()) + " bytes can hold");
            if (k.cls == ElementClass::cell) b.reserve_cells(n, k.corners);
            for (std::uint64_t e = 0; e < n; ++e) {
                for (int j = 0; j < k.nodes; ++j) {
                    auto v = sc.integer("a vertex index");
                    if (v < 1 || static_cast<std::uint64_t>(v) > nverts)
                        sc.fail(std::string(blk->keyword) + " " + std::to_string(e + 1) + ": vertex index " + std::to_string(v) +
                                " out of range [1, " + std::to_string(nverts) + "]");
                    if (j < k.corners) nodes[j] = static_cast<std::uint32_t>(v - 1);
                }
                auto ref = sc.integer_in(std::numeric_limits<Tag>::min() + 1, std::numeric_limits<Tag>::max(), "an element ref");
                b.add(k, nodes, static_cast<Tag>(ref));
            }
            continue;
        }
        const MeditSkip* skip = nullptr;
        for (const auto& s : kSkips)
            if (iequal(kw, s.keyword)) skip = &s;
        if (skip) {
            auto n = static_cast<std::uint64_t>(sc.integer_in(0, static_cast<std::int64_t>(kMaxTableSize), std::string("number of ") + skip->keyword));
            std::uint64_t width = static_cast<std::uint64_t>(skip->tokens) * (skip->per_dim ? dim : 1);
            if (n > sc.remaining() / (2 * width) + 1)
                sc.fail(std::string("number of ") + skip->keyword + " " + std::to_string(n) + " is more than the remaining bytes can hold");
            for (std::uint64_t i = 0; i < n * width; ++i) sc.real("a number");
            notes.push_back("skipped Medit block " + std::string(skip->keyword) + " (" + std::to_string(n) + " rows)");
            continue;
        }
        if (!kw.empty() && (std::isdigit(static_cast<unsigned char>(kw[0])) || kw[0] == '-' || kw[0] == '+' || kw[0] == '.'))
            sc.fail("expected a Medit keyword, found the number '" + Scanner::clip(kw) + "' (a block longer than its count?)");
        sc.fail("unknown Medit keyword '" + Scanner::clip(kw) + "' (its row width is unknown, so it cannot be skipped)");
    }
    if (!have_version) sc.fail("not a Medit mesh (no MeshVersionFormatted)");
    if (!have_vertices) sc.fail("no Vertices block");
    return b.finish("medit", std::move(notes));
}

}  // namespace meshbrep::io
