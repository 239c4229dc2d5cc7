// MFEM mesh v1.0 reader: elements (attribute = region tag), boundary elements (attribute = surface
// tag) and the vertices block. MFEM corner orders are Gmsh's (prism too, whose VTK order differs). O(file size).
#include <string>
#include <vector>

#include "io/cell_kinds.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"

namespace meshbrep::io {

namespace {

// MFEM geometry types (fem/geom.hpp).
ElementKind mfem_kind(std::int64_t g) {
    switch (g) {
        case 0: return skipped_kind(1, "point");
        case 1: return skipped_kind(2, "line2");
        case 2: return facet_kind(3, 3, "tri3");
        case 3: return facet_kind(4, 4, "quad4");
        case 4: return cell_kind(CellType::tet, 4, "tet4");
        case 5: return cell_kind(CellType::hex, 8, "hex8");
        case 6: return cell_kind(CellType::wedge, 6, "wedge6");
        case 7: return cell_kind(CellType::pyramid, 5, "pyramid5");
        default: return {};
    }
}

}  // namespace

MeshInput read_mfem(const std::string& file, std::string_view data, const ReadOptions&) {
    Scanner sc(file, data);
    sc.set_comment('#');
    if (sc.at_end()) sc.fail("empty file (expected 'MFEM mesh v1.0')");
    auto header = sc.rest_of_line();
    while (!header.empty() && (header.back() == ' ' || header.back() == '\t')) header.remove_suffix(1);
    if (header.starts_with("MFEM NC mesh")) sc.fail_at(1, "nonconforming MFEM meshes are not supported (only 'MFEM mesh v1.0')");
    if (!header.starts_with("MFEM mesh")) sc.fail_at(1, "not an MFEM mesh (expected 'MFEM mesh v1.0')");
    if (header != "MFEM mesh v1.0")
        sc.fail_at(1, "unsupported MFEM mesh version '" + Scanner::clip(header) + "' (only 'MFEM mesh v1.0')");

    VolumeBuilder b;
    std::vector<std::string> notes;
    struct Row {
        Tag attr;
        ElementKind kind;
        std::uint64_t line;
        std::uint32_t v[8];
    };
    std::vector<Row> rows[2];  // elements, boundary: kept until the vertex count is known
    bool have[3] = {false, false, false};
    std::int64_t dim = 0;
    std::uint64_t nverts = 0;
    while (true) {
        auto kw = sc.token();
        if (kw.empty()) break;
        if (kw == "dimension") {
            dim = sc.integer_in(1, 3, "MFEM dimension");
        } else if (kw == "elements" || kw == "boundary") {
            int which = kw == "elements" ? 0 : 1;
            if (have[which]) sc.fail("second '" + std::string(kw) + "' section");
            have[which] = true;
            auto n = static_cast<std::uint64_t>(sc.integer_in(0, static_cast<std::int64_t>(kMaxTableSize), "number of " + std::string(kw)));
            if (n > sc.remaining() / 6 + 1)
                sc.fail("number of " + std::string(kw) + " " + std::to_string(n) + " is more than the remaining " +
                        std::to_string(sc.remaining()) + " bytes can hold");
            rows[which].reserve(static_cast<std::size_t>(n));
            for (std::uint64_t i = 0; i < n; ++i) {
                Row r{};
                r.attr = static_cast<Tag>(sc.integer_in(std::numeric_limits<Tag>::min() + 1, std::numeric_limits<Tag>::max(), "an attribute"));
                auto g = sc.integer("a geometry type");
                r.line = sc.line();
                r.kind = mfem_kind(g);
                if (r.kind.nodes == 0) sc.fail("unknown MFEM geometry type " + std::to_string(g));
                for (int j = 0; j < r.kind.nodes; ++j) {
                    auto v = sc.integer_in(0, static_cast<std::int64_t>(kMaxTableSize) - 1, "a vertex index");
                    r.v[j] = static_cast<std::uint32_t>(v);
                }
                rows[which].push_back(r);
            }
        } else if (kw == "vertices") {
            if (have[2]) sc.fail("second 'vertices' section");
            have[2] = true;
            auto n = static_cast<std::uint64_t>(sc.integer_in(0, static_cast<std::int64_t>(kMaxTableSize), "number of vertices"));
            nverts = n;
            auto next = sc.peek_token();
            if (next == "nodes" || next.empty())
                sc.fail("curved MFEM mesh (vertex coordinates given by a 'nodes' grid function) is not supported");
            auto sdim = sc.integer_in(1, 3, "vertex space dimension");
            if (n > sc.remaining() / static_cast<std::uint64_t>(2 * sdim) + 1)
                sc.fail("number of vertices " + std::to_string(n) + " is more than the remaining " +
                        std::to_string(sc.remaining()) + " bytes can hold");
            b.reserve_points(n);
            for (std::uint64_t i = 0; i < n; ++i) {
                double c[3] = {0, 0, 0};
                for (std::int64_t k = 0; k < sdim; ++k) c[k] = sc.real("a vertex coordinate");
                b.add_point(c[0], c[1], c[2]);
            }
        } else if (kw == "mfem_serial_mesh_end" || kw == "mfem_mesh_end") {
            break;
        } else {
            sc.fail("unexpected '" + Scanner::clip(kw) + "' in an MFEM mesh (expected dimension, elements, boundary or vertices)");
        }
    }
    if (!have[0]) sc.fail("no 'elements' section");
    if (!have[2]) sc.fail("no 'vertices' section");
    (void)dim;
    b.reserve_cells(rows[0].size(), rows[0].empty() ? 4 : rows[0][0].kind.corners);
    for (int which = 0; which < 2; ++which)
        for (const auto& r : rows[which]) {
            for (int j = 0; j < r.kind.nodes; ++j)
                if (r.v[j] >= nverts)
                    sc.fail_at(r.line, "vertex index " + std::to_string(r.v[j]) + " out of range [0, " +
                                           std::to_string(nverts) + ")");
            if (which == 1 && r.kind.cls == ElementClass::cell)
                sc.fail_at(r.line, "a volume element in the boundary section");
            b.add(r.kind, r.v, r.attr);
        }
    return b.finish("mfem-1.0", std::move(notes));
}

}  // namespace meshbrep::io
