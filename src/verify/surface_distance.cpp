// Two-sided Hausdorff distance per TF between an old and a new triangulation (surface_distance.hpp).
//
// One side, from the triangles A to the triangles B (in an AABB tree): h = sup over p in A of
// d(p, B). Sampled values d(p_i, B) at points of A only bound h from below; the bound from above
// comes from convexity: the distance to ONE triangle T of B is a convex function, so on a piece S
// of A (a triangle) its maximum is at a corner of S, and d(p, B) <= d(p, T) for every p. So for
// S with corners p0 p1 p2, U(S) = min over a few candidate T (the triangles nearest p0, p1, p2 and
// S's centroid) of max_i d(p_i, T) bounds d(., B) on all of S. Where S spans a fold of B that
// bound is loose; there d(., B) being 1-Lipschitz gives d(c, B) + max_i |p_i - c| (S lies in the
// ball about its centroid c through its farthest corner), and U(S) is the smaller of the two.
// L, the lower bound, is first the largest d(q, B) over the corners and centroids of all of A;
// then each triangle of A is split into 4 (at its edge midpoints), recursively, until
// U(S) <= kSlack L + eps (so at the end h is within kSlack - 1 plus eps of the lower bound), or for
// at most kMaxDepth levels more than it takes to make a piece of A as small as B's median edge
// (a bound from one triangle of B is tight only on a piece no larger than it; at most
// kDepthLimit levels); a piece left at the last level counts with U(S) itself. The result is
// max(kSlack L + eps, the largest U left): never below the true h. eps = 1e-12 of the TF's
// bounding box diagonal.
#include "meshbrep/surface_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>

#include "util/parallel.hpp"

namespace meshbrep {
namespace {

// Plain doubles: distances are measured, not decided, and the filtered predicates of the exact
// kernel (with their exact fallback in the tree's sphere-box tests) cost more than the queries.
using K = CGAL::Simple_cartesian<double>;
using P3 = K::Point_3;
using T3 = K::Triangle_3;
using Triangles = std::vector<T3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

constexpr int kMaxDepth = 3, kDepthLimit = 7;
constexpr double kSlack = 1.5;

double dist(const P3& p, const T3& t) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, t))); }

P3 mid(const P3& a, const P3& b) { return CGAL::midpoint(a, b); }

// sup over A of the distance to B (tree over B), bounded from above as the file's comment says.
double longest_edge(const P3& a, const P3& b, const P3& c) {
    return std::sqrt(CGAL::to_double(std::max({CGAL::squared_distance(a, b), CGAL::squared_distance(b, c), CGAL::squared_distance(c, a)})));
}

double one_side(const Triangles& A, const Triangles& B, double eps) {
    if (A.empty() || B.empty()) return 0;
    std::vector<double> lengths;
    lengths.reserve(B.size());
    for (const T3& t : B) lengths.push_back(longest_edge(t[0], t[1], t[2]));
    std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2), lengths.end());
    const double b_edge = lengths[lengths.size() / 2];
    Tree tree(B.begin(), B.end());
    tree.accelerate_distance_queries();
    // A point with its distance to B and the triangle of B nearest it; a piece's corners are
    // measured once and handed to the pieces it splits into.
    struct Corner {
        P3 p;
        double d;
        Triangles::const_iterator near;
    };
    auto measure = [&](const P3& p) {
        const auto hit = tree.closest_point_and_primitive(p);
        return Corner{p, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, hit.first))), hit.second};
    };
    struct Piece {
        Corner k[3];
        int depth, max_depth;
    };
    double lower = 0, left = 0;
    std::vector<std::array<Corner, 4>> top;  // corners and centroid of each triangle of A
    top.reserve(A.size());
    for (const T3& t : A) {
        top.push_back({measure(t[0]), measure(t[1]), measure(t[2]), measure(CGAL::centroid(t[0], t[1], t[2]))});
        for (const Corner& c : top.back()) lower = std::max(lower, c.d);
    }
    std::vector<Piece> stack;
    for (std::size_t i = 0; i < A.size(); ++i) {
        const T3& t = A[i];
        const double ratio = b_edge > 0 ? longest_edge(t[0], t[1], t[2]) / b_edge : 1;
        const int extra = ratio > 1 ? int(std::ceil(std::log2(ratio))) : 0;
        stack.push_back({{top[i][0], top[i][1], top[i][2]}, 0, std::min(kMaxDepth + extra, kDepthLimit)});
        bool first = true;
        while (!stack.empty()) {
            const Piece s = stack.back();
            stack.pop_back();
            const Corner c = first ? top[i][3] : measure(CGAL::centroid(s.k[0].p, s.k[1].p, s.k[2].p));
            first = false;
            lower = std::max(lower, c.d);
            double rho = 0;
            for (int j = 0; j < 3; ++j) rho = std::max(rho, std::sqrt(CGAL::to_double(CGAL::squared_distance(s.k[j].p, c.p))));
            double upper = c.d + rho;
            for (const auto& near : {s.k[0].near, s.k[1].near, s.k[2].near, c.near})
                upper = std::min(upper, std::max({dist(s.k[0].p, *near), dist(s.k[1].p, *near), dist(s.k[2].p, *near)}));
            if (upper <= kSlack * lower + eps) continue;
            if (s.depth == s.max_depth) {
                left = std::max(left, upper);
                continue;
            }
            const Corner m01 = measure(mid(s.k[0].p, s.k[1].p)), m12 = measure(mid(s.k[1].p, s.k[2].p)),
                         m20 = measure(mid(s.k[2].p, s.k[0].p));
            lower = std::max({lower, m01.d, m12.d, m20.d});
            const int d = s.depth + 1;
            stack.push_back({{s.k[0], m01, m20}, d, s.max_depth});
            stack.push_back({{m01, s.k[1], m12}, d, s.max_depth});
            stack.push_back({{m20, m12, s.k[2]}, d, s.max_depth});
            stack.push_back({{m01, m12, m20}, d, s.max_depth});
        }
    }
    return std::max(kSlack * lower + eps, left);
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
