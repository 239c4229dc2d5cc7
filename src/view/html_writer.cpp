// `extract --html`: one self-contained HTML file (no network): the BRep's data as one JSON block
// (per TF: its palette colour, tags, area, loop count, shells; per TS its checks; the summary and
// notes) and the geometry in base64: the TFs' triangles indexed (the Float32 positions of the MVs
// they use, numbered in order of first use, and 3 Uint32 indices a triangle, TF after TF: 18 bytes
// a triangle, 24 in base64, on a closed surface), each TE's segments and the TVs as Float32 (each
// entity one contiguous range the viewer draws and picks), then the viewer page of html_page.cpp.
// O(#MF + #ME); written through io::TextOut (PATH.part, renamed).
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <string_view>

#include "io/write/base64.hpp"
#include "io/write/text_out.hpp"
#include "meshbrep/view.hpp"
#include "util/vec3.hpp"
#include "view/html_page.hpp"

namespace meshbrep {

namespace {

nlohmann::json tag_or_outside(const Brep& b, RegionId r) {
    if (!r.valid()) return "outside";
    const Tag t = b.region_tag[r];
    return t == kNoTag ? nlohmann::json("TR " + std::to_string(r.value)) : nlohmann::json(t);
}

// The little-endian bytes of v (float or std::uint32_t) in base64.
template <class T>
std::string base64_of(const std::vector<T>& v) {
    static_assert(sizeof(T) == 4);
    std::string s;
    io::append_base64(s, reinterpret_cast<const unsigned char*>(v.data()), v.size() * sizeof(T));
    return s;
}

// Counts of values in bins [edges[i], edges[i + 1]), the last bin open above; a value under the
// first edge (or NaN) counts in the first bin, so the counts sum to the values.
nlohmann::json histogram(const std::vector<double>& values, double first, double width, int bins) {
    std::vector<std::size_t> counts(std::size_t(bins), 0);
    for (double v : values) {
        const double k = std::floor((v - first) / width);
        counts[!(k > 0) ? 0 : k >= bins - 1 ? std::size_t(bins - 1) : std::size_t(k)]++;
    }
    return counts;
}

nlohmann::json histograms(const std::vector<double>& before, const std::vector<double>& after, double first,
                          double width, int bins, bool has_before) {
    nlohmann::json edges = nlohmann::json::array();
    for (int i = 0; i <= bins; ++i) edges.push_back(first + width * i);
    return {{"edges", edges},
            {"before", has_before ? histogram(before, first, width, bins) : nlohmann::json(nullptr)},
            {"after", histogram(after, first, width, bins)}};
}

// The report's JSON and the worst tets' faces (4 triangles a tet) as floats.
nlohmann::json report_json(const HtmlReport& r, std::vector<float>& worst_triangles) {
    using nlohmann::json;
    const bool before = !r.dihedral_before.empty();
    json regions = json::array(), worst = json::array();
    for (const auto& g : r.regions)
        regions.push_back({{"tag", g.tag},
                           {"tetsBefore", g.before ? json(g.tets_before) : json(nullptr)},
                           {"volumeBefore", g.before ? json(g.volume_before) : json(nullptr)},
                           {"tetsAfter", g.after ? json(g.tets_after) : json(nullptr)},
                           {"volumeAfter", g.after ? json(g.volume_after) : json(nullptr)}});
    static constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    for (const auto& t : r.worst) {
        worst.push_back({{"minDihedral", t.min_dihedral}});
        for (const auto& f : kFaces)
            for (int k : f)
                for (int i = 0; i < 3; ++i) worst_triangles.push_back(float(t.corners[std::size_t(k)][std::size_t(i)]));
    }
    return {{"histograms",
             {{"dihedral", histograms(r.dihedral_before, r.dihedral_after, 0, 5, 18, before)},
              {"radiusEdge", histograms(r.radius_edge_before, r.radius_edge_after, 0.5, 0.25, 11, before)}}},
            {"tets", {{"before", before ? json(r.dihedral_before.size()) : json(nullptr)}, {"after", r.dihedral_after.size()}}},
            {"regions", regions},
            {"checks", r.checks},
            {"problems", r.problems},
            {"worst", worst}};
}

// '<' only ever occurs inside JSON strings, where \u003c means the same: no "</script>" inside.
std::string script_json(const nlohmann::json& data) {
    std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    std::string escaped;
    escaped.reserve(text.size());
    for (char ch : text) ch == '<' ? escaped += "\\u003c" : escaped += ch;
    return escaped;
}

}  // namespace

void write_brep_html(const std::string& path, const Brep& b, const HtmlOptions& options) {
    using nlohmann::json;
    const auto& pts = b.mesh.points;
    auto push = [](std::vector<float>& v, const Point& p) {
        for (int k = 0; k < 3; ++k) v.push_back(float(p[k]));
    };

    std::vector<std::vector<std::uint32_t>> face_shells(b.num_faces());
    for (ShellId s : b.shell_ids())
        for (const FaceUse& u : b.shell_uses[s]) face_shells[u.face.value].push_back(s.value);
    std::vector<std::vector<std::uint32_t>> edge_faces(b.num_edges());
    for (LoopId l : b.loop_ids())
        for (const EdgeUse& u : b.loop_uses[l]) {
            auto& fs = edge_faces[u.edge.value];
            if (fs.empty() || fs.back() != b.loop_face[l].value) fs.push_back(b.loop_face[l].value);
        }

    // Each MV a TF triangle uses once in `positions`, numbered in order of first use.
    std::vector<float> positions, segments, corners;
    std::vector<std::uint32_t> indices, number(pts.size(), UINT32_MAX);
    json faces = json::array(), edges = json::array(), shells = json::array(), regions = json::array();
    for (FaceId f : b.face_ids()) {
        const std::size_t first = indices.size() / 3;
        double area = 0;
        for (MeshFaceId t : b.face_mesh_faces[f]) {
            const auto& tri = b.mesh.triangles[t];
            for (MeshVertexId v : tri) {
                if (number[v.value] == UINT32_MAX) number[v.value] = std::uint32_t(positions.size() / 3), push(positions, pts[v]);
                indices.push_back(number[v.value]);
            }
            area += 0.5 * norm(cross(sub(pts[tri[1]], pts[tri[0]]), sub(pts[tri[2]], pts[tri[0]])));
        }
        const Rgb c = face_colour(f);
        const Tag st = b.face_surface_tag[f];
        faces.push_back({{"id", f.value},
                         {"first", first},
                         {"count", indices.size() / 3 - first},
                         {"colour", {c[0], c[1], c[2]}},
                         {"front", tag_or_outside(b, b.face_regions[f].front)},
                         {"back", tag_or_outside(b, b.face_regions[f].back)},
                         {"interface", b.face_regions[f].front.valid() && b.face_regions[f].back.valid()},
                         {"surface", st == kNoTag ? json(nullptr) : json(st)},
                         {"area", area},
                         {"loops", b.face_loops.row_size(f)},
                         {"shells", face_shells[f.value]}});
    }
    for (EdgeId e : b.edge_ids()) {
        const std::size_t first = segments.size() / 6;
        const auto chain = b.edge_chain[e];
        for (std::size_t k = 0; k + 1 < chain.size(); ++k) push(segments, pts[chain[k]]), push(segments, pts[chain[k + 1]]);
        edges.push_back({{"first", first}, {"count", segments.size() / 6 - first}, {"faces", edge_faces[e.value]}});
    }
    for (VertexId v : b.vertex_ids()) push(corners, pts[b.vertex_mesh_vertex[v]]);
    for (ShellId s : b.shell_ids()) {
        const ShellCheck& k = b.shell_checks[s];
        shells.push_back({{"id", s.value},
                          {"region", b.shell_region[s].valid() ? json(b.shell_region[s].value) : json(nullptr)},
                          {"tag", tag_or_outside(b, b.shell_region[s])},
                          {"faces", b.shell_uses.row_size(s)},
                          {"closed", k.closed},
                          {"orientable", k.orientable},
                          {"euler", k.euler},
                          {"boundary", k.boundary_loops},
                          {"genus", k.genus ? json(*k.genus) : json(nullptr)}});
    }
    for (RegionId r : b.region_ids()) {
        json ids = json::array();
        for (ShellId s : b.region_shells[r]) ids.push_back(s.value);
        regions.push_back({{"id", r.value}, {"tag", tag_or_outside(b, r)}, {"volume", b.region_volume[r]}, {"shells", ids}});
    }
    const Summary s = summary(b);
    json data = {{"title", options.title},
                 {"summary", {{"TV", s.tv}, {"TE", s.te}, {"TL", s.tl}, {"TF", s.tf}, {"TS", s.ts}, {"TR", s.tr}}},
                 {"faces", faces},
                 {"edges", edges},
                 {"shells", shells},
                 {"regions", regions},
                 {"notes", options.notes}};

    io::TextOut out(path);
    const std::string_view page = view::kViewerPage;
    const std::size_t at = page.find(view::kDataMark);
    out << page.substr(0, at);
    out << "<script type=\"application/json\" id=\"meshbrep-data\">" << script_json(data) << "</script>\n";
    auto block = [&out](const char* id, const std::string& base64) {
        out << "<script type=\"application/octet-stream\" id=\"meshbrep-" << id << "\">" << base64 << "</script>\n";
    };
    block("positions", base64_of(positions));
    block("indices", base64_of(indices));
    block("segments", base64_of(segments));
    block("vertices", base64_of(corners));
    if (options.report) {
        std::vector<float> worst;
        const json report = report_json(*options.report, worst);
        out << "<script type=\"application/json\" id=\"meshbrep-report\">" << script_json(report) << "</script>\n";
        block("worst", base64_of(worst));
    }
    out << page.substr(at + view::kDataMark.size());
    out.save();
}

}  // namespace meshbrep
