// Ray-parity containment of shells (paper §7.2.2) with a CGAL AABB tree over the candidate triangles
// and exact orientation predicates for every crossing. O(T log T) build, O(log T + hits) per ray.
#include "meshbrep/containment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace meshbrep {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 point(const Point& p) { return {p[0], p[1], p[2]}; }

std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// A pseudo-random unit direction, deterministic in (shell, attempt).
std::array<double, 3> direction(std::uint64_t seed) {
    std::uint64_t state = seed * 0x2545f4914f6cdd1dull + 1;
    for (;;) {
        std::array<double, 3> d;
        for (double& x : d) x = double(splitmix(state) >> 11) * 0x1.0p-52 - 1.0;
        double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (n > 0.1 && n <= 1.0) return {d[0] / n, d[1] / n, d[2] / n};
    }
}

enum class Hit { none, crossing, touch };

// Segment p -> q (q outside the bounding box of every triangle) against triangle abc, exactly.
Hit classify(const K::Point_3& p, const K::Point_3& q, const K::Triangle_3& t) {
    const auto& a = t.vertex(0);
    const auto& b = t.vertex(1);
    const auto& c = t.vertex(2);
    auto op = CGAL::orientation(a, b, c, p);
    auto oq = CGAL::orientation(a, b, c, q);
    if (op == CGAL::ZERO) return Hit::touch;  // the origin lies in this triangle's plane (and the
                                              // tree says the segment meets it): undecidable here
    if (oq == CGAL::ZERO || op == oq) return Hit::none;  // q is outside every triangle's box
    auto s1 = CGAL::orientation(p, q, a, b);
    auto s2 = CGAL::orientation(p, q, b, c);
    auto s3 = CGAL::orientation(p, q, c, a);
    if (s1 != CGAL::ZERO && s1 == s2 && s2 == s3) return Hit::crossing;
    bool pos = s1 == CGAL::POSITIVE || s2 == CGAL::POSITIVE || s3 == CGAL::POSITIVE;
    bool neg = s1 == CGAL::NEGATIVE || s2 == CGAL::NEGATIVE || s3 == CGAL::NEGATIVE;
    if (pos && neg) return Hit::none;
    return Hit::touch;  // through an edge or a vertex
}

}  // namespace

ContainmentResult shell_containment(const SurfaceMesh& mesh, const CsrList<ShellId, MeshFaceId>& candidates,
                                    const CsrList<ShellId, RayOrigin>& origins) {
    ContainmentResult out;
    const std::size_t nshells = std::max(candidates.size(), origins.size());
    // Distinct candidate MFs and, per MF, the candidate shells it belongs to (CSR by sorting pairs).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (MF, shell)
    pairs.reserve(candidates.items().size());
    for (std::uint32_t s = 0; s < candidates.size(); ++s)
        for (MeshFaceId f : candidates[ShellId(s)]) pairs.push_back({f.value, s});
    std::sort(pairs.begin(), pairs.end());
    std::vector<MeshFaceId> tri_face;
    std::vector<std::uint32_t> owner_offset{0};
    std::vector<std::uint32_t> owners;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        if (i > 0 && pairs[i].first == pairs[i - 1].first) {
            if (pairs[i].second != pairs[i - 1].second) {
                owners.push_back(pairs[i].second);
                owner_offset.back() = static_cast<std::uint32_t>(owners.size());
            }
            continue;
        }
        tri_face.push_back(MeshFaceId(pairs[i].first));
        owners.push_back(pairs[i].second);
        owner_offset.push_back(static_cast<std::uint32_t>(owners.size()));
    }
    pairs.clear();
    pairs.shrink_to_fit();

    auto emit_empty = [&] {
        for (std::size_t s = 0; s < nshells; ++s) out.containers.close_row();
    };
    if (tri_face.empty()) {
        emit_empty();
        return out;
    }
    Triangles tris;
    tris.reserve(tri_face.size());
    for (MeshFaceId f : tri_face) {
        const auto& t = mesh.triangles[f];
        tris.emplace_back(point(mesh.points[t[0]]), point(mesh.points[t[1]]), point(mesh.points[t[2]]));
    }
    Tree tree(tris.cbegin(), tris.cend());
    tree.build();
    // A segment length that leaves the bounding box of every point from anywhere inside it.
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const Point& p : mesh.points)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                            (hi[2] - lo[2]) * (hi[2] - lo[2]));
    const double length = 4.0 * diag + 1.0;

    std::vector<std::uint8_t> parity(nshells, 0);
    std::vector<std::uint32_t> touched;
    std::vector<Tree::Primitive_id> hits;
    constexpr int kMaxTries = 64;
    for (std::uint32_t s = 0; s < nshells; ++s) {
        const std::size_t norigins = s < origins.size() ? origins.row_size(ShellId(s)) : 0;
        bool decided = false;
        for (int attempt = 0; norigins > 0 && attempt < kMaxTries && !decided; ++attempt) {
            const RayOrigin o = origins[ShellId(s)][static_cast<std::size_t>(attempt) % norigins];
            const auto& t = mesh.triangles[o.face];
            const Point& a = mesh.points[t[0]];
            const Point& b = mesh.points[t[1]];
            const Point& c = mesh.points[t[2]];
            double u[3], v[3], n[3];
            for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], v[k] = c[k] - a[k];
            n[0] = u[1] * v[2] - u[2] * v[1];
            n[1] = u[2] * v[0] - u[0] * v[2];
            n[2] = u[0] * v[1] - u[1] * v[0];
            double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (!(nn > 0)) continue;  // zero-area origin: try the next one
            auto d = direction((std::uint64_t(s) << 8) + std::uint64_t(attempt));
            double dn = (d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / nn;
            if (std::abs(dn) < 0.05) continue;  // nearly in the triangle's plane: a new direction
            if ((dn > 0) != o.front)
                for (double& x : d) x = -x;
            const Point p{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
            const K::Point_3 kp = point(p);
            const K::Point_3 kq(p[0] + length * d[0], p[1] + length * d[1], p[2] + length * d[2]);
            ++out.rays;
            hits.clear();
            tree.all_intersected_primitives(K::Segment_3(kp, kq), std::back_inserter(hits));
            bool touch = false;
            for (const auto& id : hits) {
                const std::size_t i = static_cast<std::size_t>(id - tris.cbegin());
                if (tri_face[i] == o.face) continue;
                Hit h = classify(kp, kq, *id);
                if (h == Hit::touch) {
                    touch = true;
                    break;
                }
                if (h == Hit::none) continue;
                for (std::uint32_t k = owner_offset[i]; k < owner_offset[i + 1]; ++k) {
                    std::uint32_t w = owners[k];
                    if (w == s) continue;
                    if (!(parity[w] & 2u)) {
                        touched.push_back(w);
                        parity[w] |= 2u;  // seen on this ray
                    }
                    parity[w] ^= 1u;
                }
            }
            if (touch) {
                ++out.recasts;
            } else {
                decided = true;
                std::sort(touched.begin(), touched.end());
                for (std::uint32_t w : touched)
                    if (parity[w] & 1u) out.containers.push_item(ShellId(w));
            }
            for (std::uint32_t w : touched) parity[w] = 0;
            touched.clear();
        }
        if (norigins > 0 && !decided) ++out.undecided;
        out.containers.close_row();
    }
    return out;
}

}  // namespace meshbrep
