// Distance from a point to a triangle, for the tests that measure how far a remeshed surface is
// from the old one (computed here, independently of the library's own). O(1).
#pragma once

#include <algorithm>
#include <cmath>

#include "meshbrep/mesh.hpp"

namespace meshbrep::test {

// Distance from P to triangle ABC (Ericson, Real-Time Collision Detection 5.1.5).
inline double point_triangle(const meshbrep::Point& p, const meshbrep::Point& a, const meshbrep::Point& b,
                             const meshbrep::Point& c) {
    using meshbrep::Point;
    auto sub = [](const Point& x, const Point& y) { return Point{x[0] - y[0], x[1] - y[1], x[2] - y[2]}; };
    auto dot = [](const Point& x, const Point& y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
    auto norm = [&](const Point& x) { return std::sqrt(dot(x, x)); };
    Point ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
    double d1 = dot(ab, ap), d2 = dot(ac, ap);
    auto at = [&](double u, double v) {  // a + u ab + v ac
        Point q{a[0] + u * ab[0] + v * ac[0], a[1] + u * ab[1] + v * ac[1], a[2] + u * ab[2] + v * ac[2]};
        return norm(sub(p, q));
    };
    if (d1 <= 0 && d2 <= 0) return norm(ap);
    Point bp = sub(p, b);
    double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return norm(bp);
    double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return at(d1 / (d1 - d3), 0);
    Point cp = sub(p, c);
    double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return norm(cp);
    double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return at(0, d2 / (d2 - d6));
    double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return at(1 - w, w);
    }
    double denom = 1 / (va + vb + vc);
    return at(vb * denom, vc * denom);
}

}  // namespace meshbrep::test
