// The quality figures of one tet that remesh reports and its improvement respects. Inline, O(1).
#pragma once

#include <algorithm>
#include <cmath>

#include "meshbrep/mesh.hpp"
#include "util/vec3.hpp"

namespace meshbrep::detail {

// Signed volume (x 6), radius-edge ratio (circumradius / shortest edge) and the extreme dihedral
// angles of a tet, the latter as sign(cos) cos^2 (monotone in the cosine: no square root per tet),
// and its longest edge squared (for the rounding bound of its volume).
struct TetQuality {
    double det, radius_edge, min_scos, max_scos, max_e2;
};

inline TetQuality tet_quality(const Point& a, const Point& b, const Point& c, const Point& d) {
    const Point ab = sub(b, a), ac = sub(c, a), ad = sub(d, a);
    const Point x1 = cross(ac, ad), x2 = cross(ad, ab), x3 = cross(ab, ac);
    const double det = dot(ab, x1);
    // Circumcentre offset from a: (|ab|^2 (ac x ad) + |ac|^2 (ad x ab) + |ad|^2 (ab x ac)) / (2 det)
    const double l1 = dot(ab, ab), l2 = dot(ac, ac), l3 = dot(ad, ad);
    Point o{};
    for (int k = 0; k < 3; ++k) o[k] = l1 * x1[k] + l2 * x2[k] + l3 * x3[k];
    const Point bc = sub(c, b), bd = sub(d, b), cd = sub(d, c);
    const double m1 = dot(bc, bc), m2 = dot(bd, bd), m3 = dot(cd, cd);
    const double e2 = std::min({l1, l2, l3, m1, m2, m3});
    // Face normals opposite a, b, c, d, all outward (or all inward): bc x bd, -x1, -x2, -x3. The
    // dihedral angle at an edge is pi minus the angle between the normals of its two faces.
    const Point n0 = cross(bc, bd);
    const Point* n[4] = {&n0, &x1, &x2, &x3};
    const double sign[4] = {1, -1, -1, -1};
    double inv[4];
    for (int i = 0; i < 4; ++i) inv[i] = 1.0 / dot(*n[i], *n[i]);
    double smin = 1, smax = -1;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
            const double dp = -sign[i] * sign[j] * dot(*n[i], *n[j]);
            const double sc = dp * std::abs(dp) * inv[i] * inv[j];
            smin = std::min(smin, sc);
            smax = std::max(smax, sc);
        }
    return {det, std::sqrt(dot(o, o) / (4 * det * det * e2)), smin, smax, std::max({l1, l2, l3, m1, m2, m3})};
}

}  // namespace meshbrep::detail
