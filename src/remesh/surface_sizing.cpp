// Target edge lengths per TF and TE for surface remeshing (surface_sizing.hpp).
//
// Curvature. A TF's 1 / R is the largest, over its inner MEs pq (two MFs of the TF, on no TE), of
// the normal curvature along pq, |(n_q - n_p) . (q - p)| / |q - p|^2, with n the unit normal at an
// MV averaged over the TF's MFs around it, weighted by their angles there (exactly 1 / R for points
// on a sphere or on a cylinder's circle with their radial normals). Normals averaged at the MVs,
// not the two MFs' normals over their centroids' distance: on a cylinder of quads cut in two, that
// sees the quad's whole bend over 2/3 of its width. A TE's 1 / R is the largest, over its chain's
// inner MVs, of the turning angle over the mean of the two segments: (2 pi / N) / (2 R sin(pi / N))
// >= 1 / R on a regular N-gon. The largest, not a quantile: each TF gets one size, which must hold
// where the TF bends most; a quantile would let a fillet merged into a flat TF break the bound. A
// spurious spike costs triangles, never the bound.
//
// Hausdorff bound. A chord of length h on a circle of radius R is at most R - sqrt(R^2 - h^2/4) ~
// h^2 / (8R) from it, so a TE's piece may be sqrt(8 D R) long (they are placed exactly). Inside a
// TF the triangle matters: one with its corners on a sphere of radius R and circumradius rho has
// its middle rho^2 / (2R) from it, h^2 / (6R) for the equilateral one of edge h, so a TF's edges
// may be sqrt(6 D R) long (within sqrt(8 D R)). CGAL's isotropic remeshing splits edges longer than
// 4/3 of its target, but its tangential relaxation after the last split stretches some past that,
// so a TF's target keeps a margin: 0.6 sqrt(6 D R), whose 4/3 is 0.8 sqrt(6 D R).
//
// Gradation. A TF's size is at most G times the cap of each of its TEs and G times the size of each
// TF across one of its TEs (min-propagation to a fixed point); a TE then takes the smallest size of
// its TFs and its cap, a TV the smallest size of its TEs. Along a TE the size grows from a finer TV
// as h(s) = h_v + s ln G: pieces of equal share of the integral of ds / h then grow by a factor e^(ln G)
// = G from one to the next (remesh_surface).
//
// Sizes inside a TF, from a size field. One size per TF would have to be the field's least over
// it, and a solver's error indicator is small in a few places of a large face. So each MV of the
// old mesh gets its own size, the least of its TFs' sizes (regions, Hausdorff bound) and the
// field's value there, graded by Dijkstra's min-propagation along the MEs, h(q) <= h(p) + |pq| ln G
// (the TE's rule). A TF is remeshed to the largest size of its MVs (at most G times its TEs'
// pieces) and then refined inside to the size at each point (refine_to_sizes); a TE's pieces are
// at most the smallest size along its chain. The Hausdorff bound stays one size per TF: the
// curvature of one MV's MEs is too noisy on a deformed mesh to bound the distance by.
#include "meshbrep/surface_sizing.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

#include "meshbrep/errors.hpp"
#include "meshbrep/plc.hpp"
#include "util/number_text.hpp"
#include "util/vec3.hpp"

namespace meshbrep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTargetOfEdge = 0.6;  // a TF's target over its longest allowed edge (see above)

bool positive_finite(double v) { return v > 0 && std::isfinite(v); }

double angle_between(const Point& a, const Point& b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

// The largest 1 / R of each TF over its inner MEs (0: flat, or no inner ME).
IdVector<FaceId, double> face_curvatures(const Brep& brep) {
    const SurfaceMesh& m = brep.mesh;
    const MeshEdges& me = brep.mesh_edges;
    IdVector<FaceId, double> out(brep.num_faces(), 0.0);
    std::vector<Point> normal(m.num_vertices(), Point{0, 0, 0});  // of the current TF's MFs only
    for (FaceId f : brep.face_ids()) {
        const auto mfs = brep.face_mesh_faces[f];
        for (MeshFaceId t : mfs) {
            const auto& v = m.triangles[t];
            const Point n = cross(sub(m.points[v[1]], m.points[v[0]]), sub(m.points[v[2]], m.points[v[0]]));
            const double len = norm(n);
            if (!(len > 0)) continue;  // a zero-area MF has no normal
            for (int k = 0; k < 3; ++k) {
                const Point a = sub(m.points[v[(k + 1) % 3]], m.points[v[k]]);
                const Point b = sub(m.points[v[(k + 2) % 3]], m.points[v[k]]);
                normal[v[k].value] = add(normal[v[k].value], mul(n, angle_between(a, b) / len));
            }
        }
        for (MeshFaceId t : mfs)
            for (MeshEdgeId e : me.face_edges[t]) {
                const auto faces = me.faces[e];
                if (faces.size() != 2 || faces[0] != t || brep.mesh_face_face[faces[1]] != f) continue;
                if (e.value < brep.mesh_edge_edge.size() && brep.mesh_edge_edge[e].valid()) continue;  // a seam TE
                const auto& ends = me.ends[e];
                const Point d = sub(m.points[ends[1]], m.points[ends[0]]);
                const Point n0 = normal[ends[0].value], n1 = normal[ends[1].value];
                if (!(norm(n0) > 0) || !(norm(n1) > 0) || !(dot(d, d) > 0)) continue;
                const double k = std::abs(dot(sub(mul(n1, 1 / norm(n1)), mul(n0, 1 / norm(n0))), d)) / dot(d, d);
                out[f] = std::max(out[f], k);
            }
        for (MeshFaceId t : mfs)
            for (MeshVertexId v : m.triangles[t]) normal[v.value] = Point{0, 0, 0};
    }
    return out;
}

// The largest 1 / R along each TE's chain (0: straight). A cycle turns at its first MV too.
IdVector<EdgeId, double> edge_curvatures(const Brep& brep) {
    const auto& P = brep.mesh.points;
    IdVector<EdgeId, double> out(brep.num_edges(), 0.0);
    for (EdgeId e : brep.edge_ids()) {
        const auto chain = brep.edge_chain[e];
        const std::size_t m = chain.size() - 1;  // segments
        const bool cycle = chain.front() == chain.back();
        for (std::size_t i = cycle ? 0 : 1; i < m; ++i) {
            const Point& p = P[chain[i == 0 ? m - 1 : i - 1]];
            const Point& q = P[chain[i]];
            const Point& r = P[chain[i + 1]];
            const Point a = sub(q, p), b = sub(r, q);
            const double len = (norm(a) + norm(b)) / 2;
            if (norm(a) == 0 || norm(b) == 0 || !(len > 0)) continue;
            out[e] = std::max(out[e], angle_between(a, b) / len);
        }
    }
    return out;
}

// The TFs each TE bounds (a seam once), ascending.
CsrList<EdgeId, FaceId> edge_faces(const Brep& brep) {
    std::vector<std::vector<FaceId>> rows(brep.num_edges());
    for (FaceId f : brep.face_ids())
        for (LoopId l : brep.face_loops[f])
            for (const EdgeUse& u : brep.loop_uses[l]) rows[u.edge.value].push_back(f);
    CsrList<EdgeId, FaceId> out;
    for (auto& row : rows) {
        std::sort(row.begin(), row.end());
        row.erase(std::unique(row.begin(), row.end()), row.end());
        for (FaceId f : row) out.push_item(f);
        out.close_row();
    }
    return out;
}

// The largest length whose chord error on a circle of curvature K is at most D (+inf: straight).
double chord_length(double d, double k) { return k > 0 ? std::sqrt(8 * d / k) : kInf; }
// The largest edge of an equilateral triangle whose middle is at most D from a sphere of curvature K.
double triangle_edge_length(double d, double k) { return k > 0 ? std::sqrt(6 * d / k) : kInf; }

// The size at each MV before grading: the least over its TFs of their size (FACE_SIZE: the
// regions' and the Hausdorff bound's), and the field's value there; into BY_FIELD, per MV, whether
// the field is the least.
std::vector<double> point_caps(const Brep& brep, const SurfaceSizingOptions& options, const IdVector<FaceId, double>& face_size,
                               std::vector<char>& by_field) {
    const SurfaceMesh& m = brep.mesh;
    std::vector<double> h(m.num_vertices(), kInf);
    for (FaceId f : brep.face_ids())
        for (MeshFaceId t : brep.face_mesh_faces[f])
            for (MeshVertexId v : m.triangles[t]) h[v.value] = std::min(h[v.value], face_size[f]);
    by_field.assign(h.size(), 0);
    for (std::size_t v = 0; v < h.size(); ++v) {
        if (!std::isfinite(h[v])) h[v] = options.size;  // on no TF
        const double field = v < options.vertex_size.size() ? options.vertex_size[v] : kInf;
        if (positive_finite(field) && field < h[v]) h[v] = field, by_field[v] = 1;
    }
    return h;
}

// H graded along the MEs: h(q) <= h(p) + |pq| SLOPE, by Dijkstra from the smallest.
void grade_points(const Brep& brep, double slope, std::vector<double>& h) {
    const MeshEdges& me = brep.mesh_edges;
    const auto& P = brep.mesh.points;
    std::vector<std::vector<std::uint32_t>> around(h.size());
    for (const auto& ends : me.ends) {
        around[ends[0].value].push_back(ends[1].value);
        around[ends[1].value].push_back(ends[0].value);
    }
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (std::uint32_t v = 0; v < h.size(); ++v) queue.push({h[v], v});
    while (!queue.empty()) {
        const auto [hv, v] = queue.top();
        queue.pop();
        if (hv > h[v]) continue;  // a stale entry
        for (std::uint32_t w : around[v]) {
            const double hw = hv + slope * norm(sub(P[MeshVertexId(w)], P[MeshVertexId(v)]));
            if (hw < h[w]) h[w] = hw, queue.push({hw, w});
        }
    }
}

}  // namespace

double regular_tet_volume(double h) { return h * h * h / (6 * std::sqrt(2.0)); }

SurfaceSizes uniform_sizes(const Brep& brep, double size) {
    SurfaceSizes s;
    s.face_size.resize(brep.num_faces(), size);
    s.edge_size.resize(brep.num_edges(), size);
    s.edge_cap.resize(brep.num_edges(), kInf);
    s.vertex_size.resize(brep.num_vertices(), size);
    return s;
}

std::string surface_sizing_problem(const Brep& brep, const SurfaceSizingOptions& options) {
    if (!positive_finite(options.size)) return "--size: the edge length must be positive and finite, got " + fmt(options.size);
    std::vector<Tag> tags;
    for (const auto& [tag, h] : options.region_size) {
        if (!positive_finite(h))
            return "--region-size: the edge length of tag " + std::to_string(tag) + " must be positive and finite, got " + fmt(h);
        tags.push_back(tag);
    }
    if (!(options.hausdorff >= 0 && std::isfinite(options.hausdorff)))
        return "--hausdorff: the distance must be positive and finite (0: none), got " + fmt(options.hausdorff);
    if (!(options.gradation > 1 && std::isfinite(options.gradation)))
        return "--gradation: the size ratio must be finite and greater than 1, got " + fmt(options.gradation);
    return region_tag_problem(brep, "--region-size", tags);
}

IdVector<RegionId, double> region_sizes(const Brep& brep, const SurfaceSizingOptions& options) {
    IdVector<RegionId, double> out(brep.num_regions(), options.size);
    for (RegionId r : brep.region_ids())
        for (const auto& [tag, h] : options.region_size)
            if (double(tag) == region_attribute(brep, r)) out[r] = h;  // the last one given wins
    return out;
}

SurfaceSizes surface_sizes(const Brep& brep, const SurfaceSizingOptions& options) {
    if (!positive_finite(options.size) || !(options.hausdorff >= 0 && std::isfinite(options.hausdorff)) ||
        !(options.gradation > 1 && std::isfinite(options.gradation)))
        throw InvalidInput("surface sizing: the size, Hausdorff distance or gradation is out of range");
    for (const auto& [tag, h] : options.region_size)
        if (!positive_finite(h)) throw InvalidInput("surface sizing: the size of tag " + std::to_string(tag) + " is not positive");
    const double G = options.gradation;
    SurfaceSizes s = uniform_sizes(brep, options.size);
    s.gradation = G;
    s.face_curvature = face_curvatures(brep);
    s.edge_curvature = edge_curvatures(brep);
    const auto tfs = edge_faces(brep);

    // The regions' sizes; then the Hausdorff bounds of the TEs.
    const auto rsize = region_sizes(brep, options);
    for (FaceId f : brep.face_ids()) {
        const RegionPair& rp = brep.face_regions[f];
        double h = kInf;
        for (RegionId r : {rp.front, rp.back})
            if (r.valid() && r.value < rsize.size()) h = std::min(h, rsize[r]);
        s.face_size[f] = std::isfinite(h) ? h : options.size;
    }
    if (options.hausdorff > 0) {
        for (FaceId f : brep.face_ids()) {
            const double cap = kTargetOfEdge * triangle_edge_length(options.hausdorff, s.face_curvature[f]);
            if (cap < s.face_size[f]) s.face_size[f] = cap, ++s.faces_by_hausdorff;
        }
        for (EdgeId e : brep.edge_ids()) s.edge_cap[e] = chord_length(options.hausdorff, s.edge_curvature[e]);
    }

    if (!options.vertex_size.empty()) {
        // Sizes per point: a TF's coarse pass at its largest, a TE's pieces at its smallest.
        std::vector<char> by_field;
        s.point_size = point_caps(brep, options, s.face_size, by_field);
        const std::vector<double> ungraded = s.point_size;
        grade_points(brep, std::log(G), s.point_size);
        for (FaceId f : brep.face_ids()) {
            double largest = 0;
            bool field = false, graded = false;
            for (MeshFaceId t : brep.face_mesh_faces[f])
                for (MeshVertexId v : brep.mesh.triangles[t]) {
                    largest = std::max(largest, s.point_size[v.value]);
                    field |= by_field[v.value] != 0;
                    graded |= s.point_size[v.value] < ungraded[v.value];
                }
            if (largest > 0) s.face_size[f] = std::min(s.face_size[f], largest);
            s.faces_by_field += field;
            s.faces_by_gradation += graded;
        }
        for (EdgeId e : brep.edge_ids())
            for (MeshVertexId v : brep.edge_chain[e]) s.edge_cap[e] = std::min(s.edge_cap[e], s.point_size[v.value]);
        // The coarse pass at most G times its TEs' pieces: a TF's triangles far larger than the
        // pieces of its boundary would be fans of needles there, which can cut through the TF
        // across a sharp TE before they are refined.
        for (EdgeId e : brep.edge_ids())
            for (FaceId f : tfs[e]) s.face_size[f] = std::min(s.face_size[f], G * s.edge_cap[e]);
    } else {
        // Gradation: TFs within G of their TEs' caps and of each other, to a fixed point (each
        // pass only lowers sizes, and a size only falls to G times another, so it ends).
        const IdVector<FaceId, double> before = s.face_size;
        for (EdgeId e : brep.edge_ids())
            for (FaceId f : tfs[e]) s.face_size[f] = std::min(s.face_size[f], G * s.edge_cap[e]);
        for (bool changed = true; changed;) {
            changed = false;
            for (EdgeId e : brep.edge_ids()) {
                double low = kInf;
                for (FaceId f : tfs[e]) low = std::min(low, s.face_size[f]);
                for (FaceId f : tfs[e])
                    if (s.face_size[f] > G * low) s.face_size[f] = G * low, changed = true;
            }
        }
        for (FaceId f : brep.face_ids()) s.faces_by_gradation += s.face_size[f] < before[f];
    }

    for (EdgeId e : brep.edge_ids()) {
        double h = kInf;
        for (FaceId f : tfs[e]) h = std::min(h, s.face_size[f]);
        if (!std::isfinite(h)) h = options.size;  // a TE on no TF keeps the base size
        s.edges_by_hausdorff += s.edge_cap[e] < h;
        s.edge_size[e] = std::min(h, s.edge_cap[e]);
    }
    for (VertexId v : brep.vertex_ids()) s.vertex_size[v] = kInf;
    for (EdgeId e : brep.edge_ids())
        for (VertexId v : brep.edge_ends[e]) s.vertex_size[v] = std::min(s.vertex_size[v], s.edge_size[e]);
    for (VertexId v : brep.vertex_ids())
        if (!std::isfinite(s.vertex_size[v])) s.vertex_size[v] = options.size;  // a TV on no TE
    return s;
}

}  // namespace meshbrep
