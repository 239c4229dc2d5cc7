// OFF reader (polygon model, paper §2): OFF/COFF/NOFF/CNOFF/STOFF headers, '#' comments, blank
// lines, polygons; per-vertex extras and per-face colours after the index list are ignored. O(bytes).
#include <vector>

#include "util/huge_pages.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {

MeshInput read_off(const std::string& file, std::string_view data, const ReadOptions&) {
    if (data.empty()) throw IoError(file, 0, "empty file");
    Scanner sc(file, data);
    sc.set_comment('#');
    std::string_view head = sc.token();
    if (head.empty()) sc.fail("no OFF header (only comments or blanks)");
    // Header: [ST][C][N][4][n]OFF; only 3-D coordinates are supported.
    std::string_view prefix = head;
    if (prefix.size() < 3 || prefix.substr(prefix.size() - 3) != "OFF")
        sc.fail("expected an OFF header (OFF, COFF, NOFF, ...), found '" + Scanner::clip(head) + "'");
    prefix.remove_suffix(3);
    if (prefix.starts_with("ST")) prefix.remove_prefix(2);
    if (prefix.starts_with("C")) prefix.remove_prefix(1);
    if (prefix.starts_with("N")) prefix.remove_prefix(1);
    if (!prefix.empty())
        sc.fail("unsupported OFF variant '" + Scanner::clip(head) + "' (only 3-D OFF, COFF, NOFF, STOFF, CNOFF)");
    if (!sc.at_line_end()) {
        auto word = sc.peek_token();
        if (word == "BINARY") sc.fail("binary OFF is not supported");
    }
    std::uint64_t counts_line = 0;
    auto count = [&](std::string_view what) {
        auto v = sc.integer(what);
        counts_line = sc.line();
        if (v < 0) sc.fail(std::string(what) + " " + std::to_string(v) + " is negative");
        return static_cast<std::uint64_t>(v);
    };
    std::uint64_t nv = count("the vertex count");
    std::uint64_t nf = count("the face count");
    if (!sc.at_line_end()) count("the edge count");  // often there, never used
    sc.skip_line();
    // Each vertex needs at least "0 0 0\n" (6 bytes), each face "3 0 1 2\n" (8 bytes).
    std::uint64_t left = sc.remaining();
    if (nv > left / 6 || nf > left / 8 || 6 * nv + 8 * nf > left)
        sc.fail_at(counts_line, "header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                    " faces, more than the " + std::to_string(left) +
                                    " remaining bytes can hold (truncated file or wrong count)");
    if (nv >= std::numeric_limits<std::uint32_t>::max()) sc.fail_at(counts_line, "too many vertices for 32-bit ids");
    if (nf == 0) sc.fail_at(counts_line, "OFF without any face");
    PolygonSoup soup;
    auto& pts = soup.points.raw();
    reserve_huge(pts, nv);
    reserve_huge(soup.polygons.offsets(), nf + 1);
    reserve_huge(soup.polygons.items(), 3 * nf);
    pts.resize(nv);
    for (std::uint64_t i = 0; i < nv; ++i) {
        if (sc.at_end()) sc.fail("unexpected end of file: vertex " + std::to_string(i) + " of " + std::to_string(nv));
        for (int a = 0; a < 3; ++a) pts[i][a] = sc.real("a vertex coordinate");
        if (!sc.at_line_end()) sc.skip_line();  // normals, colours, texture coordinates
    }
    std::uint64_t triangles = 0, quads = 0;
    for (std::uint64_t f = 0; f < nf; ++f) {
        if (sc.at_end()) sc.fail("unexpected end of file: face " + std::to_string(f) + " of " + std::to_string(nf));
        std::int64_t n = sc.integer("a face's vertex count");
        if (n < 3) sc.fail("face " + std::to_string(f) + " with " + std::to_string(n) + " vertices (at least 3 needed)");
        if (static_cast<std::uint64_t>(n) > sc.remaining() / 2)
            sc.fail("face " + std::to_string(f) + " declares " + std::to_string(n) +
                    " vertices, more than the remaining bytes can hold");
        for (std::int64_t k = 0; k < n; ++k) {
            std::int64_t v = sc.integer("a vertex index");
            if (v < 0 || static_cast<std::uint64_t>(v) >= nv)
                sc.fail("face " + std::to_string(f) + ": vertex index " + std::to_string(v) + " out of range [0, " +
                        std::to_string(nv) + ")");
            soup.polygons.push_item(MeshVertexId(static_cast<std::uint32_t>(v)));
        }
        soup.polygons.close_row();
        triangles += n == 3;
        quads += n == 4;
        if (!sc.at_line_end()) sc.skip_line();  // face colour
    }
    MeshInput in;
    in.report.format = "off";
    in.report.elements["vertex"] = nv;
    if (triangles) in.report.elements["triangle"] = triangles;
    if (quads) in.report.elements["quad"] = quads;
    if (nf - triangles - quads) in.report.elements["polygon"] = nf - triangles - quads;
    if (!sc.at_end()) in.report.notes.push_back("data after the last face ignored (line " + std::to_string(sc.line()) + ")");
    in.mesh = std::move(soup);
    return in;
}

}  // namespace meshbrep::io
