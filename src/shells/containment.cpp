// Ray-parity containment of shells (paper §7.2.2): all rays of one round share a direction d, the
// candidate triangles are binned on a 2D grid in the plane normal to d, and every crossing is decided
// by exact orientation predicates (CGAL). O(T) per round, O(triangles in the ray's cell) per ray.
#include "meshbrep/containment.hpp"
#include "util/vec3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace meshbrep {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

K::Point_3 point(const Point& p) { return {p[0], p[1], p[2]}; }

std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// A pseudo-random unit direction, deterministic in (shell, attempt).
std::array<double, 3> direction(std::uint64_t seed) {
    std::uint64_t state = seed * 0x2545f4914f6cdd1dull + 1;
    for (;;) {
        std::array<double, 3> d;
        for (double& x : d) x = double(splitmix(state) >> 11) * 0x1.0p-52 - 1.0;
        double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (n > 0.1 && n <= 1.0) return {d[0] / n, d[1] / n, d[2] / n};
    }
}

enum class Hit { none, crossing, touch };

// Segment p -> q (q outside the bounding box of every triangle) against triangle abc, exactly.
Hit classify(const K::Point_3& p, const K::Point_3& q, const K::Point_3& a, const K::Point_3& b,
             const K::Point_3& c) {
    auto op = CGAL::orientation(a, b, c, p);
    auto oq = CGAL::orientation(a, b, c, q);
    // An end in the triangle's plane (say a coplanar neighbour of the origin's MF): a touch only if
    // the segment meets the triangle.
    if (op == CGAL::ZERO || oq == CGAL::ZERO)
        return CGAL::do_intersect(K::Segment_3(p, q), K::Triangle_3(a, b, c)) ? Hit::touch : Hit::none;
    if (op == oq) return Hit::none;  // both ends on one side
    auto s1 = CGAL::orientation(p, q, a, b);
    auto s2 = CGAL::orientation(p, q, b, c);
    auto s3 = CGAL::orientation(p, q, c, a);
    if (s1 != CGAL::ZERO && s1 == s2 && s2 == s3) return Hit::crossing;
    bool pos = s1 == CGAL::POSITIVE || s2 == CGAL::POSITIVE || s3 == CGAL::POSITIVE;
    bool neg = s1 == CGAL::NEGATIVE || s2 == CGAL::NEGATIVE || s3 == CGAL::NEGATIVE;
    if (pos && neg) return Hit::none;
    return Hit::touch;  // through an edge or a vertex
}

}  // namespace

ContainmentResult shell_containment(const SurfaceMesh& mesh, const CsrList<ShellId, MeshFaceId>& candidates,
                                    const CsrList<ShellId, RayOrigin>& origins) {
    ContainmentResult out;
    const std::size_t nshells = std::max(candidates.size(), origins.size());
    // A segment length that leaves the bounding box of every point from anywhere inside it.
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const Point& p : mesh.points)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                  (hi[2] - lo[2]) * (hi[2] - lo[2]));
    const double length = 4.0 * diag + 1.0;
    const double margin = 1e-9 * (diag + 1.0);  // binning slack, far above projection round-off

    struct Pending {
        std::uint32_t shell;
        std::uint32_t next_origin;  // index in the shell's origins of the next one to try
    };
    struct Ray {
        std::uint32_t pending;  // index in `pending`
        MeshFaceId face;        // the origin's MF, ignored by its own ray
        K::Point_3 p, q;
        double u, v;            // p projected on the plane normal to the round's direction
        bool touch = false;
        std::vector<std::uint32_t> crossed;  // candidate shell of every crossing
    };
    std::vector<Pending> pending;
    for (std::uint32_t s = 0; s < nshells; ++s)
        if (s < origins.size() && origins.row_size(ShellId(s)) > 0) pending.push_back({s, 0});
    std::vector<std::vector<ShellId>> found(nshells);
    std::vector<Ray> rays;
    std::vector<std::uint32_t> cell_offset, cell_items;
    constexpr int kMaxRounds = 64;
    for (int round = 0; round < kMaxRounds && !pending.empty(); ++round) {
        // The round's direction d and a basis (e1, e2) of the plane normal to it.
        const auto d = direction(0x5eedull + std::uint64_t(round));
        const std::array<double, 3> t0 = std::abs(d[0]) < 0.6 ? std::array<double, 3>{1, 0, 0} : std::array<double, 3>{0, 1, 0};
        Point e1 = cross(d, t0);
        const double n1 = std::sqrt(dot(e1, e1));
        for (double& x : e1) x /= n1;
        const Point e2 = cross(d, e1);

        // One ray per pending shell: along +d or -d, to the region side of an origin MF that the
        // direction does not graze (none: the shell waits for the next round's direction).
        rays.clear();
        std::vector<Pending> again;
        for (std::uint32_t qi = 0; qi < pending.size(); ++qi) {
            const Pending& q = pending[qi];
            const auto row = origins[ShellId(q.shell)];
            for (std::size_t tries = 0; tries < row.size(); ++tries) {
                const RayOrigin o = row[(q.next_origin + tries) % row.size()];
                const auto& t = mesh.triangles[o.face];
                const Point& a = mesh.points[t[0]];
                const Point& b = mesh.points[t[1]];
                const Point& c = mesh.points[t[2]];
                double u[3], v[3], n[3];
                for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], v[k] = c[k] - a[k];
                n[0] = u[1] * v[2] - u[2] * v[1];
                n[1] = u[2] * v[0] - u[0] * v[2];
                n[2] = u[0] * v[1] - u[1] * v[0];
                const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                if (!(nn > 0)) continue;
                const double dn = (d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / nn;
                if (std::abs(dn) < 0.05) continue;
                const double sign = (dn > 0) == o.front ? 1.0 : -1.0;
                const Point p{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
                Ray r;
                r.pending = qi;
                r.face = o.face;
                r.p = point(p);
                r.q = K::Point_3(p[0] + sign * length * d[0], p[1] + sign * length * d[1], p[2] + sign * length * d[2]);
                r.u = dot(e1, p);
                r.v = dot(e2, p);
                rays.push_back(std::move(r));
                break;
            }
            if (rays.empty() || rays.back().pending != qi) again.push_back(q);
        }
        out.rays += rays.size();

        // The rays binned on a grid in the plane normal to d (few rays: few cells); then every
        // candidate triangle, projected, meets the rays of the cells its box overlaps.
        if (!rays.empty()) {
            double ulo = INFINITY, uhi = -INFINITY, vlo = INFINITY, vhi = -INFINITY;
            for (const Ray& r : rays) ulo = std::min(ulo, r.u), uhi = std::max(uhi, r.u), vlo = std::min(vlo, r.v), vhi = std::max(vhi, r.v);
            const std::size_t g = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::sqrt(double(rays.size())))));
            const double cu = (uhi - ulo) / double(g) + margin, cv = (vhi - vlo) / double(g) + margin;
            auto cell_u = [&](double x) { return static_cast<std::size_t>(std::clamp((x - ulo) / cu, 0.0, double(g - 1))); };
            auto cell_v = [&](double x) { return static_cast<std::size_t>(std::clamp((x - vlo) / cv, 0.0, double(g - 1))); };
            cell_offset.assign(g * g + 1, 0);
            for (const Ray& r : rays) ++cell_offset[cell_u(r.u) * g + cell_v(r.v) + 1];
            for (std::size_t c = 0; c < g * g; ++c) cell_offset[c + 1] += cell_offset[c];
            cell_items.resize(rays.size());
            {
                std::vector<std::uint32_t> fill(cell_offset.begin(), cell_offset.end() - 1);
                for (std::uint32_t i = 0; i < rays.size(); ++i) cell_items[fill[cell_u(rays[i].u) * g + cell_v(rays[i].v)]++] = i;
            }
            for (std::uint32_t s = 0; s < candidates.size(); ++s) {
                for (MeshFaceId f : candidates[ShellId(s)]) {
                    const auto& t = mesh.triangles[f];
                    const Point& a = mesh.points[t[0]];
                    const Point& b = mesh.points[t[1]];
                    const Point& c = mesh.points[t[2]];
                    const double ua = dot(e1, a), ub = dot(e1, b), uc = dot(e1, c);
                    const double umin = std::min({ua, ub, uc}) - margin, umax = std::max({ua, ub, uc}) + margin;
                    if (umax < ulo || umin > uhi) continue;
                    const double va = dot(e2, a), vb = dot(e2, b), vc = dot(e2, c);
                    const double vmin = std::min({va, vb, vc}) - margin, vmax = std::max({va, vb, vc}) + margin;
                    if (vmax < vlo || vmin > vhi) continue;
                    const std::size_t u0 = cell_u(umin), u1 = cell_u(umax), v0 = cell_v(vmin), v1 = cell_v(vmax);
                    for (std::size_t x = u0; x <= u1; ++x)
                        for (std::size_t y = v0; y <= v1; ++y)
                            for (std::uint32_t k = cell_offset[x * g + y]; k < cell_offset[x * g + y + 1]; ++k) {
                                Ray& r = rays[cell_items[k]];
                                if (r.touch || r.face == f || r.u < umin || r.u > umax || r.v < vmin || r.v > vmax) continue;
                                if (pending[r.pending].shell == s) continue;
                                const Hit h = classify(r.p, r.q, point(a), point(b), point(c));
                                if (h == Hit::touch) r.touch = true;
                                else if (h == Hit::crossing) r.crossed.push_back(s);
                            }
                }
            }
        }
        for (Ray& r : rays) {
            Pending q = pending[r.pending];
            if (r.touch) {
                ++out.recasts;
                ++q.next_origin;
                again.push_back(q);
                continue;
            }
            std::sort(r.crossed.begin(), r.crossed.end());
            for (std::size_t i = 0; i < r.crossed.size();) {
                std::size_t j = i;
                while (j < r.crossed.size() && r.crossed[j] == r.crossed[i]) ++j;
                if ((j - i) % 2 == 1) found[q.shell].push_back(ShellId(r.crossed[i]));
                i = j;
            }
        }
        pending.swap(again);
    }
    out.undecided = pending.size();
    for (std::size_t s = 0; s < nshells; ++s) {
        for (ShellId x : found[s]) out.containers.push_item(x);
        out.containers.close_row();
    }
    return out;
}

}  // namespace meshbrep
