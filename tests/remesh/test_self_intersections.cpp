// The self-intersection test of the PLC checks: its floating-point separation filter must never
// change the answer of the exact predicates. Known cases argued from the geometry, then random
// configurations (fixed seeds) where the filtered and the unfiltered test must agree pair by pair:
// flat fans (every nearby pair coplanar, the case the filter is for), folded grids,
// nearly flat grids, and random soups sharing corners.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "remesh/self_intersections.hpp"

using namespace meshbrep;

namespace {

struct Soup {
    Plc plc;
    MeshVertexId add(double x, double y, double z) {
        plc.points.push_back({x, y, z});
        return MeshVertexId(std::uint32_t(plc.points.size() - 1));
    }
    void tri(MeshVertexId a, MeshVertexId b, MeshVertexId c) {
        plc.facets.push_back({a, b, c});
        plc.facet_mesh_face.push_back(MeshFaceId(std::uint32_t(plc.facets.size() - 1)));
        plc.facet_marker.push_back(1);
    }
    std::size_t hits(bool filter = true) const { return detail::self_intersections(plc, 1u << 30, filter).size(); }
    bool agree() const { return detail::self_intersections(plc, 1u << 30, true) == detail::self_intersections(plc, 1u << 30, false); }
};

// A point of the plane through o spanned by u, v (not axis aligned, so coordinates round).
struct Plane {
    std::array<double, 3> o{0.1, -0.2, 0.3}, u{0.6, 0.48, 0.64}, v{-0.8, 0.36, 0.48};
    std::array<double, 3> at(double s, double t, double h = 0) const {
        const std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        return {o[0] + s * u[0] + t * v[0] + h * n[0], o[1] + s * u[1] + t * v[1] + h * n[1],
                o[2] + s * u[2] + t * v[2] + h * n[2]};
    }
};

}  // namespace

TEST_CASE("self-intersections: coplanar neighbours across an edge only touch; a fold overlaps", "[plc][intersections]") {
    for (bool filter : {true, false}) {
        INFO("filter " << filter);
        // Square (0,0)-(1,1) split along its diagonal: the two halves meet in the diagonal only.
        Soup flat;
        auto a = flat.add(0, 0, 0), b = flat.add(1, 0, 0), c = flat.add(1, 1, 0), d = flat.add(0, 1, 0);
        flat.tri(a, b, c);
        flat.tri(a, c, d);
        CHECK(flat.hits(filter) == 0);
        // Fold: the second triangle's free corner on the same side of the shared edge ac.
        Soup fold;
        a = fold.add(0, 0, 0), b = fold.add(1, 0, 0), c = fold.add(1, 1, 0), d = fold.add(0.9, 0.2, 0);
        fold.tri(a, b, c);
        fold.tri(a, c, d);
        CHECK(fold.hits(filter) == 1);
        // Two coplanar triangles sharing one corner: apart (a fan with a gap) or overlapping.
        Soup apart;
        auto o = apart.add(0, 0, 0);
        apart.tri(o, apart.add(1, 0, 0), apart.add(1, 1, 0));
        apart.tri(o, apart.add(-1, 0.1, 0), apart.add(-1, -1, 0));
        CHECK(apart.hits(filter) == 0);
        Soup over;
        o = over.add(0, 0, 0);
        over.tri(o, over.add(1, 0, 0), over.add(1, 1, 0));
        over.tri(o, over.add(1, 0.5, 0), over.add(0.5, 1, 0));
        CHECK(over.hits(filter) == 1);
        // Vertical angles: opposite sectors at a shared corner touch only there.
        Soup vert;
        o = vert.add(0, 0, 0);
        vert.tri(o, vert.add(1, 0, 0), vert.add(1, 1, 0));
        vert.tri(o, vert.add(-1, 0, 0), vert.add(-1, -1, 0));
        CHECK(vert.hits(filter) == 0);
        // Disjoint coplanar triangles whose boxes overlap, and a crossing pair (a cube corner cut).
        Soup near;
        near.tri(near.add(0, 0, 0), near.add(1, 0, 0), near.add(0, 1, 0));
        near.tri(near.add(1, 1, 0), near.add(0.55, 1, 0), near.add(1, 0.55, 0));
        CHECK(near.hits(filter) == 0);
        Soup cross;
        cross.tri(cross.add(0, 0, 0), cross.add(1, 0, 0), cross.add(0, 1, 0));
        cross.tri(cross.add(0.2, 0.2, -1), cross.add(0.2, 0.2, 1), cross.add(0.3, 0.25, 0));
        CHECK(cross.hits(filter) == 1);
    }
}

TEST_CASE("self-intersections: the filter agrees with the exact tests on random flat fans and grids", "[plc][intersections]") {
    std::mt19937_64 rng(20261214);
    std::uniform_real_distribution<double> U(0, 1);
    const Plane plane;
    int with_hits = 0, without = 0;
    for (int round = 0; round < 200; ++round) {
        // A fan of k triangles about a centre in a tilted plane, corners at random angles (not
        // sorted: some sectors overlap), some corners lifted off the plane by a hair or more.
        Soup fan;
        const int k = 3 + int(U(rng) * 8);
        auto c = fan.add(plane.at(0, 0)[0], plane.at(0, 0)[1], plane.at(0, 0)[2]);
        std::vector<MeshVertexId> rim;
        for (int i = 0; i < k; ++i) {
            const double ang = round % 2 ? 2 * M_PI * (i + 0.5 * U(rng)) / k : 2 * M_PI * U(rng);
            const double h = U(rng) < 0.2 ? (U(rng) < 0.5 ? 1e-15 : 1e-3) * (U(rng) - 0.5) : 0.0;
            const auto p = plane.at(std::cos(ang), std::sin(ang), h);
            rim.push_back(fan.add(p[0], p[1], p[2]));
        }
        for (int i = 0; i < k; ++i) fan.tri(c, rim[i], rim[(i + 1) % k]);
        INFO("fan round " << round);
        REQUIRE(fan.agree());
        (fan.hits() ? with_hits : without)++;

        // An n x n grid of the plane, one interior vertex moved (in the plane: a fold when it passes
        // a neighbour; or off it by a hair).
        Soup grid;
        const int n = 4;
        std::vector<MeshVertexId> g;
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                double s = i, t = j, h = 0;
                if (i == 2 && j == 2) s += 2.5 * (U(rng) - 0.5), t += 2.5 * (U(rng) - 0.5), h = U(rng) < 0.3 ? 1e-14 : 0;
                const auto p = plane.at(s, t, h);
                g.push_back(grid.add(p[0], p[1], p[2]));
            }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const auto a = g[std::size_t(j * (n + 1) + i)], b = g[std::size_t(j * (n + 1) + i + 1)],
                           cc = g[std::size_t((j + 1) * (n + 1) + i + 1)], d = g[std::size_t((j + 1) * (n + 1) + i)];
                grid.tri(a, b, cc);
                grid.tri(a, cc, d);
            }
        INFO("grid round " << round);
        REQUIRE(grid.agree());
        (grid.hits() ? with_hits : without)++;
    }
    // Both answers occur, so the comparison is not vacuous.
    CHECK(with_hits > 20);
    CHECK(without > 20);
}

TEST_CASE("self-intersections: the filter agrees with the exact tests on random soups sharing corners", "[plc][intersections]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(0, 1);
    for (int round = 0; round < 100; ++round) {
        Soup s;
        const int nv = 12;
        for (int i = 0; i < nv; ++i) {
            // Half the rounds on one plane (coplanar pairs), half in space.
            const double z = round % 2 ? 0.0 : U(rng);
            s.add(U(rng), U(rng), z);
        }
        for (int t = 0; t < 15; ++t) {
            std::uint32_t a = std::uint32_t(U(rng) * nv), b = std::uint32_t(U(rng) * nv), c = std::uint32_t(U(rng) * nv);
            if (a == b || b == c || a == c) continue;
            s.tri(MeshVertexId(a), MeshVertexId(b), MeshVertexId(c));
        }
        INFO("soup round " << round);
        REQUIRE(s.agree());
    }
}
