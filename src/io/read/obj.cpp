// Wavefront OBJ reader (polygon model, paper §2): `v` and `f` (v, v/vt, v//vn, v/vt/vn; negative
// relative indices), polygons of any size, g/o/usemtl groups as polygon tags. One pass, O(bytes).
#include <charconv>
#include <map>
#include <vector>

#include "util/huge_pages.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {

namespace {

struct ForwardRef {
    std::int64_t index;
    std::uint64_t line;
};

// Parses the vertex part of a face corner ("12", "12/3", "12//4", "-1/2/3").
std::int64_t corner_index(const Scanner& sc, std::string_view t) {
    std::size_t slash = t.find('/');
    std::string_view v = t.substr(0, slash);
    if (v.empty()) sc.fail("face corner '" + Scanner::clip(t) + "' without a vertex index");
    std::int64_t i = 0;
    auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), i);
    if (ec == std::errc::result_out_of_range) sc.fail("vertex index out of range: '" + Scanner::clip(t) + "'");
    if (ec != std::errc() || p != v.data() + v.size())
        sc.fail("expected a vertex index, found '" + Scanner::clip(t) + "'");
    return i;
}

}  // namespace

MeshInput read_obj(const std::string& file, std::string_view data, const ReadOptions&) {
    if (data.empty()) throw IoError(file, 0, "empty file");
    Scanner sc(file, data);
    sc.set_comment('#');
    PolygonSoup soup;
    auto& pts = soup.points.raw();
    std::vector<Tag> tags;
    std::map<std::string, Tag> tag_of_name;
    std::string obj_name, group_name, material;
    Tag current = kNoTag;
    bool group_dirty = false;
    std::vector<ForwardRef> forward;
    // Address space only (pages are touched as filled); vectors grow past it if needed.
    reserve_huge(pts, data.size() / 16 + 1);
    reserve_huge(soup.polygons.items(), data.size() / 4 + 1);
    reserve_huge(soup.polygons.offsets(), data.size() / 12 + 2);
    reserve_huge(tags, data.size() / 12 + 1);
    std::uint64_t faces = 0, triangles = 0, quads = 0, lines_skipped = 0, points_skipped = 0, other_skipped = 0;
    std::uint64_t texcoords = 0, normals = 0;
    auto rest_name = [&] {
        sc.skip_blanks();
        std::string_view r = sc.rest_of_line();
        std::size_t e = r.find('#');
        if (e != std::string_view::npos) r = r.substr(0, e);
        while (!r.empty() && (r.back() == ' ' || r.back() == '\t' || r.back() == '\r')) r.remove_suffix(1);
        return std::string(r);
    };
    while (!sc.at_end()) {
        std::string_view kw = sc.token();
        if (kw == "v") {
            Point x;
            for (int a = 0; a < 3; ++a) {
                if (sc.at_line_end()) sc.fail("vertex with " + std::to_string(a) + " coordinates (3 needed)");
                x[a] = sc.real("a vertex coordinate");
            }
            while (!sc.at_line_end()) sc.real("a vertex weight or colour");  // w or r g b: checked, ignored
            pts.push_back(x);
            if (pts.size() >= std::numeric_limits<std::uint32_t>::max()) sc.fail("too many vertices for 32-bit ids");
        } else if (kw == "f") {
            if (group_dirty) {
                std::string name = obj_name;
                for (const std::string* part : {&group_name, &material})
                    if (!part->empty()) name += (name.empty() ? "" : "/") + *part;
                auto [it, inserted] = tag_of_name.emplace(name, static_cast<Tag>(tag_of_name.size()));
                current = it->second;
                group_dirty = false;
            }
            std::size_t n = 0;
            const auto count = static_cast<std::int64_t>(pts.size());
            while (!sc.at_line_end()) {
                std::string_view t = sc.token();
                std::int64_t i = corner_index(sc, t);
                if (i == 0) sc.fail("vertex index 0 (OBJ indices start at 1)");
                if (i < 0) {
                    if (i < -count)  // not -i > count: -INT64_MIN overflows
                        sc.fail("relative vertex index " + std::to_string(i) + " reaches before the first vertex (" +
                                std::to_string(count) + " defined so far)");
                    i = count + i;
                } else {
                    if (i > count) forward.push_back({i, sc.line()});
                    --i;
                }
                if (i >= static_cast<std::int64_t>(std::numeric_limits<std::uint32_t>::max()))
                    sc.fail("vertex index " + std::to_string(i + 1) + " out of range");
                soup.polygons.push_item(MeshVertexId(static_cast<std::uint32_t>(i)));
                ++n;
            }
            if (n < 3) sc.fail("face with " + std::to_string(n) + " vertices (at least 3 needed)");
            soup.polygons.close_row();
            tags.push_back(current);
            ++faces;
            triangles += n == 3;
            quads += n == 4;
        } else if (kw == "vt") {
            ++texcoords;
            sc.skip_line();
        } else if (kw == "vn") {
            ++normals;
            sc.skip_line();
        } else if (kw == "g") {
            group_name = rest_name();
            group_dirty = true;
        } else if (kw == "o") {
            obj_name = rest_name();
            group_dirty = true;
        } else if (kw == "usemtl") {
            material = rest_name();
            group_dirty = true;
        } else if (kw == "l") {
            ++lines_skipped;
            sc.skip_line();
        } else if (kw == "p") {
            ++points_skipped;
            sc.skip_line();
        } else if (kw == "s" || kw == "mtllib" || kw == "vp" || kw == "maplib" || kw == "usemap" || kw == "lod" ||
                   kw == "shadow_obj" || kw == "trace_obj" || kw == "bevel" || kw == "c_interp" || kw == "d_interp") {
            sc.skip_line();
        } else {
            // Unknown statement: a text keyword is skipped, anything else is not OBJ.
            bool word = !kw.empty() && ((kw[0] >= 'a' && kw[0] <= 'z') || (kw[0] >= 'A' && kw[0] <= 'Z'));
            if (!word) sc.fail("expected an OBJ statement (v, f, g, ...), found '" + Scanner::clip(kw) + "'");
            ++other_skipped;
            sc.skip_line();
        }
    }
    for (const auto& f : forward)
        if (f.index > static_cast<std::int64_t>(pts.size()))
            sc.fail_at(f.line, "vertex index " + std::to_string(f.index) + " out of range (the file has " +
                                   std::to_string(pts.size()) + " vertices)");
    if (faces == 0) sc.fail("OBJ without any face ('f')");
    MeshInput in;
    in.report.format = "obj";
    in.report.elements["vertex"] = pts.size();
    if (triangles) in.report.elements["triangle"] = triangles;
    if (quads) in.report.elements["quad"] = quads;
    if (faces - triangles - quads) in.report.elements["polygon"] = faces - triangles - quads;
    if (texcoords) in.report.notes.push_back(std::to_string(texcoords) + " texture coordinates (vt) ignored");
    if (normals) in.report.notes.push_back(std::to_string(normals) + " normals (vn) ignored");
    if (lines_skipped) in.report.notes.push_back(std::to_string(lines_skipped) + " line elements (l) skipped");
    if (points_skipped) in.report.notes.push_back(std::to_string(points_skipped) + " point elements (p) skipped");
    if (other_skipped) in.report.notes.push_back(std::to_string(other_skipped) + " unknown statements skipped");
    // Tags only when the groups split the faces (one group everywhere carries no information).
    bool split = false;
    for (std::size_t i = 1; i < tags.size() && !split; ++i) split = tags[i] != tags[0];
    if (split) {
        soup.polygon_tag.raw() = std::move(tags);
        for (const auto& [name, tag] : tag_of_name) soup.tag_names[tag] = name;
        in.report.notes.push_back(std::to_string(tag_of_name.size()) + " groups (o/g/usemtl) kept as surface tags");
    } else if (!tag_of_name.empty() && tags[0] != kNoTag) {
        for (const auto& [name, tag] : tag_of_name)
            if (tag == tags[0] && !name.empty()) in.report.notes.push_back("one group '" + Scanner::clip(name) + "'");
    }
    in.mesh = std::move(soup);
    return in;
}

}  // namespace meshbrep::io
