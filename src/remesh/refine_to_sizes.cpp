// Refinement of a remeshed TF to the sizes at its points (refine_to_sizes.hpp).
//
// Why not CGAL: isotropic_remeshing in CGAL 5.5 takes one target length per call. So the TF is
// remeshed at its largest size and refined here where its points want less, the way a
// sizing-field remesher splits (Botsch & Kobbelt 2004, with a local target): an edge longer than
// 4/3 of the size at its midpoint is bisected, its two triangles split to their opposite corners,
// and the new point moved to the nearest point of the old TF (kept at the midpoint when that would
// turn one of the four triangles over, as on a fold of the old surface). Bisection from the
// longest edge keeps the triangles' angles within a factor of two of the coarse pass's (Rivara),
// and the flips that follow each pass restore the locally Delaunay shape: an edge whose two
// opposite angles sum to more than pi is flipped unless that would fold the pair or sharpen the
// crease between them. The size at a point is the old TF's point sizes interpolated over the old
// triangle nearest to it.
#include "remesh/refine_to_sizes.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace meshbrep {
namespace {

using namespace patch;

// Plain doubles for the tree: the nearest point is measured, not decided.
using SK = CGAL::Simple_cartesian<double>;
using ST = SK::Triangle_3;
using SP = SK::Point_3;
using Primitive = CGAL::AABB_triangle_primitive<SK, std::vector<ST>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<SK, Primitive>>;

constexpr double kLong = 4.0 / 3.0;  // an edge longer than this times its size is split
constexpr int kMaxPasses = 16;       // each halves the longest edge; 2^16 is far past any ratio of sizes
constexpr int kFlipRounds = 4;
constexpr double kCrease = 0.995;  // cos 5.7 deg: a flip may crease a flatter pair up to this

// The nearest point of the old TF and the size there.
class Sizer {
public:
    explicit Sizer(const SizedPatch& old) : old_(old) {
        triangles_.reserve(old.triangles.size());
        for (const auto& t : old.triangles) triangles_.emplace_back(sp(t[0]), sp(t[1]), sp(t[2]));
        tree_.insert(triangles_.begin(), triangles_.end());
        tree_.accelerate_distance_queries();
    }

    std::pair<P3, double> at(const P3& p) const {
        const auto [q, it] = tree_.closest_point_and_primitive(SP(p.x(), p.y(), p.z()));
        const std::size_t i = static_cast<std::size_t>(it - triangles_.begin());
        const ST& t = triangles_[i];
        const SK::Vector_3 n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
        const double nn = n * n;
        double h = old_.sizes[i][0];
        if (nn > 0) {  // barycentric coordinates of q (on the triangle), clamped against rounding
            double w[3], sum = 0;
            for (int k = 0; k < 3; ++k) {
                w[k] = std::max(0.0, (CGAL::cross_product(t[(k + 2) % 3] - t[(k + 1) % 3], q - t[(k + 1) % 3]) * n) / nn);
                sum += w[k];
            }
            if (sum > 0) h = (w[0] * old_.sizes[i][0] + w[1] * old_.sizes[i][1] + w[2] * old_.sizes[i][2]) / sum;
        } else {
            h = std::min({old_.sizes[i][0], old_.sizes[i][1], old_.sizes[i][2]});
        }
        return {P3(q.x(), q.y(), q.z()), h};
    }

private:
    static SP sp(const Point& p) { return SP(p[0], p[1], p[2]); }

    const SizedPatch& old_;
    std::vector<ST> triangles_;
    Tree tree_;
};

V3 normal(const P3& a, const P3& b, const P3& c) { return CGAL::cross_product(b - a, c - a); }

double angle_at(const P3& c, const P3& a, const P3& b) {
    const V3 u = a - c, v = b - c;
    return std::atan2(std::sqrt(CGAL::cross_product(u, v).squared_length()), u * v);
}

// The smallest angle of the triangles (P, Q, R) and (R, Q, S), which share the edge QR.
double smallest_angle(const P3& p, const P3& q, const P3& r, const P3& s) {
    return std::min({angle_at(p, q, r), angle_at(q, r, p), angle_at(r, p, q), angle_at(s, r, q), angle_at(r, q, s), angle_at(q, s, r)});
}

double cosine(const V3& u, const V3& v) {
    const double l = std::sqrt(u.squared_length() * v.squared_length());
    return l > 0 ? (u * v) / l : -1;
}

// Does a triangle around V point against its normal REF[i] (V at WAS)?
bool turned_over(const Mesh& mesh, VD v, const std::vector<V3>& ref) {
    std::size_t i = 0;
    for (HD h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
        if (mesh.is_border(h)) continue;
        const V3 n = normal(mesh.point(mesh.source(h)), mesh.point(v), mesh.point(mesh.target(mesh.next(h))));
        if (n * ref[i++] <= 0) return true;
    }
    return false;
}

// Bisects edge E at its midpoint, projected onto the old TF unless that turns a triangle over;
// returns the new point.
VD bisect(Mesh& mesh, ED e, const Sizer& sizer) {
    HD h = mesh.halfedge(e);
    const P3 mid = CGAL::midpoint(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
    const HD hnew = CGAL::Euler::split_edge(h, mesh);  // source(h) -> m; h is now m -> target
    const VD m = mesh.target(hnew);
    mesh.point(m) = mid;
    if (!mesh.is_border(hnew)) CGAL::Euler::split_face(hnew, mesh.next(h), mesh);
    const HD oh = mesh.opposite(h);
    if (!mesh.is_border(oh)) CGAL::Euler::split_face(oh, mesh.next(mesh.opposite(hnew)), mesh);
    std::vector<V3> flat;  // the four triangles' normals with m at the midpoint (none turned over)
    for (HD g : CGAL::halfedges_around_target(mesh.halfedge(m), mesh))
        if (!mesh.is_border(g)) flat.push_back(normal(mesh.point(mesh.source(g)), mid, mesh.point(mesh.target(mesh.next(g)))));
    mesh.point(m) = sizer.at(mid).first;
    if (turned_over(mesh, m, flat)) mesh.point(m) = mid;
    return m;
}

// One round of flips toward locally Delaunay pairs among the edges at the points FRESH marks;
// returns how many.
std::size_t flip_round(Mesh& mesh, const EdgeFlags& constrained, const std::vector<char>& fresh, const Sizer& sizer) {
    std::size_t flips = 0;
    for (ED e : mesh.edges()) {
        if (constrained[e] || mesh.is_border(e)) continue;
        const HD h = mesh.halfedge(e), o = mesh.opposite(h);
        const VD a = mesh.source(h), b = mesh.target(h), c = mesh.target(mesh.next(h)), d = mesh.target(mesh.next(o));
        auto is_fresh = [&](VD v) { return v.idx() < fresh.size() && fresh[v.idx()]; };
        if (c == d || !(is_fresh(a) || is_fresh(b) || is_fresh(c) || is_fresh(d))) continue;
        const P3 &pa = mesh.point(a), &pb = mesh.point(b), &pc = mesh.point(c), &pd = mesh.point(d);
        if (angle_at(pc, pa, pb) + angle_at(pd, pb, pa) <= M_PI + 1e-9) continue;
        if (mesh.degree(a) <= 3 || mesh.degree(b) <= 3 || CGAL::halfedge(c, d, mesh).second) continue;
        // Triangles (a, b, c) and (b, a, d) become (a, d, c) and (d, b, c): only when that raises
        // the pair's smallest angle (so no edge flips back and forth), turns neither over, creases
        // the pair no more (or under kCrease where it was flatter) and leaves the new edge's
        // middle no further from the old TF than the old edge's (on a curved TF the other
        // diagonal can cut deeper).
        if (smallest_angle(pa, pd, pc, pb) <= smallest_angle(pc, pa, pb, pd) + 1e-6) continue;
        const V3 o1 = normal(pa, pb, pc), o2 = normal(pb, pa, pd), n1 = normal(pa, pd, pc), n2 = normal(pd, pb, pc);
        const V3 sum = o1 + o2;
        if (n1 * sum <= 0 || n2 * sum <= 0) continue;
        if (cosine(n1, n2) < std::min(cosine(o1, o2), kCrease)) continue;
        const P3 mab = CGAL::midpoint(pa, pb), mcd = CGAL::midpoint(pc, pd);
        if (CGAL::squared_distance(mcd, sizer.at(mcd).first) > CGAL::squared_distance(mab, sizer.at(mab).first) * (1 + 1e-9) + 1e-30)
            continue;
        CGAL::Euler::flip_edge(h, mesh);
        ++flips;
    }
    return flips;
}

}  // namespace

std::size_t refine_to_sizes(Mesh& mesh, const EdgeFlags& constrained, const SizedPatch& old) {
    if (old.triangles.empty()) return 0;
    const Sizer sizer(old);
    std::size_t split = 0;
    for (int pass = 0; pass < kMaxPasses; ++pass) {
        std::vector<std::pair<double, ED>> todo;  // (length over size, edge)
        for (ED e : mesh.edges()) {
            if (constrained[e] || mesh.is_border(e)) continue;
            const P3 &p = mesh.point(mesh.vertex(e, 0)), &q = mesh.point(mesh.vertex(e, 1));
            const double length = std::sqrt(CGAL::squared_distance(p, q));
            const double h = sizer.at(CGAL::midpoint(p, q)).second;
            if (length > kLong * h) todo.push_back({length / h, e});
        }
        if (todo.empty()) break;
        std::sort(todo.begin(), todo.end(), [](const auto& x, const auto& y) { return x.first > y.first || (x.first == y.first && x.second < y.second); });
        std::vector<char> fresh(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
        for (const auto& [ratio, e] : todo) {
            const VD m = bisect(mesh, e, sizer);
            if (m.idx() >= fresh.size()) fresh.resize(m.idx() + 1, 0);
            fresh[m.idx()] = 1;
        }
        split += todo.size();
        for (int r = 0; r < kFlipRounds && flip_round(mesh, constrained, fresh, sizer) > 0; ++r) {
        }
    }
    return split;
}

}  // namespace meshbrep
