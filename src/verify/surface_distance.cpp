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
// kDepthLimit levels), or until U(S) <= kFloor times B's median edge (too close to matter); a
// piece left at the last level or at the floor counts with U(S) itself. The result is
// max(kSlack L + eps, the largest U left): never below the true h. eps = 1e-12 of the TF's
// bounding box diagonal. A's triangles are taken in blocks of kBlock, the blocks shared among the
// threads; each block has its own cache of measured points and hints.
#include "meshbrep/surface_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <unordered_map>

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
constexpr double kSlack = 1.5, kFloor = 1e-3;

double dist(const P3& p, const T3& t) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, t))); }

P3 mid(const P3& a, const P3& b) { return CGAL::midpoint(a, b); }

// sup over A of the distance to B (tree over B), bounded from above as the file's comment says.
double longest_edge(const P3& a, const P3& b, const P3& c) {
    return std::sqrt(CGAL::to_double(std::max({CGAL::squared_distance(a, b), CGAL::squared_distance(b, c), CGAL::squared_distance(c, a)})));
}

// An upper bound of d(., {TA, TB}) on the triangle (P0, P1, P2) when TA and TB share an edge (u, v):
// a plane through that edge (along the mean of their normals) cuts the triangle into two convex
// parts, and on the part on TA's side d(., B) <= d(., TA), convex, at most its value at the part's
// corners (the triangle's corners on that side and where its sides cross the plane); the same on
// TB's side. Where the piece straddles the edge between two triangles of B that together cover it,
// this is about the true distance, while one triangle alone bounds it only by the piece's size.
// Infinity when they share no edge (any plane would do; this one is tight only there).
double split_bound(const P3& p0, const P3& p1, const P3& p2, const T3& ta, const T3& tb) {
    int shared[2], in_a[2], n = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (ta[i] == tb[j] && n < 2) shared[n] = j, in_a[n] = i, ++n;
    if (n != 2) return INFINITY;
    const P3 &u = tb[shared[0]], &v = tb[shared[1]];
    const P3& wa = ta[3 - in_a[0] - in_a[1]];
    K::Vector_3 na = CGAL::normal(ta[0], ta[1], ta[2]), nb = CGAL::normal(tb[0], tb[1], tb[2]);
    const double la = std::sqrt(na.squared_length()), lb = std::sqrt(nb.squared_length());
    if (!(la > 0) || !(lb > 0)) return INFINITY;
    na = na / la;
    nb = nb / lb;
    if (na * nb < 0) nb = -nb;
    const K::Vector_3 m = CGAL::cross_product(v - u, na + nb);
    const double side_a = (wa - u) * m;
    if (!(side_a != 0)) return INFINITY;
    const P3* p[3] = {&p0, &p1, &p2};
    double side[3], worst = 0;
    for (int i = 0; i < 3; ++i) {
        side[i] = ((*p[i] - u) * m) * (side_a > 0 ? 1 : -1);
        if (side[i] >= 0) worst = std::max(worst, dist(*p[i], ta));
        if (side[i] <= 0) worst = std::max(worst, dist(*p[i], tb));
    }
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        if (!(side[i] * side[j] < 0)) continue;
        const P3 x = *p[i] + (*p[j] - *p[i]) * (side[i] / (side[i] - side[j]));
        worst = std::max({worst, dist(x, ta), dist(x, tb)});
    }
    return worst;
}

// A point by its exact coordinates, as a hash key.
using PointKey = std::array<double, 3>;
PointKey key(const P3& p) { return {p.x(), p.y(), p.z()}; }
struct PointKeyHash {
    std::size_t operator()(const PointKey& k) const {
        std::size_t h = 0;
        for (double v : k) h = h * 1000003u ^ std::hash<double>()(v);
        return h;
    }
};

// The triangles of B around each of their corners (by exact coordinates), for fan_bound.
class Fans {
public:
    explicit Fans(const Triangles& b) : b_(b) {
        for (std::size_t i = 0; i < b.size(); ++i)
            for (int k = 0; k < 3; ++k) around_[key(b[i][k])].push_back(std::uint32_t(i));
    }
    const std::vector<std::uint32_t>* at(const P3& v) const {
        const auto it = around_.find(key(v));
        return it == around_.end() ? nullptr : &it->second;
    }
    const Triangles& triangles() const { return b_; }

private:
    const Triangles& b_;
    std::unordered_map<PointKey, std::vector<std::uint32_t>, PointKeyHash> around_;
};

// An upper bound of d(., B) on the triangle (P0, P1, P2) from the fan of B's triangles around
// their corner V: around the line through V along the fan's mean normal n, each fan triangle
// spans an angular sector (its two edges at V seen along n); when the sectors tile the full turn
// (V inside its TF; on its boundary, the gap left is given to the fan's end triangles), they cut
// the triangle into convex parts, each inside one sector, and on the part in T's sector
// d(., B) <= d(., T), convex, at most its value at the part's corners. Tight where the piece lies
// over the fan, which one triangle or the edge between two bound only by the piece's size.
// Infinity when the fan is folded over n or its sectors overlap.
double fan_bound(const P3& p0, const P3& p1, const P3& p2, const P3& v, const Fans& fans) {
    const std::vector<std::uint32_t>* ring = fans.at(v);
    if (!ring) return INFINITY;
    const Triangles& b = fans.triangles();
    std::vector<K::Vector_3> normal;
    normal.reserve(ring->size());
    K::Vector_3 n(0, 0, 0);
    for (std::uint32_t t : *ring) normal.push_back(CGAL::normal(b[t][0], b[t][1], b[t][2])), n = n + normal.back();
    const double ln = std::sqrt(n.squared_length());
    if (!(ln > 0)) return INFINITY;
    n = n / ln;
    for (const K::Vector_3& m : normal)
        if (!(m * n > 0)) return INFINITY;  // folded over n
    // Each triangle's sector: from its edge to A to its edge to B, counterclockwise about n (the
    // triangle's own orientation, which agrees with n), as angles in a plane across n.
    const K::Vector_3 any = std::abs(n.x()) < 0.6 ? K::Vector_3(1, 0, 0) : K::Vector_3(0, 1, 0);
    K::Vector_3 e1 = CGAL::cross_product(n, any);
    e1 = e1 / std::sqrt(e1.squared_length());
    const K::Vector_3 e2 = CGAL::cross_product(n, e1);
    struct Sector {
        double from, to;
        std::uint32_t t;
        K::Vector_3 a, b;  // the edges at V, across n
    };
    std::vector<Sector> sectors;
    sectors.reserve(ring->size());
    auto across = [&](const P3& q) {
        const K::Vector_3 d = q - v;
        return K::Vector_3(0, 0, 0) + e1 * (d * e1) + e2 * (d * e2);
    };
    constexpr double kTurn = 2 * M_PI;
    for (std::uint32_t t : *ring) {
        const T3& x = b[t];
        const int i = x[0] == v ? 0 : x[1] == v ? 1 : 2;
        const K::Vector_3 a = across(x[(i + 1) % 3]), c = across(x[(i + 2) % 3]);
        const double from = std::atan2(a * e2, a * e1), to = std::atan2(c * e2, c * e1);
        double width = to - from;
        if (width < 0) width += kTurn;
        if (!(width > 0 && width < M_PI)) return INFINITY;
        sectors.push_back({from, from + width, t, a, c});
    }
    // The sectors tile the turn: sorted by their start, each ends where the next starts (the same
    // corner gives the same angle, bit for bit), and the last where the first does, one turn on;
    // but for one gap at most, where V is on its TF's boundary: the gap is cut into sectors under
    // half a turn, the first half of them given to the triangle before it, the rest to the one after
    // (any triangle of B bounds d(., B); these are the nearest to points there).
    std::sort(sectors.begin(), sectors.end(), [](const Sector& x, const Sector& y) { return x.from < y.from; });
    int gaps = 0;
    const std::size_t fan = sectors.size();
    for (std::size_t i = 0; i < fan; ++i) {
        const Sector x = sectors[i], after = sectors[(i + 1) % fan];  // copies: the loop appends
        const double next = i + 1 < fan ? after.from : after.from + kTurn;
        if (std::abs(x.to - next) <= 1e-12) continue;
        if (next < x.to || ++gaps > 1) return INFINITY;  // overlapping sectors, or two gaps
        const double width = next - x.to;
        const int parts = int(width / (0.9 * M_PI)) + 1;
        K::Vector_3 from = x.b;
        for (int j = 1; j <= parts; ++j) {
            const double angle = x.to + width * j / parts;
            const K::Vector_3 to = j == parts ? after.a : e1 * std::cos(angle) + e2 * std::sin(angle);
            sectors.push_back({0, 0, 2 * j <= parts + 1 ? x.t : after.t, from, to});
            from = to;
        }
    }
    // Each part: the triangle clipped to the sector's two half-spaces (through V, containing n).
    double worst = 0;
    std::vector<P3> poly, next;
    for (const Sector& x : sectors) {
        poly.assign({p0, p1, p2});
        for (const K::Vector_3 m : {CGAL::cross_product(n, x.a), CGAL::cross_product(x.b, n)}) {
            next.clear();
            for (std::size_t i = 0; i < poly.size(); ++i) {
                const P3 &q = poly[i], &r = poly[(i + 1) % poly.size()];
                const double sq = (q - v) * m, sr = (r - v) * m;
                if (sq >= 0) next.push_back(q);
                if ((sq > 0 && sr < 0) || (sq < 0 && sr > 0)) next.push_back(q + (r - q) * (sq / (sq - sr)));
            }
            poly.swap(next);
            if (poly.empty()) break;
        }
        for (const P3& q : poly) worst = std::max(worst, dist(q, b[x.t]));
    }
    return worst;
}

// A point with its distance to B and the nearest point and triangle of B.
struct Corner {
    P3 p;
    double d;
    Tree::Point_and_primitive_id near;
};

// The points of one block of A: every point is measured once (a corner shared by
// triangles, a midpoint shared by two pieces), each query starting from the answer of a point
// next to it, which bounds the tree's search from the start.
class Measurer {
public:
    explicit Measurer(const Tree& tree) : tree_(tree) {}

    Corner at(const P3& p, const Tree::Point_and_primitive_id* hint) {
        const PointKey k = key(p);
        if (const auto it = seen_.find(k); it != seen_.end()) return it->second;
        const auto hit = hint ? tree_.closest_point_and_primitive(p, *hint) : tree_.closest_point_and_primitive(p);
        const Corner c{p, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, hit.first))), hit};
        seen_.emplace(k, c);
        return c;
    }

private:
    const Tree& tree_;
    std::unordered_map<PointKey, Corner, PointKeyHash> seen_;
};

struct Piece {
    Corner k[3];
    int depth, max_depth;
};

// Triangles of A per block. Each block is measured on its own (its own cache, its hints from its
// own points) and refined from the lower bound of all of A's corners and centroids, so the result
// does not depend on how blocks are given to threads.
constexpr std::size_t kBlock = 256;

double one_side(const Triangles& A, const Triangles& B, double eps, unsigned threads) {
    if (A.empty() || B.empty()) return 0;
    std::vector<double> lengths;
    lengths.reserve(B.size());
    for (const T3& t : B) lengths.push_back(longest_edge(t[0], t[1], t[2]));
    std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2), lengths.end());
    const double b_edge = lengths[lengths.size() / 2];
    const double floor = kFloor * b_edge;
    Tree tree(B.begin(), B.end());
    tree.accelerate_distance_queries();
    const Fans fans(B);
    const std::size_t blocks = (A.size() + kBlock - 1) / kBlock;
    const unsigned chunks = std::max(1u, std::min<unsigned>(detail::thread_count(threads), unsigned(blocks)));
    // Corners and centroid of each triangle of A, and the largest of their distances: the first
    // lower bound. Chunk c measures blocks [blocks c / chunks, blocks (c + 1) / chunks).
    std::vector<std::array<Corner, 4>> top(A.size());
    std::vector<double> block_lower(blocks, 0.0), block_left(blocks, 0.0);
    detail::for_chunks(chunks, blocks, 1, [&](unsigned, std::size_t b0, std::size_t b1) {
        for (std::size_t blk = b0; blk < b1; ++blk) {
            Measurer m(tree);
            const std::size_t first = blk * kBlock;
            for (std::size_t i = first; i < std::min(A.size(), first + kBlock); ++i) {
                const T3& t = A[i];
                const Corner k0 = m.at(t[0], i > first ? &top[i - 1][0].near : nullptr);
                top[i] = {k0, m.at(t[1], &k0.near), m.at(t[2], &k0.near), m.at(CGAL::centroid(t[0], t[1], t[2]), &k0.near)};
                for (const Corner& k : top[i]) block_lower[blk] = std::max(block_lower[blk], k.d);
            }
        }
    });
    const double lower0 = *std::max_element(block_lower.begin(), block_lower.end());
    std::fill(block_lower.begin(), block_lower.end(), lower0);
    detail::for_chunks(chunks, blocks, 1, [&](unsigned, std::size_t b0, std::size_t b1) {
        std::vector<Piece> stack;
        for (std::size_t blk = b0; blk < b1; ++blk) {
            Measurer m(tree);
            double& lower = block_lower[blk];
            double& left = block_left[blk];
            for (std::size_t i = blk * kBlock; i < std::min(A.size(), (blk + 1) * kBlock); ++i) {
                const T3& t = A[i];
                const double ratio = b_edge > 0 ? longest_edge(t[0], t[1], t[2]) / b_edge : 1;
                const int extra = ratio > 1 ? int(std::ceil(std::log2(ratio))) : 0;
                stack.push_back({{top[i][0], top[i][1], top[i][2]}, 0, std::min(kMaxDepth + extra, kDepthLimit)});
                bool first = true;
                while (!stack.empty()) {
                    const Piece s = stack.back();
                    stack.pop_back();
                    const Corner cen = first ? top[i][3] : m.at(CGAL::centroid(s.k[0].p, s.k[1].p, s.k[2].p), &s.k[0].near);
                    first = false;
                    lower = std::max(lower, cen.d);
                    double rho = 0;
                    for (int j = 0; j < 3; ++j) rho = std::max(rho, std::sqrt(CGAL::to_double(CGAL::squared_distance(s.k[j].p, cen.p))));
                    double upper = cen.d + rho;
                    const T3* cand[4] = {&*s.k[0].near.second, &*s.k[1].near.second, &*s.k[2].near.second, &*cen.near.second};
                    for (const T3* tri : cand)
                        upper = std::min(upper, std::max({dist(s.k[0].p, *tri), dist(s.k[1].p, *tri), dist(s.k[2].p, *tri)}));
                    // A piece across the edge between two candidates: each part by its own.
                    for (int a = 0; a < 4 && upper > kSlack * lower + eps; ++a)
                        for (int b = a + 1; b < 4 && upper > kSlack * lower + eps; ++b)
                            if (cand[a] != cand[b]) upper = std::min(upper, split_bound(s.k[0].p, s.k[1].p, s.k[2].p, *cand[a], *cand[b]));
                    // A piece over a corner of B where several triangles meet: by the fan around
                    // the candidates' corner nearest the piece's centroid.
                    if (upper > kSlack * lower + eps) {
                        const P3* v = nullptr;
                        double best = INFINITY;
                        for (const T3* tri : cand)
                            for (int j = 0; j < 3; ++j)
                                if (const double d2 = CGAL::to_double(CGAL::squared_distance((*tri)[j], cen.p)); d2 < best)
                                    best = d2, v = &(*tri)[j];
                        upper = std::min(upper, fan_bound(s.k[0].p, s.k[1].p, s.k[2].p, *v, fans));
                    }
                    if (upper <= kSlack * lower + eps) continue;
                    if (upper <= floor) {  // too close to matter: counts as it is
                        left = std::max(left, upper);
                        continue;
                    }
                    if (s.depth == s.max_depth) {
                        left = std::max(left, upper);
                        continue;
                    }
                    const Corner m01 = m.at(mid(s.k[0].p, s.k[1].p), &s.k[0].near), m12 = m.at(mid(s.k[1].p, s.k[2].p), &s.k[1].near),
                                 m20 = m.at(mid(s.k[2].p, s.k[0].p), &s.k[2].near);
                    lower = std::max({lower, m01.d, m12.d, m20.d});
                    const int d = s.depth + 1;
                    stack.push_back({{s.k[0], m01, m20}, d, s.max_depth});
                    stack.push_back({{m01, s.k[1], m12}, d, s.max_depth});
                    stack.push_back({{m20, m12, s.k[2]}, d, s.max_depth});
                    stack.push_back({{m01, m12, m20}, d, s.max_depth});
                }
            }
        }
    });
    const double lower = *std::max_element(block_lower.begin(), block_lower.end());
    const double left = *std::max_element(block_left.begin(), block_left.end());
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
    for (std::size_t f = 0; f < nf; ++f) {
        FaceDistance& d = out[f];
        double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
        for (const T3& t : was[f])
            for (int i = 0; i < 3; ++i)
                for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], t[i][k]), hi[k] = std::max(hi[k], t[i][k]);
        const double diag = was[f].empty() ? 0 : std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                                           (hi[2] - lo[2]) * (hi[2] - lo[2]));
        const double eps = 1e-12 * diag;
        d.new_to_old = one_side(is[f], was[f], eps, threads);
        d.old_to_new = one_side(was[f], is[f], eps, threads);
        for (const T3& t : was[f]) d.old_area += std::sqrt(CGAL::to_double(t.squared_area()));
        for (const T3& t : is[f]) d.new_area += std::sqrt(CGAL::to_double(t.squared_area()));
    }
    return out;
}

}  // namespace meshbrep
