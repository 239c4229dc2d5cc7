// MAKE_TF (paper §4): MFs flooded into TFs across "joining" MEs (manifold, compatibly oriented, not
// a crease, same region pair and surface tag); every other ME bounds the TFs it touches. O(#MF + #ME).
#include "meshbrep/faces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <tuple>
#include <vector>

#include "util/parallel.hpp"
#include "topology/surface_brep_util.hpp"
#include "util/union_find.hpp"
#include "meshbrep/orient.hpp"

namespace meshbrep {

namespace {

constexpr std::size_t kMinChunk = 1 << 15;  // MFs or MEs per thread at least: below, one thread

// MF f's own unit normal and (in L2MAX, LONGEST) its longest side squared and which side that
// is; LEN is the raw normal's length. The one place it is computed: the crease test's exact
// fallback must get the same bits as the first pass.
Point own_unit_normal(const SurfaceMesh& mesh, MeshFaceId f, double& len, double& l2max, std::uint8_t& longest) {
    const auto& t = mesh.triangles[f];
    l2max = 0;
    longest = 0;
    for (int k = 0; k < 3; ++k) {
        const Point d = sub(mesh.points[t[(k + 1) % 3]], mesh.points[t[k]]);
        const double l2 = dot(d, d);
        if (l2 > l2max) l2max = l2, longest = static_cast<std::uint8_t>(k);
    }
    const Point n = detail::raw_normal(mesh, f);
    len = norm(n);
    return {n[0] / len, n[1] / len, n[2] / len};
}

bool is_degenerate(double len, double l2max) { return !(len > 1e-12 * l2max) || !std::isfinite(len); }

// The MFs' unit normals for the crease test. A degenerate MF (area ~ 0 relative to its longest
// side squared) has no plane of its own: it borrows the normal of the MF across its longest side
// (of equally long ones, the one whose plane its own tiny normal is closest to), so that a sliver
// on a crease joins one side instead of gluing both sides together; if that fails its normal is
// zero and its MEs are never creases.
//
// Kept rounded to float: the crease test reads two normals at random per ME (in ME order), and 12
// bytes a normal instead of 24 keep twice as many of them in cache. A unit normal's components
// round by at most 2^-24 of themselves, so the dot product of two rounded normals (in double: the
// products are exact) is within 2^-23 (1.2e-7) of the exact one's; a test that close to the
// threshold is decided again from exact() (the double normals, recomputed by the same function),
// so the decisions are those of double normals, bit for bit.
class Normals {
public:
    Normals(const SurfaceMesh& mesh, const MeshEdges& edges, unsigned threads);
    const std::array<float, 3>& rounded(MeshFaceId f) const { return rounded_[f.value]; }
    Point exact(MeshFaceId f) const;

private:
    struct Borrow {
        std::uint32_t mf, from;
        double sign;
    };
    const SurfaceMesh& mesh_;
    std::vector<std::array<float, 3>> rounded_;
    std::vector<std::uint8_t> degenerate_;
    std::vector<Borrow> borrowed_;  // by mf, ascending: the degenerate MFs that borrow a normal
};

Point Normals::exact(MeshFaceId f) const {
    if (!degenerate_[f.value]) {
        double len, l2max;
        std::uint8_t longest;
        return own_unit_normal(mesh_, f, len, l2max, longest);
    }
    const auto it = std::lower_bound(borrowed_.begin(), borrowed_.end(), f.value,
                                     [](const Borrow& b, std::uint32_t v) { return b.mf < v; });
    if (it == borrowed_.end() || it->mf != f.value) return {0, 0, 0};
    const Point n = exact(MeshFaceId(it->from));
    return {it->sign * n[0], it->sign * n[1], it->sign * n[2]};
}

Normals::Normals(const SurfaceMesh& mesh, const MeshEdges& edges, unsigned threads) : mesh_(mesh) {
    const std::size_t nf = mesh.num_triangles();
    rounded_.resize(nf);
    degenerate_.assign(nf, 0);
    std::vector<std::uint8_t> longest(nf, 0);
    detail::for_chunks(threads, nf, kMinChunk, [&](unsigned, std::size_t begin, std::size_t end) {
        for (auto i = static_cast<std::uint32_t>(begin); i < end; ++i) {
            double len, l2max;
            const Point n = own_unit_normal(mesh, MeshFaceId(i), len, l2max, longest[i]);
            if (is_degenerate(len, l2max)) {
                degenerate_[i] = 1;
                rounded_[i] = {0, 0, 0};
            } else {
                rounded_[i] = {static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2])};
            }
        }
    });
    for (std::uint32_t i = 0; i < nf; ++i) {
        if (!degenerate_[i]) continue;
        const MeshFaceId f(i);
        // Sides as long as the longest to rounding (a sliver's two long sides often are) are all
        // candidates; of these the one whose neighbour's plane is closest to the sliver's own (tiny
        // but often exact) normal wins, so that the choice follows the geometry, not the corner order.
        const auto& t = mesh.triangles[f];
        const Point own = detail::raw_normal(mesh, f);
        const double own_len = norm(own);
        double l2[3], l2max = 0;
        for (int k = 0; k < 3; ++k) {
            const Point d = sub(mesh.points[t[(k + 1) % 3]], mesh.points[t[k]]);
            l2[k] = dot(d, d);
            l2max = std::max(l2max, l2[k]);
        }
        int best = -1;
        double best_score = -1;
        for (int k0 = 0; k0 < 3; ++k0) {
            const int k = (longest[i] + k0) % 3;  // the first longest side first: it wins ties
            if (l2[k] < l2max * (1 - 1e-12)) continue;
            const MeshEdgeId e = edges.face_edges[f][k];
            if (edges.face_count(e) != 2) continue;
            const MeshFaceId o = detail::across(edges, e, f);
            if (degenerate_[o.value]) continue;
            const double score = own_len > 0 ? std::abs(dot(own, exact(o))) / own_len : 0.0;
            if (score > best_score) best = k, best_score = score;
        }
        if (best < 0) continue;
        const MeshEdgeId e = edges.face_edges[f][best];
        const MeshFaceId o = detail::across(edges, e, f);
        const double sign = compatibly_oriented(mesh, edges, e, f, o) ? 1.0 : -1.0;
        borrowed_.push_back({i, o.value, sign});
        const Point n = exact(f);
        rounded_[i] = {static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2])};
    }
}

}  // namespace

namespace {

// TF ids by a key that does not depend on the order of the MFs, so that one body gets the same
// numbering from any mesh of it (a remesh cycle's output, the same mesh renumbered). With given
// features (a reference's BRep, a file's entities) the given face numbering comes first: a deformed
// mesh keeps its reference's order, whatever the deformation did to the geometry. Then the pair of
// regions on its sides (smaller first, the outside last; region ids follow the tags), its surface
// tag, then its geometry: its lexicographically smallest point (a corner, which the remeshing loop
// keeps), then its centroid. Ties left (none on a real body) keep the order of the smallest MF.
void renumber_canonically(Brep& brep, std::uint32_t num_faces) {
    const SurfaceMesh& mesh = brep.mesh;
    struct Key {
        std::uint32_t given = 0;  // the features' face, when given
        std::uint32_t low = UINT32_MAX, high = UINT32_MAX;
        Tag surface = kNoTag;
        Point lowest{INFINITY, INFINITY, INFINITY};
        Point centroid{0, 0, 0};
        std::size_t triangles = 0;
    };
    std::vector<Key> key(num_faces);
    std::vector<char> seen(num_faces, 0);
    for (MeshFaceId f : mesh.triangle_ids()) {
        const std::uint32_t t = brep.mesh_face_face[f].value;
        Key& k = key[t];
        if (!seen[t]) {
            seen[t] = 1;
            if (mesh.has_triangle_regions()) {
                const RegionPair p = mesh.triangle_regions[f];
                const std::uint32_t a = p.front.valid() ? p.front.value : UINT32_MAX, b = p.back.valid() ? p.back.value : UINT32_MAX;
                k.low = std::min(a, b), k.high = std::max(a, b);
            }
            if (mesh.has_surface_tags()) k.surface = mesh.surface_tag[f];
            if (!mesh.features.empty()) k.given = mesh.features.face[f];
        }
        for (MeshVertexId v : mesh.triangles[f]) {
            const Point& p = mesh.points[v];
            k.lowest = std::min(k.lowest, p);
            for (int i = 0; i < 3; ++i) k.centroid[i] += p[i];
        }
        ++k.triangles;
    }
    for (Key& k : key)
        for (int i = 0; i < 3; ++i) k.centroid[i] /= double(3 * std::max<std::size_t>(k.triangles, 1));
    std::vector<std::uint32_t> order(num_faces);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const Key &x = key[a], &y = key[b];
        return std::tie(x.given, x.low, x.high, x.surface, x.lowest, x.centroid, a) <
               std::tie(y.given, y.low, y.high, y.surface, y.lowest, y.centroid, b);
    });
    std::vector<std::uint32_t> to(num_faces);
    for (std::uint32_t i = 0; i < num_faces; ++i) to[order[i]] = i;
    for (FaceId& t : brep.mesh_face_face) t = FaceId(to[t.value]);
}

}  // namespace

void make_faces(Brep& brep, const FaceOptions& options, const EdgeDirections* directions) {
    const SurfaceMesh& mesh = brep.mesh;
    const MeshEdges& edges = brep.mesh_edges;
    const std::size_t nf = mesh.num_triangles(), ne = edges.size();
    directions = detail::directions_of(edges, directions);

    // Which MEs join their two MFs into one TF.
    const Normals normals(mesh, edges, options.threads);
    const double cos_crease = std::cos(options.crease_deg * std::numbers::pi / 180.0);
    constexpr double kRoundedDotError = 1e-6;  // the rounded normals' dot error is below 1.2e-7
    std::vector<std::uint8_t> joins(ne, 0);
    const SurfaceFeatures& features = mesh.features;
    const bool given = !features.empty();
    detail::for_chunks(options.threads, ne, kMinChunk, [&](unsigned, std::size_t begin, std::size_t end) {
        for (auto i = static_cast<std::uint32_t>(begin); i < end; ++i) {
            const MeshEdgeId e(i);
            if (edges.face_count(e) != 2) continue;
            const MeshFaceId a = edges.faces[e][0], b = edges.faces[e][1];
            if (!(directions ? detail::opposite_directions(edges, *directions, e) : compatibly_oriented(mesh, edges, e, a, b))) continue;
            if (mesh.has_triangle_regions() && !(mesh.triangle_regions[a] == mesh.triangle_regions[b])) continue;
            if (mesh.has_surface_tags() && mesh.surface_tag[a] != mesh.surface_tag[b]) continue;
            if (given) {  // the given features decide, not the angles
                const auto& ends = edges.ends[e];
                const std::array<MeshVertexId, 2> key{std::min(ends[0], ends[1]), std::max(ends[0], ends[1])};
                if (features.face[a] == features.face[b] &&
                    !std::binary_search(features.curve_edges.begin(), features.curve_edges.end(), key))
                    joins[i] = 1;
                continue;
            }
            const auto& ra = normals.rounded(a);
            const auto& rb = normals.rounded(b);
            // a zero normal rounds to zero and a unit one never does
            const bool zero = (ra[0] == 0 && ra[1] == 0 && ra[2] == 0) || (rb[0] == 0 && rb[1] == 0 && rb[2] == 0);
            if (!zero && options.crease_deg < 180.0) {
                const double d = double(ra[0]) * rb[0] + double(ra[1]) * rb[1] + double(ra[2]) * rb[2];
                const bool crease = d < cos_crease - kRoundedDotError   ? true
                                    : d > cos_crease + kRoundedDotError ? false
                                                                        : dot(normals.exact(a), normals.exact(b)) < cos_crease;
                if (crease) continue;
            }
            joins[i] = 1;
        }
    });

    // TFs: the classes of MFs joined by joining MEs, found by a union-find over the MEs in edge order
    // (streaming access, unlike a flood's walk); its roots are the smallest members, so numbering
    // the roots in MF order gives TF ids that follow their smallest MF id, as a flood from the
    // smallest unclassified MF would.
    brep.mesh_face_face.clear();
    brep.mesh_face_face.resize(nf);
    std::uint32_t num_faces = 0;
    {
        UnionFind classes(nf);
        for (MeshEdgeId e : edges.ends.ids())
            if (joins[e.value]) classes.unite(edges.faces[e][0].value, edges.faces[e][1].value);
        for (std::uint32_t f = 0; f < nf; ++f) {
            const std::uint32_t r = classes.find(f);
            brep.mesh_face_face[MeshFaceId(f)] = r == f ? FaceId(num_faces++) : brep.mesh_face_face[MeshFaceId(r)];
        }
    }

    renumber_canonically(brep, num_faces);

    // face_mesh_faces: counting sort, MFs ascending within each TF.
    auto& fm_off = brep.face_mesh_faces.offsets();
    auto& fm_items = brep.face_mesh_faces.items();
    fm_off.assign(num_faces + 1, 0);
    for (FaceId t : brep.mesh_face_face) ++fm_off[t.value + 1];
    for (std::uint32_t t = 0; t < num_faces; ++t) fm_off[t + 1] += fm_off[t];
    fm_items.assign(nf, MeshFaceId());
    {
        std::vector<std::uint32_t> pos(fm_off.begin(), fm_off.end() - 1);
        for (MeshFaceId f : mesh.triangle_ids()) fm_items[pos[brep.mesh_face_face[f].value]++] = f;
    }

    // face_bounding_edges: every non-joining ME bounds each distinct TF among its MFs, once.
    auto& fb_off = brep.face_bounding_edges.offsets();
    auto& fb_items = brep.face_bounding_edges.items();
    fb_off.assign(num_faces + 1, 0);
    std::vector<std::uint32_t> mark(num_faces, std::numeric_limits<std::uint32_t>::max());
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<std::uint32_t> pos;
        if (pass == 1) {
            for (std::uint32_t t = 0; t < num_faces; ++t) fb_off[t + 1] += fb_off[t];
            fb_items.assign(fb_off.back(), MeshEdgeId());
            pos.assign(fb_off.begin(), fb_off.end() - 1);
            std::fill(mark.begin(), mark.end(), std::numeric_limits<std::uint32_t>::max());
        }
        for (std::uint32_t i = 0; i < ne; ++i) {
            if (joins[i]) continue;
            for (MeshFaceId f : edges.faces[MeshEdgeId(i)]) {
                const std::uint32_t t = brep.mesh_face_face[f].value;
                if (mark[t] == i) continue;
                mark[t] = i;
                if (pass == 0) ++fb_off[t + 1];
                else fb_items[pos[t]++] = MeshEdgeId(i);
            }
        }
    }

    brep.face_regions.clear();
    brep.face_surface_tag.clear();
    brep.face_regions.resize(num_faces);
    brep.face_surface_tag.resize(num_faces, kNoTag);
    for (FaceId t : brep.face_ids()) {
        const MeshFaceId first = brep.face_mesh_faces[t][0];
        if (mesh.has_triangle_regions()) brep.face_regions[t] = mesh.triangle_regions[first];
        if (mesh.has_surface_tags()) brep.face_surface_tag[t] = mesh.surface_tag[first];
    }
}

}  // namespace meshbrep
