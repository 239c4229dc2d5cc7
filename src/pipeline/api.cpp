// In-memory API (api.hpp): meshes from caller arrays with checks naming the bad element, thin
// wrappers of extract/remesh with a log callback, BRep queries, results as arrays. O(input size)
// around the stages it calls.
#include "meshbrep/api.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "meshbrep/boundary.hpp"
#include "util/number_text.hpp"
#include "util/vec3.hpp"

namespace meshbrep {
namespace {

void log(const Options& o, std::string_view stage, const std::string& msg) {
    if (o.log) o.log(stage, msg);
}

IdVector<MeshVertexId, Point> points_from(std::span<const double> xyz) {
    if (xyz.size() % 3)
        throw InvalidInput("points: " + std::to_string(xyz.size()) + " coordinates is not a multiple of 3");
    if (xyz.size() / 3 >= 0xffffffffu) throw InvalidInput("points: more than 2^32 - 1 points");
    IdVector<MeshVertexId, Point> pts;
    pts.reserve(xyz.size() / 3);
    for (std::size_t i = 0; i < xyz.size(); i += 3) {
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(xyz[i + k]))
                throw InvalidInput("point " + std::to_string(i / 3) + ": coordinate " + std::to_string(k) +
                                   " is not finite");
        pts.push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
    }
    return pts;
}

// Rows of `width` indices in the caller's numbering -> 0-based MVs, checked. `what(r)` names row r.
template <class Index, class Name, class Push>
void rows_from(std::span<const Index> nodes, int width, std::size_t npoints, std::int64_t base, Name what,
               Push push) {
    MeshVertexId row[8];
    for (std::size_t r = 0; r * width < nodes.size(); ++r) {
        for (int j = 0; j < width; ++j) {
            const std::int64_t n = static_cast<std::int64_t>(nodes[r * width + j]);
            if (n < base || n - base >= static_cast<std::int64_t>(npoints))
                throw InvalidInput(what(r) + ": node " + std::to_string(n) + " out of range [" +
                                   std::to_string(base) + ", " +
                                   std::to_string(base + static_cast<std::int64_t>(npoints) - 1) + "]");
            row[j] = MeshVertexId(static_cast<std::uint32_t>(n - base));
            for (int i = 0; i < j; ++i)
                if (row[i] == row[j])
                    throw InvalidInput(what(r) + ": node " + std::to_string(n) + " repeated");
        }
        push(std::span<const MeshVertexId>(row, width));
    }
}

void check_rows(std::size_t indices, int width, const std::string& what) {
    if (indices % width)
        throw InvalidInput(what + ": " + std::to_string(indices) + " indices is not a multiple of " +
                           std::to_string(width));
}

void check_tags(std::size_t tags, std::size_t rows, const std::string& what) {
    if (tags != 0 && tags != rows)
        throw InvalidInput(what + ": " + std::to_string(tags) + " tags for " + std::to_string(rows) + " elements");
}

void log_extract(const Options& o, const ExtractResult& r) {
    if (!o.log) return;
    const Summary s = summary(r.brep);
    o.log("extract", "TV " + std::to_string(s.tv) + ", TE " + std::to_string(s.te) + ", TL " +
                         std::to_string(s.tl) + ", TF " + std::to_string(s.tf) + ", TS " + std::to_string(s.ts) +
                         ", TR " + std::to_string(s.tr));
    for (const auto& t : r.timings) o.log("extract", t.stage + " " + fmt(t.seconds) + " s");
    for (const auto& n : r.notes) o.log("extract", n);
    for (const auto& p : r.verify.problems) o.log("extract", "verify: " + p);
}

}  // namespace

template <class Index>
VolumeMesh volume_mesh_from_arrays(std::span<const double> points, std::span<const CellBlock<Index>> cells,
                                   std::span<const FacetBlock<Index>> facets, std::int64_t index_base) {
    VolumeMesh m;
    m.points = points_from(points);
    std::size_t cell = 0;
    for (std::size_t b = 0; b < cells.size(); ++b) {
        const auto& blk = cells[b];
        const int w = corner_count(blk.type);
        if (w == 0) throw InvalidInput("cell block " + std::to_string(b) + ": unknown cell type");
        const std::size_t rows = blk.nodes.size() / w;
        check_rows(blk.nodes.size(), w, "cell block " + std::to_string(b));
        check_tags(blk.tags.size(), rows, "cell block " + std::to_string(b));
        rows_from<Index>(
            blk.nodes, w, m.points.size(), index_base,
            [&](std::size_t r) {
                return "cell " + std::to_string(cell + r) + " (block " + std::to_string(b) + ", " +
                       cell_type_name(blk.type) + " " + std::to_string(r) + ")";
            },
            [&](std::span<const MeshVertexId> row) {
                const std::size_t r = m.cell_type.size() - cell;
                m.cell_type.push_back(blk.type);
                m.cell_nodes.push_row(row);
                m.cell_tag.push_back(blk.tags.empty() ? kNoTag : blk.tags[r]);
            });
        cell += rows;
    }
    if (m.num_cells() == 0) throw InvalidInput("volume mesh: no cells");
    std::size_t facet = 0;
    for (std::size_t b = 0; b < facets.size(); ++b) {
        const auto& blk = facets[b];
        if (blk.corners != 3 && blk.corners != 4)
            throw InvalidInput("facet block " + std::to_string(b) + ": " + std::to_string(blk.corners) +
                               " corners (3 or 4)");
        const std::size_t rows = blk.nodes.size() / blk.corners;
        check_rows(blk.nodes.size(), blk.corners, "facet block " + std::to_string(b));
        check_tags(blk.tags.size(), rows, "facet block " + std::to_string(b));
        rows_from<Index>(
            blk.nodes, blk.corners, m.points.size(), index_base,
            [&](std::size_t r) {
                return "facet " + std::to_string(facet + r) + " (block " + std::to_string(b) + ", " +
                       (blk.corners == 3 ? "triangle " : "quad ") + std::to_string(r) + ")";
            },
            [&](std::span<const MeshVertexId> row) {
                const std::size_t r = m.facet_tag.size() - facet;
                m.facet_nodes.push_row(row);
                m.facet_tag.push_back(blk.tags.empty() ? 0 : blk.tags[r]);
            });
        facet += rows;
    }
    return m;
}

template <class Index>
SurfaceMesh surface_mesh_from_arrays(std::span<const double> points, std::span<const Index> triangles,
                                     std::span<const Tag> surface_tags, std::int64_t index_base) {
    SurfaceMesh m;
    m.points = points_from(points);
    check_rows(triangles.size(), 3, "triangles");
    check_tags(surface_tags.size(), triangles.size() / 3, "triangles");
    rows_from<Index>(
        triangles, 3, m.points.size(), index_base,
        [](std::size_t r) { return "triangle " + std::to_string(r); },
        [&](std::span<const MeshVertexId> row) { m.triangles.push_back({row[0], row[1], row[2]}); });
    if (m.triangles.empty()) throw InvalidInput("surface mesh: no triangles");
    for (Tag t : surface_tags) m.surface_tag.push_back(t);
    return m;
}

#define MESHBREP_INSTANTIATE(I)                                                                             \
    template VolumeMesh volume_mesh_from_arrays<I>(std::span<const double>, std::span<const CellBlock<I>>, \
                                                   std::span<const FacetBlock<I>>, std::int64_t);          \
    template SurfaceMesh surface_mesh_from_arrays<I>(std::span<const double>, std::span<const I>,          \
                                                     std::span<const Tag>, std::int64_t);
MESHBREP_INSTANTIATE(std::int32_t)
MESHBREP_INSTANTIATE(std::int64_t)
MESHBREP_INSTANTIATE(std::uint32_t)
#undef MESHBREP_INSTANTIATE

ExtractResult extract(const VolumeMesh& mesh, const Options& options) {
    ExtractResult r = extract_volume(mesh, options.extract);
    log_extract(options, r);
    return r;
}

ExtractResult extract(const SurfaceMesh& mesh, const Options& options) {
    ExtractResult r = extract_surface(mesh, options.extract);
    log_extract(options, r);
    return r;
}

std::span<const MeshFaceId> face_triangles(const Brep& brep, FaceId face) { return brep.face_mesh_faces[face]; }

std::pair<Tag, Tag> face_side_tags(const Brep& brep, FaceId face) {
    const RegionPair p = brep.face_regions[face];
    auto tag = [&](RegionId r) { return r.valid() ? brep.region_tag[r] : kNoTag; };
    return {tag(p.front), tag(p.back)};
}

std::vector<FaceId> faces_between(const Brep& brep, Tag a, Tag b) {
    std::vector<FaceId> out;
    for (FaceId f : brep.face_ids()) {
        auto [x, y] = face_side_tags(brep, f);
        if ((x == a && y == b) || (x == b && y == a)) out.push_back(f);
    }
    return out;
}

std::vector<FaceId> faces_with_surface_tag(const Brep& brep, Tag tag) {
    std::vector<FaceId> out;
    for (FaceId f : brep.face_surface_tag.ids())
        if (brep.face_surface_tag[f] == tag) out.push_back(f);
    return out;
}

std::vector<EdgeUse> face_boundary(const Brep& brep, FaceId face) {
    std::vector<EdgeUse> out;
    for (LoopId l : brep.face_loops[face])
        for (const EdgeUse& u : brep.loop_uses[l]) out.push_back(u);
    return out;
}

std::span<const FaceUse> shell_faces(const Brep& brep, ShellId shell) { return brep.shell_uses[shell]; }

const ShellCheck& shell_check(const Brep& brep, ShellId shell) { return brep.shell_checks[shell]; }

bool shells_ok(const Brep& brep) {
    if (brep.num_regions() == 0 || brep.shell_checks.size() != brep.num_shells()) return false;
    for (const ShellCheck& c : brep.shell_checks)
        if (!c.closed || !c.orientable || c.components != 1) return false;
    for (RegionId r : brep.region_ids())
        if (brep.region_shells.row_size(r) == 0) return false;
    return true;
}

RemeshOutput remesh_brep(Brep brep, const Options& options) {
    RemeshResult r = remesh(brep, options.remesh);
    log(options, "remesh", "TetGen -" + r.report.switches + ": " + std::to_string(r.report.points) + " points, " +
                               std::to_string(r.report.tets) + " tets, " + std::to_string(r.report.triangles) +
                               " boundary triangles in " + fmt(r.report.timings.seconds_tetgen_total) + " s");
    for (const auto& c : r.report.checks) log(options, "remesh", "check: " + c);
    for (const auto& n : r.report.notes) log(options, "remesh", n);
    if (!r.report.ok()) {
        std::string what = "remesh failed verification:";
        for (std::size_t i = 0; i < r.report.problems.size() && i < 8; ++i) what += " " + r.report.problems[i] + ";";
        throw RemeshError(what, r.report.problems);
    }
    RemeshOutput out;
    out.mesh = std::move(r.mesh);
    out.cell_region = std::move(r.cell_region);
    out.facet_face = std::move(r.facet_face);
    out.report = std::move(r.report);
    // remesh tags the triangles with the TFs' surface tags; without carry_surface_tags they get TF
    // index + 1 (and the names of those tags go).
    if (!options.carry_surface_tags) {
        for (FacetId i : out.facet_face.ids()) {
            const FaceId f = out.facet_face[i];
            out.mesh.facet_tag[i] = f.valid() ? Tag(f.value + 1) : 0;
        }
        out.mesh.surface_names.clear();
    }
    out.brep = std::move(brep);
    return out;
}

RemeshOutput remesh_volume(const VolumeMesh& mesh, const Options& options) {
    ExtractResult e = extract(mesh, options);
    if (!e.verify.ok()) {
        std::string what = "BRep failed verification:";
        for (std::size_t i = 0; i < e.verify.problems.size() && i < 8; ++i) what += " " + e.verify.problems[i] + ";";
        throw InvalidInput(what);
    }
    Options with_names = options;
    if (with_names.remesh.region_names.empty()) with_names.remesh.region_names = mesh.region_names;
    RemeshOutput out = remesh_brep(std::move(e.brep), with_names);
    out.notes = std::move(e.notes);
    return out;
}

MeshArrays to_arrays(const RemeshOutput& out, std::int64_t index_base) {
    MeshArrays a;
    const VolumeMesh& m = out.mesh;
    a.points.reserve(3 * m.points.size());
    for (const Point& p : m.points) a.points.insert(a.points.end(), p.begin(), p.end());
    a.tets.reserve(4 * m.num_cells());
    for (CellId c : m.cell_ids()) {
        for (MeshVertexId v : m.cell_nodes[c]) a.tets.push_back(index_base + v.value);
        a.tet_tags.push_back(m.cell_tag[c]);
    }
    a.triangles.reserve(3 * m.num_facets());
    for (FacetId f : m.facet_ids()) {
        for (MeshVertexId v : m.facet_nodes[f]) a.triangles.push_back(index_base + v.value);
        a.triangle_tags.push_back(m.facet_tag[f]);
        const FaceId tf = f.value < out.facet_face.size() ? out.facet_face[f] : FaceId();
        a.triangle_face.push_back(tf.valid() ? static_cast<std::int32_t>(tf.value) : -1);
    }
    return a;
}

TetMeasures tet_measures(const VolumeMesh& mesh) {
    using V = Point;
    TetMeasures q;
    std::vector<double>& dih = q.min_dihedral;
    std::vector<double>& re = q.radius_edge;
    for (CellId c : mesh.cell_ids()) {
        if (mesh.cell_type[c] != CellType::tet) continue;
        auto n = mesh.cell_nodes[c];
        const V &a = mesh.points[n[0]], &b = mesh.points[n[1]], &cc = mesh.points[n[2]], &d = mesh.points[n[3]];
        const V ab = sub(b, a), ac = sub(cc, a), ad = sub(d, a), bc = sub(cc, b), bd = sub(d, b), cd = sub(d, cc);
        const double det = dot(ab, cross(ac, ad));
        if (!(det > 0)) {
            ++q.inverted;
            dih.push_back(0);
            re.push_back(INFINITY);
            continue;
        }
        // Circumcentre relative to a; radius over the shortest edge.
        const V x1 = cross(ac, ad), x2 = cross(ad, ab), x3 = cross(ab, ac);
        const double l1 = dot(ab, ab), l2 = dot(ac, ac), l3 = dot(ad, ad);
        V o{};
        for (int k = 0; k < 3; ++k) o[k] = (l1 * x1[k] + l2 * x2[k] + l3 * x3[k]) / (2 * det);
        const double emin = std::sqrt(std::min({l1, l2, l3, dot(bc, bc), dot(bd, bd), dot(cd, cd)}));
        re.push_back(std::sqrt(dot(o, o)) / emin);
        // Dihedral angle at an edge = pi - angle between the outward normals of its two faces.
        const V nf[4] = {cross(bc, bd), cross(ad, ac), cross(ab, ad), cross(ac, ab)};
        double m = 180;
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j) {
                const double cs = -dot(nf[i], nf[j]) / std::sqrt(dot(nf[i], nf[i]) * dot(nf[j], nf[j]));
                m = std::min(m, std::acos(std::clamp(cs, -1.0, 1.0)) * 180.0 / M_PI);
            }
        dih.push_back(m);
    }
    return q;
}

Quality tet_quality(const VolumeMesh& mesh) {
    const TetMeasures t = tet_measures(mesh);
    const std::vector<double>& dih = t.min_dihedral;
    const std::vector<double>& re = t.radius_edge;
    Quality q;
    q.tets = dih.size();
    q.inverted = t.inverted;
    if (dih.empty()) return q;
    auto median = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    };
    q.min_dihedral = *std::min_element(dih.begin(), dih.end());
    q.max_radius_edge = *std::max_element(re.begin(), re.end());
    q.median_min_dihedral = median(dih);
    q.median_radius_edge = median(re);
    return q;
}

std::vector<std::pair<Tag, double>> tag_volumes(const VolumeMesh& mesh) {
    const VolumeBoundary b = extract_boundary(mesh);
    std::vector<std::pair<Tag, double>> out;
    for (RegionId r : b.region_tag.ids()) out.push_back({b.region_tag[r], b.region_volume[r]});
    std::sort(out.begin(), out.end());
    std::size_t k = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (k && out[k - 1].first == out[i].first)
            out[k - 1].second += out[i].second;
        else
            out[k++] = out[i];
    }
    out.resize(k);
    return out;
}

}  // namespace meshbrep
