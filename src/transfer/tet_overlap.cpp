// The exact volume shared by two tets (the supermesh piece of the conservative transfer): tet A as
// four polygons, clipped by each of B's four planes (Sutherland-Hodgman on every face, the cut
// closed by a cap polygon), then the convex piece's volume as cones from its vertex centroid. O(1).
#include <algorithm>
#include <cmath>
#include <vector>

#include "meshbrep/transfer.hpp"
#include "util/vec3.hpp"

namespace meshbrep {
namespace {

using Polygon = std::vector<Point>;

// Keeps the part of every face on the side n.p <= offset and closes the cut with a cap.
void clip(std::vector<Polygon>& faces, const Point& n, double offset) {
    std::vector<Polygon> out;
    Polygon cap;
    for (const Polygon& f : faces) {
        Polygon kept;
        for (std::size_t i = 0; i < f.size(); ++i) {
            const Point& p = f[i];
            const Point& q = f[(i + 1) % f.size()];
            const double dp = dot(n, p) - offset, dq = dot(n, q) - offset;
            if (dp <= 0) kept.push_back(p);
            if ((dp <= 0) != (dq <= 0)) {
                const Point x = add(p, mul(sub(q, p), dp / (dp - dq)));
                kept.push_back(x);
                cap.push_back(x);
            }
        }
        if (kept.size() >= 3) out.push_back(std::move(kept));
    }
    if (cap.size() >= 3) {
        // Convex: the cut points in angular order around their centroid, in the plane.
        Point c{0, 0, 0};
        for (const Point& p : cap) c = add(c, p);
        c = mul(c, 1.0 / double(cap.size()));
        Point u{0, 0, 0};  // an in-plane axis: towards the farthest cut point
        for (const Point& p : cap)
            if (norm(sub(p, c)) > norm(u)) u = sub(p, c);
        const Point v = cross(n, u);
        std::vector<std::pair<double, Point>> by_angle;
        for (const Point& p : cap) by_angle.emplace_back(std::atan2(dot(sub(p, c), v), dot(sub(p, c), u)), p);
        std::sort(by_angle.begin(), by_angle.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        Polygon ordered;
        for (const auto& [angle, p] : by_angle) ordered.push_back(p);
        out.push_back(std::move(ordered));
    }
    faces = std::move(out);
}

}  // namespace

double tet_overlap_volume(const std::array<Point, 4>& a, const std::array<Point, 4>& b) {
    for (int k = 0; k < 3; ++k) {
        double alo = a[0][k], ahi = a[0][k], blo = b[0][k], bhi = b[0][k];
        for (int i = 1; i < 4; ++i)
            alo = std::min(alo, a[i][k]), ahi = std::max(ahi, a[i][k]), blo = std::min(blo, b[i][k]), bhi = std::max(bhi, b[i][k]);
        if (ahi <= blo || bhi <= alo) return 0;
    }
    std::vector<Polygon> faces;
    for (int i = 0; i < 4; ++i) faces.push_back({a[(i + 1) % 4], a[(i + 2) % 4], a[(i + 3) % 4]});
    for (int i = 0; i < 4 && !faces.empty(); ++i) {
        const Point& p = b[(i + 1) % 4];
        Point n = cross(sub(b[(i + 2) % 4], p), sub(b[(i + 3) % 4], p));
        if (dot(n, sub(b[i], p)) > 0) n = mul(n, -1);  // B's inside on the negative side
        if (norm(n) == 0) return 0;                     // B is flat
        clip(faces, n, dot(n, p));
    }
    if (faces.size() < 4) return 0;
    Point c{0, 0, 0};
    std::size_t count = 0;
    for (const Polygon& f : faces)
        for (const Point& p : f) c = add(c, p), ++count;
    c = mul(c, 1.0 / double(count));
    double six_volume = 0;
    for (const Polygon& f : faces)
        for (std::size_t i = 1; i + 1 < f.size(); ++i) six_volume += std::abs(det(sub(f[0], c), sub(f[i], c), sub(f[i + 1], c)));
    return six_volume / 6;
}

}  // namespace meshbrep
