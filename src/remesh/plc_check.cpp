// Checks on the PLC before TetGen sees it (DESIGN.md): finite coordinates, non-degenerate extent,
// no zero-area or duplicate facets, closed and consistently oriented shells for every meshed region,
// seeds found, no self-intersections (CGAL box intersection + exact predicates). O(#MF log #MF).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <new>
#include <sstream>
#include <type_traits>

#include "meshbrep/plc.hpp"
#include "util/huge_pages.hpp"
#include "remesh/self_intersections.hpp"
#include "util/vec3.hpp"

namespace meshbrep {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;

template <class T>
std::string join_ids(const std::vector<T>& ids, std::size_t max = 6) {
    std::ostringstream s;
    for (std::size_t i = 0; i < ids.size() && i < max; ++i) s << (i ? ", " : "") << ids[i];
    if (ids.size() > max) s << ", ... (" << ids.size() << " in all)";
    return s.str();
}

std::string region_name(const Brep& brep, RegionId r) {
    std::ostringstream s;
    s << "region " << r.value;
    if (r.value < brep.region_tag.size() && brep.region_tag[r] != kNoTag) s << " (tag " << brep.region_tag[r] << ")";
    return s.str();
}

// Floating-point filter before the exact tests: true when a plane certainly separates triangles
// FA and FB except for the corners they share: the plane of either triangle, or a plane through
// an edge of either, perpendicular to it (so that flat, coplanar neighbourhoods, where every pair
// of nearby facets is coplanar, are decided here too). A shared corner must lie on the plane;
// the other corners of the far triangle must lie clearly on the far side, by a margin far above
// the rounding error of the products. False means "not sure": the exact tests decide.
bool separated(const Plc& plc, const std::array<MeshVertexId, 3>& fa, const std::array<MeshVertexId, 3>& fb) {
    using V = Point;
    // x > 1e-12 |w| |d| without square roots (x = w . d); squares that overflow or underflow make
    // it false, which only sends the pair to the exact tests.
    auto clearly_positive = [](double x, double w2, double d2) { return x > 0 && x * x > 1e-24 * w2 * d2; };
    // Is every corner of `far` not in `near` strictly on the side of the plane (origin o, normal w)
    // opposite to `sign`, with every corner of `far` that is in `near` on one of `on` (the plane's
    // own corners of `near`)?
    auto beyond = [&](const std::array<MeshVertexId, 3>& near, const std::array<MeshVertexId, 3>& far, const Point& o,
                      const V& w, double sign, MeshVertexId on0, MeshVertexId on1) {
        const double w2 = dot(w, w);
        for (MeshVertexId v : far) {
            if (v == near[0] || v == near[1] || v == near[2]) {
                if (v != on0 && v != on1) return false;
                continue;
            }
            const V d = sub(plc.points[v], o);
            if (!clearly_positive(dot(w, d) * sign, w2, dot(d, d))) return false;
        }
        return true;
    };
    for (int side = 0; side < 2; ++side) {
        const auto& a = side == 0 ? fa : fb;
        const auto& b = side == 0 ? fb : fa;
        const Point& a0 = plc.points[a[0]];
        const V n = cross(sub(plc.points[a[1]], a0), sub(plc.points[a[2]], a0));
        // The plane of a: b's other corners all on one side (either).
        {
            // (A corner shared with a lies on a's plane whichever it is.)
            bool pos = true, neg = true;
            const double n2 = dot(n, n);
            for (MeshVertexId v : b) {
                if (v == a[0] || v == a[1] || v == a[2]) continue;
                const V d = sub(plc.points[v], a0);
                const double x = dot(n, d), d2 = dot(d, d);
                pos = pos && clearly_positive(x, n2, d2);
                neg = neg && clearly_positive(-x, n2, d2);
            }
            if (pos || neg) return true;
        }
        // Planes through an edge of a, perpendicular to a; a's third corner on the negative side.
        for (int k = 0; k < 3; ++k) {
            const Point& p = plc.points[a[k]];
            const V e = sub(plc.points[a[(k + 1) % 3]], p);
            const V w = cross(e, n);  // w . (third - p) = (e x n) . (c - p) = -|n|^2 < 0
            if (beyond(a, b, p, w, 1.0, a[k], a[(k + 1) % 3])) return true;
        }
    }
    return false;
}

// Pairs of facets (indices into plc.facets) whose triangles intersect other than in the vertices
// and edges they share. Same treatment of shared features as CGAL's PMP self_intersections.
}  // namespace

namespace detail {

std::vector<std::pair<std::uint32_t, std::uint32_t>> self_intersections(const Plc& plc, std::size_t max_pairs, bool filter) {
    using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;
    // The boxes and the copy box_self_intersection_d would make, on fresh pages: this runs beside
    // TetGen's forked child, where recycled heap pages would be copied on their first write.
    const std::size_t n = plc.facets.size();
    static_assert(std::is_trivially_copyable_v<Box> && std::is_trivially_destructible_v<Box>);
    io::MappedArray<std::byte> box_bytes(2 * n * sizeof(Box));
    Box* boxes = reinterpret_cast<Box*>(box_bytes.data());
    for (std::size_t i = 0; i < n; ++i) {
        const auto& f = plc.facets[i];
        const Point &a = plc.points[f[0]], &b = plc.points[f[1]], &c = plc.points[f[2]];
        const CGAL::Bbox_3 bb(std::min({a[0], b[0], c[0]}), std::min({a[1], b[1], c[1]}), std::min({a[2], b[2], c[2]}),
                              std::max({a[0], b[0], c[0]}), std::max({a[1], b[1], c[1]}), std::max({a[2], b[2], c[2]}));
        new (boxes + i) Box(bb, i);
    }
    std::uninitialized_copy(boxes, boxes + n, boxes + n);
    auto corners = [&](const std::array<MeshVertexId, 3>& f) {
        std::array<P3, 3> t;
        for (int k = 0; k < 3; ++k) t[k] = P3(plc.points[f[k]][0], plc.points[f[k]][1], plc.points[f[k]][2]);
        return t;
    };
    std::vector<std::pair<std::uint32_t, std::uint32_t>> found;
    auto test = [&](const Box& ba, const Box& bb) {
        if (found.size() >= max_pairs) return;
        const std::size_t i = ba.handle(), j = bb.handle();
        const auto& fi = plc.facets[i];
        const auto& fj = plc.facets[j];
        int shared = 0, si[3], sj[3];
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                if (fi[a] == fj[b]) si[shared] = a, sj[shared] = b, ++shared;
        if (filter && shared < 3 && separated(plc, fi, fj)) return;
        const auto ti = corners(fi), tj = corners(fj);
        bool hit = false;
        if (shared == 3) {
            hit = true;  // duplicate: reported separately too
        } else if (shared == 2) {
            // Shared edge pq; opposite corners r (of i) and s (of j): they overlap only when
            // coplanar and on the same side of pq.
            const P3& p = ti[si[0]];
            const P3& q = ti[si[1]];
            const P3& r = ti[3 - si[0] - si[1]];
            const P3& s = tj[3 - sj[0] - sj[1]];
            hit = CGAL::coplanar(p, q, r, s) && CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE;
        } else if (shared == 1) {
            // Shared corner: they intersect elsewhere iff the edge opposite the shared corner of one
            // meets the other triangle.
            const K::Triangle_3 Ti(ti[0], ti[1], ti[2]), Tj(tj[0], tj[1], tj[2]);
            const K::Segment_3 oi(ti[(si[0] + 1) % 3], ti[(si[0] + 2) % 3]);
            const K::Segment_3 oj(tj[(sj[0] + 1) % 3], tj[(sj[0] + 2) % 3]);
            hit = CGAL::do_intersect(oi, Tj) || CGAL::do_intersect(oj, Ti);
        } else {
            const K::Triangle_3 Ti(ti[0], ti[1], ti[2]), Tj(tj[0], tj[1], tj[2]);
            hit = CGAL::do_intersect(Ti, Tj);
        }
        if (hit) found.emplace_back(std::uint32_t(std::min(i, j)), std::uint32_t(std::max(i, j)));
    };
    // = CGAL::box_self_intersection_d (same cutoff and topology), on the copy made above.
    CGAL::box_intersection_d<CGAL::Parallel_if_available_tag>(boxes, boxes + n, boxes + n, boxes + 2 * n, test,
                                                              CGAL::Box_intersection_d::Box_traits_d<Box>(), 10,
                                                              CGAL::Box_intersection_d::CLOSED,
                                                              CGAL::Box_intersection_d::COMPLETE);
    std::sort(found.begin(), found.end());
    return found;
}

}  // namespace detail

namespace {

void add_self_intersections(const Plc& plc, std::vector<std::string>& problems) {
    const auto pairs = detail::self_intersections(plc, 8);
    if (!pairs.empty()) {
        std::ostringstream s;
        s << "the surface intersects itself:";
        for (std::size_t k = 0; k < pairs.size(); ++k) {
            const auto [a, b] = pairs[k];
            s << (k ? "," : "") << " MF " << plc.facet_mesh_face[a].value << " (TF " << plc.facet_marker[a] - 1
              << ") x MF " << plc.facet_mesh_face[b].value << " (TF " << plc.facet_marker[b] - 1 << ")";
        }
        if (pairs.size() == 8) s << " ...";
        problems.push_back(s.str());
    }
}

}  // namespace

PlcCheck check_plc(const Brep& brep, const Plc& plc, PlcChecks which) {
    PlcCheck out;
    auto& problems = out.problems;
    if (which == PlcChecks::intersections_only) {
        add_self_intersections(plc, problems);
        return out;
    }
    const auto& P = plc.points;

    // Finite coordinates and extent, over the points the facets use.
    std::vector<std::uint32_t> bad_points;
    std::array<double, 3> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (const auto& f : plc.facets)
        for (MeshVertexId v : f) {
            const Point& p = P[v];
            if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
                bad_points.push_back(v.value);
                continue;
            }
            for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
        }
    if (!bad_points.empty()) {
        std::sort(bad_points.begin(), bad_points.end());
        bad_points.erase(std::unique(bad_points.begin(), bad_points.end()), bad_points.end());
        problems.push_back("non-finite coordinates at mesh vertices " + join_ids(bad_points));
        return out;
    }
    if (plc.facets.empty()) {
        problems.push_back("no facets to mesh");
        return out;
    }
    const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    const double diag = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (!(diag > 0) || std::min({dx, dy, dz}) <= 1e-12 * diag) {
        std::ostringstream s;
        s << "the surface is flat or degenerate (extent " << dx << " x " << dy << " x " << dz
          << "): it encloses no volume";
        problems.push_back(s.str());
        return out;
    }

    // Zero-area facets.
    std::vector<std::uint32_t> flat_faces, flat_mfs;
    for (std::size_t i = 0; i < plc.facets.size(); ++i) {
        const auto& f = plc.facets[i];
        const P3 a(P[f[0]][0], P[f[0]][1], P[f[0]][2]), b(P[f[1]][0], P[f[1]][1], P[f[1]][2]),
            c(P[f[2]][0], P[f[2]][1], P[f[2]][2]);
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || CGAL::collinear(a, b, c)) {
            flat_faces.push_back(std::uint32_t(plc.facet_marker[i] - 1));
            flat_mfs.push_back(plc.facet_mesh_face[i].value);
        }
    }
    if (!flat_mfs.empty()) {
        std::sort(flat_faces.begin(), flat_faces.end());
        flat_faces.erase(std::unique(flat_faces.begin(), flat_faces.end()), flat_faces.end());
        problems.push_back(std::to_string(flat_mfs.size()) + " zero-area triangles (MFs " + join_ids(flat_mfs) +
                           ") on TFs " + join_ids(flat_faces));
    }

    // Duplicate facets: same three MVs.
    {
        std::vector<std::pair<std::array<std::uint32_t, 3>, std::uint32_t>> keys(plc.facets.size());
        for (std::size_t i = 0; i < plc.facets.size(); ++i) {
            std::array<std::uint32_t, 3> k{plc.facets[i][0].value, plc.facets[i][1].value, plc.facets[i][2].value};
            std::sort(k.begin(), k.end());
            keys[i] = {k, std::uint32_t(i)};
        }
        std::sort(keys.begin(), keys.end());
        std::vector<std::string> dups;
        std::size_t n_dup = 0;
        for (std::size_t i = 1; i < keys.size(); ++i)
            if (keys[i].first == keys[i - 1].first) {
                ++n_dup;
                if (dups.size() < 4) {
                    const auto a = keys[i - 1].second, b = keys[i].second;
                    dups.push_back("MFs " + std::to_string(plc.facet_mesh_face[a].value) + " and " +
                                   std::to_string(plc.facet_mesh_face[b].value) + " (TFs " +
                                   std::to_string(plc.facet_marker[a] - 1) + ", " +
                                   std::to_string(plc.facet_marker[b] - 1) + ")");
                }
            }
        if (n_dup)
            problems.push_back(std::to_string(n_dup) + " duplicate triangles: " + join_ids(dups, 4));
    }

    // Every meshed region: seed found, closed and consistently oriented shells, positive volume.
    const auto volumes = region_volumes_from_surface(brep);
    for (const auto& pr : plc.regions) {
        const RegionId r = pr.region;
        if (brep.region_shells.row_size(r) == 0) {
            problems.push_back(region_name(brep, r) + " has no shell");
            continue;
        }
        for (ShellId s : brep.region_shells[r]) {
            // Directed-edge balance: each MV pair must be crossed as often a->b as b->a.
            std::vector<std::pair<std::uint64_t, int>> half;  // (min<<32|max, +1 a<b / -1)
            std::vector<std::uint32_t> faces_of;
            for (const FaceUse& use : brep.shell_uses[s])
                for (MeshFaceId mf : brep.face_mesh_faces[use.face]) {
                    const auto& t = brep.mesh.triangles[mf];
                    for (int k = 0; k < 3; ++k) {
                        std::uint32_t a = t[k].value, b = t[(k + 1) % 3].value;
                        if (use.reversed) std::swap(a, b);
                        half.emplace_back(std::uint64_t(std::min(a, b)) << 32 | std::max(a, b), a < b ? 1 : -1);
                    }
                }
            std::sort(half.begin(), half.end());
            std::size_t open_edges = 0;
            for (std::size_t i = 0; i < half.size();) {
                std::size_t j = i;
                int sum = 0;
                while (j < half.size() && half[j].first == half[i].first) sum += half[j++].second;
                open_edges += sum != 0;
                i = j;
            }
            // (A sheet inside the region, used from both sides, balances: TetGen keeps it as an
            // internal facet.)
            if (open_edges) {
                for (const FaceUse& use : brep.shell_uses[s]) faces_of.push_back(use.face.value);
                std::sort(faces_of.begin(), faces_of.end());
                faces_of.erase(std::unique(faces_of.begin(), faces_of.end()), faces_of.end());
                problems.push_back(region_name(brep, r) + ": shell " + std::to_string(s.value) +
                                   " is not closed (" + std::to_string(open_edges) +
                                   " mesh edges bound it on one side only; its TFs: " + join_ids(faces_of) + ")");
            }
        }
        if (pr.clearance < 0)
            problems.push_back(region_name(brep, r) + ": no point strictly inside it was found (open shell?)");
        if (!(volumes[r] > 1e-12 * diag * diag * diag)) {
            std::ostringstream s;
            s << region_name(brep, r) << " encloses no positive volume (" << volumes[r] << ")";
            problems.push_back(s.str());
        }
    }
    if (!out.ok() || which == PlcChecks::without_intersections) return out;  // intersection tests assume sane facets
    add_self_intersections(plc, problems);
    return out;
}

}  // namespace meshbrep
