// RADIAL_ORDER (paper §7.2.1): MFs around one ME sorted by the angle of their opposite vertices
// about the ME's axis, by comparison (half-plane, then exact orientation of 4 points); no atan2.
// O(k log k) exact-predicate calls for an ME with k MFs.
#include "meshbrep/radial_order.hpp"

#include <algorithm>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace meshbrep {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

K::Point_3 point(const SurfaceMesh& mesh, MeshVertexId v) {
    const Point& p = mesh.points[v];
    return {p[0], p[1], p[2]};
}

int corner_of(const MeshEdges& edges, MeshEdgeId e, MeshFaceId f) {
    const auto& fe = edges.face_edges[f];
    for (int k = 0; k < 3; ++k)
        if (fe[k] == e) return k;
    return -1;
}

}  // namespace

bool runs_forward(const SurfaceMesh& mesh, const MeshEdges& edges, MeshEdgeId e, MeshFaceId f) {
    // F's corners are distinct (build_mesh_edges rejects a repeated one), so E is the side of F
    // that has both its ends, and F runs it forward when ends[1] follows ends[0]. This reads the
    // triangle alone, not F's sides too: the callers visit MEs in id order and their MFs at random.
    const auto& t = mesh.triangles[f];
    const MeshVertexId a = edges.ends[e][0], b = edges.ends[e][1];
    return (t[0] == a && t[1] == b) || (t[1] == a && t[2] == b) || (t[2] == a && t[0] == b);
}

// The angle theta of an opposite vertex c is measured from the reference half-plane (the one of the
// MF with the smallest id, opposite vertex r) in the right-hand sense about d = b - a:
//   sin(theta) has the sign of det[b - a, r - a, c - a] = orientation(a, b, r, c).
// Halves: 0 = theta 0 (the reference itself), 1 = (0, pi), 2 = pi, 3 = (pi, 2 pi). Inside one open
// half, theta(c1) < theta(c2) exactly when orientation(a, b, c1, c2) is positive.
bool radial_order(const SurfaceMesh& mesh, const MeshEdges& edges, MeshEdgeId e,
                  std::vector<MeshFaceId>& order) {
    auto faces = edges.faces[e];
    order.assign(faces.begin(), faces.end());
    if (order.size() <= 2) return true;
    const K::Point_3 a = point(mesh, edges.ends[e][0]);
    const K::Point_3 b = point(mesh, edges.ends[e][1]);

    struct Item {
        MeshFaceId face;
        K::Point_3 c;
        int half;
    };
    std::vector<Item> items;
    items.reserve(order.size());
    bool ok = true;
    for (MeshFaceId f : order) {
        int k = corner_of(edges, e, f);
        items.push_back({f, point(mesh, mesh.triangles[f][(k + 2) % 3]), 0});
    }
    const K::Point_3 r = items[0].c;  // faces are ascending: the smallest MF id is the reference
    if (CGAL::collinear(a, b, r)) return false;  // a zero-area reference MF: no angle to measure from
    for (std::size_t i = 1; i < items.size(); ++i) {
        auto o = CGAL::orientation(a, b, r, items[i].c);
        if (o == CGAL::POSITIVE) {
            items[i].half = 1;
        } else if (o == CGAL::NEGATIVE) {
            items[i].half = 3;
        } else {
            auto s = CGAL::coplanar_orientation(a, b, r, items[i].c);
            if (s == CGAL::NEGATIVE) {
                items[i].half = 2;
            } else {
                items[i].half = 0;  // same half-plane as the reference (or a degenerate MF)
                ok = false;
            }
        }
    }
    std::sort(items.begin(), items.end(), [&](const Item& x, const Item& y) {
        if (x.half != y.half) return x.half < y.half;
        if (x.half == 1 || x.half == 3) {
            auto o = CGAL::orientation(a, b, x.c, y.c);
            if (o != CGAL::ZERO) return o == CGAL::POSITIVE;
        }
        return x.face < y.face;  // equal angles: a tie, reported below
    });
    for (std::size_t i = 0; i + 1 < items.size(); ++i) {
        const Item& x = items[i];
        const Item& y = items[i + 1];
        if (x.half == y.half && (x.half == 2 || ((x.half == 1 || x.half == 3) &&
                                                 CGAL::orientation(a, b, x.c, y.c) == CGAL::ZERO)))
            ok = false;
    }
    for (std::size_t i = 0; i < items.size(); ++i) order[i] = items[i].face;
    return ok;
}

}  // namespace meshbrep
