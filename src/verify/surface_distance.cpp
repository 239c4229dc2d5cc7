// Two-sided Hausdorff distance per TF between an old and a new triangulation (surface_distance.hpp).
//
// One side, from the triangles A to the triangles B (in an AABB tree): h = sup over p in A of
// d(p, B). Sampled values d(p_i, B) at points of A only bound h from below; the bound from above
// comes from convexity: the distance to ONE triangle T of B is a convex function, so on a piece S
// of A (a triangle) its maximum is at a corner of S, and d(p, B) <= d(p, T) for every p. So for
// S with corners p0 p1 p2, U(S) = min over a few candidate T (the triangles nearest p0, p1, p2 and
// S's centroid) of max_i d(p_i, T) bounds d(., B) on all of S. Each triangle of A is split into 4
// (at its edge midpoints), recursively, until U(S) <= 1.1 L + eps, L the largest sampled value so
// far (so at the end h is within 10% plus eps of the lower bound), or for at most kMaxDepth levels;
// a piece left at the last level counts with U(S) itself. The result is max(1.1 L + eps, the
// largest U left): never below the true h. eps = 1e-12 of the TF's bounding box diagonal.
#include "meshbrep/surface_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "util/parallel.hpp"

namespace meshbrep {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using T3 = K::Triangle_3;
using Triangles = std::vector<T3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

constexpr int kMaxDepth = 5;

double dist(const P3& p, const T3& t) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, t))); }

P3 mid(const P3& a, const P3& b) { return CGAL::midpoint(a, b); }

// sup over A of the distance to B (tree over B), bounded from above as the file's comment says.
double one_side(const Triangles& A, const Triangles& B, double eps) {
    if (A.empty() || B.empty()) return 0;
    Tree tree(B.begin(), B.end());
    tree.accelerate_distance_queries();
    struct Piece {
        P3 p[3];
        int depth;
    };
    double lower = 0, left = 0;
    std::vector<Piece> stack;
    for (const T3& t : A) {
        stack.push_back({{t[0], t[1], t[2]}, 0});
        while (!stack.empty()) {
            const Piece s = stack.back();
            stack.pop_back();
            const P3 q[4] = {s.p[0], s.p[1], s.p[2], CGAL::centroid(s.p[0], s.p[1], s.p[2])};
            Triangles::const_iterator cand[4];
            for (int i = 0; i < 4; ++i) {
                const auto hit = tree.closest_point_and_primitive(q[i]);
                cand[i] = hit.second;
                lower = std::max(lower, std::sqrt(CGAL::to_double(CGAL::squared_distance(q[i], hit.first))));
            }
            double upper = INFINITY;
            for (const auto& c : cand)
                upper = std::min(upper, std::max({dist(s.p[0], *c), dist(s.p[1], *c), dist(s.p[2], *c)}));
            if (upper <= 1.1 * lower + eps) continue;
            if (s.depth == kMaxDepth) {
                left = std::max(left, upper);
                continue;
            }
            const P3 m01 = mid(s.p[0], s.p[1]), m12 = mid(s.p[1], s.p[2]), m20 = mid(s.p[2], s.p[0]);
            const int d = s.depth + 1;
            stack.push_back({{s.p[0], m01, m20}, d});
            stack.push_back({{m01, s.p[1], m12}, d});
            stack.push_back({{m20, m12, s.p[2]}, d});
            stack.push_back({{m01, m12, m20}, d});
        }
    }
    return std::max(1.1 * lower + eps, left);
}

}  // namespace

std::vector<FaceDistance> face_distances(const Brep& old, const SurfaceMesh& new_mesh,
                                         const IdVector<MeshFaceId, FaceId>& new_face, unsigned threads) {
    const std::size_t nf = old.num_faces();
    std::vector<Triangles> was(nf), is(nf);
    auto tri = [](const auto& pts, const auto& t) {
        auto p = [&](int i) { return P3(pts[t[i]][0], pts[t[i]][1], pts[t[i]][2]); };
        return T3(p(0), p(1), p(2));
    };
    for (FaceId f : old.face_ids())
        for (MeshFaceId mf : old.face_mesh_faces[f]) was[f.value].push_back(tri(old.mesh.points, old.mesh.triangles[mf]));
    for (MeshFaceId t : new_mesh.triangle_ids())
        if (new_face[t].valid() && new_face[t].value < nf)
            is[new_face[t].value].push_back(tri(new_mesh.points, new_mesh.triangles[t]));
    std::vector<FaceDistance> out(nf);
    detail::for_chunks(detail::thread_count(threads), nf, 1, [&](unsigned, std::size_t begin, std::size_t end) {
        for (std::size_t f = begin; f < end; ++f) {
            FaceDistance& d = out[f];
            double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
            for (const T3& t : was[f])
                for (int i = 0; i < 3; ++i)
                    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], t[i][k]), hi[k] = std::max(hi[k], t[i][k]);
            const double diag = was[f].empty() ? 0 : std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                                               (hi[2] - lo[2]) * (hi[2] - lo[2]));
            const double eps = 1e-12 * diag;
            d.new_to_old = one_side(is[f], was[f], eps);
            d.old_to_new = one_side(was[f], is[f], eps);
            for (const T3& t : was[f]) d.old_area += std::sqrt(CGAL::to_double(t.squared_area()));
            for (const T3& t : is[f]) d.new_area += std::sqrt(CGAL::to_double(t.squared_area()));
        }
    });
    return out;
}

}  // namespace meshbrep
