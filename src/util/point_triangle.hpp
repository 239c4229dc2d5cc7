// The squared distance from a point to a triangle, shared by the PLC's seed clearance and the
// nearest-tet search of the field transfer. Inline, O(1).
#pragma once

#include "util/vec3.hpp"

namespace meshbrep {

// Squared distance from p to triangle abc (Ericson, Real-Time Collision Detection §5.1.5).
inline double point_triangle_dist2(const Point& p, const Point& a, const Point& b, const Point& c) {
    const Point ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    auto d2_to = [&](const Point& x) { const Point v = sub(p, x); return dot(v, v); };
    if (d1 <= 0 && d2 <= 0) return d2_to(a);
    const Point bp = sub(p, b);
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return d2_to(b);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return d2_to(add(a, mul(ab, d1 / (d1 - d3))));
    const Point cp = sub(p, c);
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return d2_to(c);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return d2_to(add(a, mul(ac, d2 / (d2 - d6))));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return d2_to(add(b, mul(sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)))));
    const double denom = 1.0 / (va + vb + vc);
    const double v = vb * denom, w = vc * denom;
    return d2_to(add(a, add(mul(ab, v), mul(ac, w))));
}

}  // namespace meshbrep
