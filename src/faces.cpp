// MAKE_TF (paper §4): MFs flooded into TFs across "joining" MEs (manifold, compatibly oriented, not
// a crease, same region pair and surface tag); every other ME bounds the TFs it touches. O(#MF + #ME).
#include "meshbrep/faces.hpp"

#include <cmath>
#include <algorithm>
#include <limits>
#include <numbers>
#include <vector>

#include "parallel.hpp"
#include "surface_brep_util.hpp"
#include "union_find.hpp"
#include "meshbrep/orient.hpp"

namespace meshbrep {

namespace {

constexpr std::size_t kMinChunk = 1 << 15;  // MFs or MEs per thread at least: below, one thread

// Unit normal of every MF. A degenerate MF (area ~ 0 relative to its longest side squared) has no
// plane of its own: it borrows the normal of the MF across its longest side (of equally long ones,
// the one whose plane its own tiny normal is closest to), so that a sliver on a
// crease joins one side instead of gluing both sides together; if that fails its normal is zero
// and its MEs are never creases.
std::vector<Point> unit_normals(const SurfaceMesh& mesh, const MeshEdges& edges, unsigned threads) {
    const std::size_t nf = mesh.num_triangles();
    std::vector<Point> normal(nf);
    std::vector<std::uint8_t> degenerate(nf, 0);
    std::vector<std::uint8_t> longest(nf, 0);
    detail::for_chunks(threads, nf, kMinChunk, [&](unsigned, std::size_t begin, std::size_t end) {
        for (auto i = static_cast<std::uint32_t>(begin); i < end; ++i) {
            const MeshFaceId f(i);
            const auto& t = mesh.triangles[f];
            double l2max = 0;
            for (int k = 0; k < 3; ++k) {
                const Point d = detail::sub(mesh.points[t[(k + 1) % 3]], mesh.points[t[k]]);
                const double l2 = detail::dot(d, d);
                if (l2 > l2max) l2max = l2, longest[i] = static_cast<std::uint8_t>(k);
            }
            const Point n = detail::raw_normal(mesh, f);
            const double len = detail::norm(n);
            if (!(len > 1e-12 * l2max) || !std::isfinite(len)) {
                degenerate[i] = 1;
                normal[i] = {0, 0, 0};
            } else {
                normal[i] = {n[0] / len, n[1] / len, n[2] / len};
            }
        }
    });
    for (std::uint32_t i = 0; i < nf; ++i) {
        if (!degenerate[i]) continue;
        const MeshFaceId f(i);
        // Sides as long as the longest to rounding (a sliver's two long sides often are) are all
        // candidates; of these the one whose neighbour's plane is closest to the sliver's own (tiny
        // but often exact) normal wins, so that the choice follows the geometry, not the corner order.
        const auto& t = mesh.triangles[f];
        const Point own = detail::raw_normal(mesh, f);
        const double own_len = detail::norm(own);
        double l2[3], l2max = 0;
        for (int k = 0; k < 3; ++k) {
            const Point d = detail::sub(mesh.points[t[(k + 1) % 3]], mesh.points[t[k]]);
            l2[k] = detail::dot(d, d);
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
            if (degenerate[o.value]) continue;
            const double score = own_len > 0 ? std::abs(detail::dot(own, normal[o.value])) / own_len : 0.0;
            if (score > best_score) best = k, best_score = score;
        }
        if (best < 0) continue;
        const MeshEdgeId e = edges.face_edges[f][best];
        const MeshFaceId o = detail::across(edges, e, f);
        const double s = compatibly_oriented(mesh, edges, e, f, o) ? 1.0 : -1.0;
        normal[i] = {s * normal[o.value][0], s * normal[o.value][1], s * normal[o.value][2]};
    }
    return normal;
}

}  // namespace

void make_faces(Brep& brep, const FaceOptions& options, const EdgeRuns* runs) {
    const SurfaceMesh& mesh = brep.mesh;
    const MeshEdges& edges = brep.mesh_edges;
    const std::size_t nf = mesh.num_triangles(), ne = edges.size();
    runs = detail::runs_of(edges, runs);

    // Which MEs join their two MFs into one TF.
    const std::vector<Point> normal = unit_normals(mesh, edges, options.threads);
    const double cos_crease = std::cos(options.crease_deg * std::numbers::pi / 180.0);
    std::vector<std::uint8_t> joins(ne, 0);
    detail::for_chunks(options.threads, ne, kMinChunk, [&](unsigned, std::size_t begin, std::size_t end) {
        for (auto i = static_cast<std::uint32_t>(begin); i < end; ++i) {
            const MeshEdgeId e(i);
            if (edges.face_count(e) != 2) continue;
            const MeshFaceId a = edges.faces[e][0], b = edges.faces[e][1];
            if (!(runs ? detail::runs_opposite(edges, *runs, e) : compatibly_oriented(mesh, edges, e, a, b))) continue;
            if (mesh.has_sides() && !(mesh.sides[a] == mesh.sides[b])) continue;
            if (mesh.has_surface_tags() && mesh.surface_tag[a] != mesh.surface_tag[b]) continue;
            const Point& na = normal[a.value];
            const Point& nb = normal[b.value];
            const bool zero = detail::dot(na, na) == 0 || detail::dot(nb, nb) == 0;
            if (!zero && detail::dot(na, nb) < cos_crease && options.crease_deg < 180.0) continue;  // crease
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
        for (std::uint32_t i = 0; i < ne; ++i)
            if (joins[i]) classes.unite(edges.faces[MeshEdgeId(i)][0].value, edges.faces[MeshEdgeId(i)][1].value);
        for (std::uint32_t f = 0; f < nf; ++f) {
            const std::uint32_t r = classes.find(f);
            brep.mesh_face_face[MeshFaceId(f)] = r == f ? FaceId(num_faces++) : brep.mesh_face_face[MeshFaceId(r)];
        }
    }

    // face_mesh_faces: counting sort, MFs ascending within each TF.
    auto& fm_off = brep.face_mesh_faces.offsets();
    auto& fm_items = brep.face_mesh_faces.items();
    fm_off.assign(num_faces + 1, 0);
    for (FaceId t : brep.mesh_face_face) ++fm_off[t.value + 1];
    for (std::uint32_t t = 0; t < num_faces; ++t) fm_off[t + 1] += fm_off[t];
    fm_items.assign(nf, MeshFaceId());
    {
        std::vector<std::uint32_t> pos(fm_off.begin(), fm_off.end() - 1);
        for (std::uint32_t i = 0; i < nf; ++i) fm_items[pos[brep.mesh_face_face[MeshFaceId(i)].value]++] = MeshFaceId(i);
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
    for (std::uint32_t t = 0; t < num_faces; ++t) {
        const MeshFaceId first = brep.face_mesh_faces[FaceId(t)][0];
        if (mesh.has_sides()) brep.face_regions[FaceId(t)] = mesh.sides[first];
        if (mesh.has_surface_tags()) brep.face_surface_tag[FaceId(t)] = mesh.surface_tag[first];
    }
}

}  // namespace meshbrep
