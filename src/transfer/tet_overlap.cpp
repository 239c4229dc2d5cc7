// The exact volume shared by two tets (the supermesh piece of the conservative transfer): tet A as
// four polygons, clipped by each of B's four planes (Sutherland-Hodgman on every face, the cut
// closed by a cap polygon), then the convex piece's volume as cones from its vertex centroid. O(1).
// Most pairs a box query gives are apart or nested, so a face plane of either tet with the other
// wholly outside (0) or both tets wholly inside the other's planes (its volume) is decided first.
#include <algorithm>
#include <cmath>

#include "meshbrep/transfer.hpp"
#include "util/vec3.hpp"

namespace meshbrep {
namespace {

// A convex piece of A as its face polygons, in fixed storage: 4 faces and at most one cap per
// clipping plane; a face of a tet clipped by 4 planes has at most 7 corners, a cap at most 8
// (room for more: a corner on a plane can repeat).
struct Polygon {
    std::array<Point, 24> p;
    int n = 0;
    void push(const Point& x) {
        if (n < int(p.size())) p[n++] = x;
    }
};
struct Piece {
    std::array<Polygon, 8> face;
    int n = 0;
};

// The signed distance (times |n|) of X from the plane n.x = offset, 0 within TOL of it: a corner
// within rounding of a plane is on it, so that a face lying in the plane is not cut again.
double distance(const Point& n, double offset, double tol, const Point& x) {
    const double d = dot(n, x) - offset;
    return std::abs(d) <= tol ? 0.0 : d;
}

// OUT = the part of PIECE on the side n.p <= offset, the cut closed with a cap.
void clip(const Piece& piece, const Point& n, double offset, double tol, Piece& out) {
    bool cut = false;  // some corner strictly outside: else the piece stays as it is, without a cap
    for (int f = 0; f < piece.n && !cut; ++f)
        for (int i = 0; i < piece.face[f].n; ++i) cut = cut || distance(n, offset, tol, piece.face[f].p[i]) > 0;
    if (!cut) {
        out = piece;
        return;
    }
    out.n = 0;
    Polygon cap;
    for (int f = 0; f < piece.n && out.n < int(out.face.size()); ++f) {
        const Polygon& poly = piece.face[f];
        Polygon& kept = out.face[out.n];
        kept.n = 0;
        for (int i = 0; i < poly.n; ++i) {
            const Point& p = poly.p[i];
            const Point& q = poly.p[(i + 1) % poly.n];
            const double dp = distance(n, offset, tol, p), dq = distance(n, offset, tol, q);
            auto to_cap = [&](const Point& x) {
                if (std::find(cap.p.begin(), cap.p.begin() + cap.n, x) == cap.p.begin() + cap.n) cap.push(x);
            };
            if (dp <= 0) kept.push(p);
            if (dp == 0) to_cap(p);  // a corner on the plane is a corner of the cap
            if ((dp <= 0) != (dq <= 0)) {
                // From the lexicographically smaller end, so that the two faces of the edge give
                // the same bits and the cap gets each cut point once.
                const bool forward = p < q;
                const Point& from = forward ? p : q;
                const Point& to = forward ? q : p;
                const double df = forward ? dp : dq, dt = forward ? dq : dp;
                const Point x = df == 0 ? from : dt == 0 ? to : add(from, mul(sub(to, from), df / (df - dt)));
                kept.push(x);
                to_cap(x);
            }
        }
        if (kept.n >= 3) ++out.n;
    }
    if (cap.n >= 3 && out.n < int(out.face.size())) {
        // Convex: the cut points in angular order around their centroid, in the plane.
        Point c{0, 0, 0};
        for (int i = 0; i < cap.n; ++i) c = add(c, cap.p[i]);
        c = mul(c, 1.0 / cap.n);
        Point u{0, 0, 0};  // an in-plane axis: towards the farthest cut point
        for (int i = 0; i < cap.n; ++i)
            if (norm(sub(cap.p[i], c)) > norm(u)) u = sub(cap.p[i], c);
        const Point v = cross(n, u);
        std::array<double, 24> angle;
        for (int i = 0; i < cap.n; ++i) angle[i] = std::atan2(dot(sub(cap.p[i], c), v), dot(sub(cap.p[i], c), u));
        for (int i = 1; i < cap.n; ++i)  // insertion sort: a handful of points
            for (int j = i; j > 0 && angle[j] < angle[j - 1]; --j) std::swap(angle[j], angle[j - 1]), std::swap(cap.p[j], cap.p[j - 1]);
        out.face[out.n++] = cap;
    }
}

struct Planes {
    std::array<Point, 4> normal;  // outward
    std::array<double, 4> offset;
};

Planes planes_of(const std::array<Point, 4>& t) {
    Planes out;
    for (int i = 0; i < 4; ++i) {
        const Point& p = t[(i + 1) % 4];
        Point n = cross(sub(t[(i + 2) % 4], p), sub(t[(i + 3) % 4], p));
        if (dot(n, sub(t[i], p)) > 0) n = mul(n, -1);
        out.normal[i] = n;
        out.offset[i] = dot(n, p);
    }
    return out;
}

enum class Side { apart, inside, cut };

// Within this share of |n| x the points' scale a corner is on a plane (rounding of n.x - offset).
constexpr double kTolerance = 1e-12;

// Where tet X lies against the planes of tet T: wholly outside one of them, inside all, or cut.
Side side(const Planes& t, const std::array<Point, 4>& x, double scale) {
    bool inside = true;
    for (int i = 0; i < 4; ++i) {
        int out = 0;
        for (const Point& p : x) out += distance(t.normal[i], t.offset[i], kTolerance * norm(t.normal[i]) * scale, p) > 0;
        if (out == 4) return Side::apart;
        inside = inside && out == 0;
    }
    return inside ? Side::inside : Side::cut;
}

double volume(const std::array<Point, 4>& x) { return std::abs(det(sub(x[1], x[0]), sub(x[2], x[0]), sub(x[3], x[0]))) / 6; }

}  // namespace

double tet_overlap_volume(const std::array<Point, 4>& a, const std::array<Point, 4>& b) {
    for (int k = 0; k < 3; ++k) {
        double alo = a[0][k], ahi = a[0][k], blo = b[0][k], bhi = b[0][k];
        for (int i = 1; i < 4; ++i)
            alo = std::min(alo, a[i][k]), ahi = std::max(ahi, a[i][k]), blo = std::min(blo, b[i][k]), bhi = std::max(bhi, b[i][k]);
        if (ahi <= blo || bhi <= alo) return 0;
    }
    if (volume(a) == 0 || volume(b) == 0) return 0;  // a flat tet: no volume, and no inside to clip by
    double scale = 0;  // the largest coordinate: what n.x - offset is rounded against
    for (const auto* t : {&a, &b})
        for (const Point& p : *t)
            for (double c : p) scale = std::max(scale, std::abs(c));
    const Planes pa = planes_of(a), pb = planes_of(b);
    const Side a_in_b = side(pb, a, scale);
    if (a_in_b == Side::apart) return 0;
    if (a_in_b == Side::inside) return volume(a);
    const Side b_in_a = side(pa, b, scale);
    if (b_in_a == Side::apart) return 0;
    if (b_in_a == Side::inside) return volume(b);
    std::array<Piece, 2> buffer;  // clipped from one into the other
    for (int i = 0; i < 4; ++i) {
        Polygon& f = buffer[0].face[buffer[0].n++];
        for (int k = 1; k < 4; ++k) f.push(a[(i + k) % 4]);
    }
    int now = 0;
    for (int i = 0; i < 4; ++i, now = 1 - now) {
        if (buffer[now].n == 0) return 0;
        // B's inside: n.p <= offset
        clip(buffer[now], pb.normal[i], pb.offset[i], kTolerance * norm(pb.normal[i]) * scale, buffer[1 - now]);
    }
    const Piece& piece = buffer[now];
    if (piece.n < 4) return 0;
    Point c{0, 0, 0};
    int count = 0;
    for (int f = 0; f < piece.n; ++f)
        for (int i = 0; i < piece.face[f].n; ++i) c = add(c, piece.face[f].p[i]), ++count;
    c = mul(c, 1.0 / count);
    double six_volume = 0;
    for (int f = 0; f < piece.n; ++f) {
        const Polygon& poly = piece.face[f];
        for (int i = 1; i + 1 < poly.n; ++i) six_volume += std::abs(det(sub(poly.p[0], c), sub(poly.p[i], c), sub(poly.p[i + 1], c)));
    }
    return six_volume / 6;
}

}  // namespace meshbrep
