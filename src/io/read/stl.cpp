// STL reader (raw triangulation, paper §2): binary or ASCII by the size rule 84 + 50n == file size,
// never by a "solid" header; ASCII `solid` blocks become polygon tags. One pass, O(bytes).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "util/huge_pages.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
    return true;
}

// The size rule: a binary STL holds exactly 84 + 50n bytes, n from bytes 80..83 (64-bit arithmetic).
bool binary_size_matches(std::string_view data, std::uint64_t& n) {
    if (data.size() < 84) return false;
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);  // little endian on every supported host
    n = count;
    return 84 + 50 * n == static_cast<std::uint64_t>(data.size());
}

// Text that starts with "solid" and holds no NUL byte: an ASCII STL (binary files almost always have NULs).
bool looks_ascii(std::string_view data) {
    std::size_t i = 0;
    while (i < data.size() && is_blank(data[i])) ++i;
    if (data.size() - i < 5 || !iequals(data.substr(i, 5), "solid")) return false;
    if (data.size() - i > 5 && !is_blank(data[i + 5])) return false;
    return std::memchr(data.data(), 0, data.size()) == nullptr;
}

MeshInput read_binary(const std::string& file, std::string_view data, std::uint64_t n) {
    if (n == 0) throw IoError(file, 0, "binary STL with 0 triangles");
    PolygonSoup soup;
    auto& pts = soup.points.raw();
    auto& offsets = soup.polygons.offsets();
    auto& items = soup.polygons.items();
    reserve_huge(pts, 3 * n);
    reserve_huge(offsets, n + 1);
    reserve_huge(items, 3 * n);
    pts.resize(3 * n);
    offsets.resize(n + 1);
    items.resize(3 * n);
    const char* p = data.data() + 84;
    for (std::uint64_t t = 0; t < n; ++t, p += 50) {
        float f[9];
        std::memcpy(f, p + 12, sizeof f);
        for (int k = 0; k < 9; ++k)
            if (!std::isfinite(f[k]))
                throw IoError(file, 0, "binary STL triangle " + std::to_string(t) + " (byte " +
                                           std::to_string(84 + 50 * t) + "): non-finite vertex coordinate");
        for (int c = 0; c < 3; ++c) pts[3 * t + c] = {f[3 * c], f[3 * c + 1], f[3 * c + 2]};
        offsets[t + 1] = static_cast<std::uint32_t>(3 * (t + 1));
        for (int c = 0; c < 3; ++c) items[3 * t + c] = MeshVertexId(static_cast<std::uint32_t>(3 * t + c));
    }
    MeshInput in{std::move(soup), {}};
    in.report.format = "stl-binary";
    in.report.elements["triangle"] = n;
    return in;
}

std::string trimmed(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && is_blank(s[b])) ++b;
    while (e > b && is_blank(s[e - 1])) --e;
    return std::string(s.substr(b, e - b));
}

MeshInput read_ascii(const std::string& file, std::string_view data) {
    Scanner sc(file, data);
    PolygonSoup soup;
    std::vector<std::string> solid_names;
    std::vector<Tag> tags;  // solid index per polygon
    bool in_solid = false;
    std::uint64_t facets = 0, polygons_over_3 = 0;
    auto& pts = soup.points.raw();
    // A rough upper bound of the facet count keeps reallocation away (a facet is >= ~60 bytes).
    reserve_huge(pts, data.size() / 64 * 3 + 3);
    reserve_huge(soup.polygons.items(), data.size() / 64 * 3 + 3);
    reserve_huge(soup.polygons.offsets(), data.size() / 192 + 2);
    reserve_huge(tags, data.size() / 192 + 1);
    while (true) {
        auto t = sc.token();
        if (t.empty()) break;
        if (iequals(t, "facet")) {
            if (!in_solid && solid_names.empty()) sc.fail("'facet' before 'solid'");
            std::uint64_t facet_line = sc.line();
            auto w = sc.require_token("'normal' or 'outer'");
            if (iequals(w, "normal")) {
                for (int k = 0; k < 3; ++k) sc.real("a normal component");
                w = sc.require_token("'outer'");
            }
            if (!iequals(w, "outer")) sc.fail("expected 'outer loop', found '" + Scanner::clip(w) + "'");
            w = sc.require_token("'loop'");
            if (!iequals(w, "loop")) sc.fail("expected 'outer loop', found 'outer " + Scanner::clip(w) + "'");
            std::size_t corners = 0;
            while (true) {
                w = sc.require_token("'vertex' or 'endloop'");
                if (w == "vertex" || iequals(w, "vertex")) {
                    Point x;
                    x[0] = sc.real("a vertex coordinate");
                    x[1] = sc.real("a vertex coordinate");
                    x[2] = sc.real("a vertex coordinate");
                    soup.polygons.push_item(MeshVertexId(static_cast<std::uint32_t>(pts.size())));
                    pts.push_back(x);
                    ++corners;
                    if (pts.size() >= std::numeric_limits<std::uint32_t>::max())
                        sc.fail("too many vertices for 32-bit ids");
                } else if (iequals(w, "endloop")) {
                    break;
                } else {
                    sc.fail("expected 'vertex' or 'endloop', found '" + Scanner::clip(w) + "'");
                }
            }
            if (corners < 3)
                sc.fail_at(facet_line, "facet with " + std::to_string(corners) + " vertices (at least 3 needed)");
            if (corners > 3) ++polygons_over_3;
            w = sc.require_token("'endfacet'");
            if (!iequals(w, "endfacet")) sc.fail("expected 'endfacet', found '" + Scanner::clip(w) + "'");
            soup.polygons.close_row();
            tags.push_back(static_cast<Tag>(solid_names.size() - 1));
            ++facets;
        } else if (iequals(t, "solid")) {
            if (in_solid) sc.fail("'solid' inside a solid (missing 'endsolid')");
            solid_names.push_back(trimmed(sc.rest_of_line()));
            in_solid = true;
        } else if (iequals(t, "endsolid")) {
            if (!in_solid) sc.fail("'endsolid' without 'solid'");
            sc.rest_of_line();
            in_solid = false;
        } else {
            sc.fail("expected 'facet' or 'endsolid', found '" + Scanner::clip(t) + "'");
        }
    }
    if (facets == 0) sc.fail("ASCII STL without any facet");
    MeshInput in;
    in.report.format = "stl-ascii";
    in.report.elements["triangle"] = facets - polygons_over_3;
    if (polygons_over_3) in.report.elements["polygon"] = polygons_over_3;
    if (in_solid) in.report.notes.push_back("missing 'endsolid' at the end of the file");
    if (solid_names.size() > 1) {
        soup.polygon_tag.raw() = std::move(tags);
        for (std::size_t i = 0; i < solid_names.size(); ++i) soup.tag_names[static_cast<Tag>(i)] = solid_names[i];
        in.report.notes.push_back(std::to_string(solid_names.size()) + " solids kept as surface tags 0.." +
                                  std::to_string(solid_names.size() - 1));
    } else if (!solid_names[0].empty()) {
        in.report.notes.push_back("solid '" + Scanner::clip(solid_names[0]) + "'");
    }
    in.mesh = std::move(soup);
    return in;
}

}  // namespace

MeshInput read_stl(const std::string& file, std::string_view data, const ReadOptions&) {
    if (data.empty()) throw IoError(file, 0, "empty file");
    std::uint64_t n = 0;
    if (binary_size_matches(data, n)) return read_binary(file, data, n);
    if (looks_ascii(data)) return read_ascii(file, data);
    if (data.size() < 84)
        throw IoError(file, 0, "not an STL file: " + std::to_string(data.size()) +
                                   " bytes, too short for binary STL (84-byte header) and no ASCII 'solid'");
    throw IoError(file, 0, "binary STL size mismatch: header declares " + std::to_string(n) + " triangles (" +
                               std::to_string(84 + 50 * n) + " bytes) but the file has " +
                               std::to_string(data.size()) + " bytes (truncated or not STL)");
}

}  // namespace meshbrep::io
