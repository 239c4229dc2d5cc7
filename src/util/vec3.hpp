// Vector arithmetic on Point (std::array<double, 3>), the one set every stage and test uses.
// Inline, O(1).
#pragma once

#include <cmath>

#include "meshbrep/mesh.hpp"

namespace meshbrep {

inline Point add(const Point& a, const Point& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Point sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Point mul(const Point& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Point cross(const Point& a, const Point& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Point& a) { return std::sqrt(dot(a, a)); }
// a . (b x c): six times the signed volume of the tet (0, a, b, c).
inline double det(const Point& a, const Point& b, const Point& c) { return dot(a, cross(b, c)); }

}  // namespace meshbrep
