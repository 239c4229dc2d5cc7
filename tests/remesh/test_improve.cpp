// improve_tets on tiny meshes with known answers: the quality measure on the regular and the
// corner tet, the 3-2 and 2-3 flips of a bipyramid whichever way it is bad, the smoothing of a
// point pushed against a face of a cube, and what it must never do (move a boundary point, join
// two regions, change a volume).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <vector>

#include "remesh/improve.hpp"
#include "util/vec3.hpp"

using namespace meshbrep;
using detail::improve_tets;
using detail::min_dihedral_sine;

namespace {

// The dihedral angles of a tet by projection onto the plane normal to each edge (another formula
// than improve.cpp's), in degrees.
std::vector<double> dihedrals(const Point& a, const Point& b, const Point& c, const Point& d) {
    const Point p[4] = {a, b, c, d};
    std::vector<double> out;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
            int k = 0;
            while (k == i || k == j) ++k;
            const int l = 6 - i - j - k;
            const Point e = sub(p[j], p[i]);
            Point u = sub(p[k], p[i]), v = sub(p[l], p[i]);
            u = sub(u, mul(e, dot(u, e) / dot(e, e)));
            v = sub(v, mul(e, dot(v, e) / dot(e, e)));
            out.push_back(std::acos(dot(u, v) / (norm(u) * norm(v))) * 180 / M_PI);
        }
    return out;
}

double volume(const std::vector<Point>& p, const std::vector<MeshVertexId>& t) {
    double v = 0;
    for (std::size_t i = 0; i < t.size(); i += 4)
        v += det(sub(p[t[i + 1].value], p[t[i].value]), sub(p[t[i + 2].value], p[t[i].value]),
                 sub(p[t[i + 3].value], p[t[i].value])) / 6;
    return v;
}

std::vector<MeshVertexId> ids(std::initializer_list<std::uint32_t> v) {
    std::vector<MeshVertexId> r;
    for (auto x : v) r.push_back(MeshVertexId(x));
    return r;
}

std::set<std::set<std::uint32_t>> tet_sets(const std::vector<MeshVertexId>& t) {
    std::set<std::set<std::uint32_t>> s;
    for (std::size_t i = 0; i < t.size(); i += 4) s.insert({t[i].value, t[i + 1].value, t[i + 2].value, t[i + 3].value});
    return s;
}

// Bipyramid: apexes 0 = (0, 0, h) and 1 = (0, 0, -h), ring 2, 3, 4 on the unit circle.
std::vector<Point> bipyramid(double h) {
    std::vector<Point> p{{0, 0, h}, {0, 0, -h}};
    for (int i = 0; i < 3; ++i) p.push_back({std::cos(2 * M_PI * i / 3), std::sin(2 * M_PI * i / 3), 0});
    return p;
}
// Its six hull triangles.
std::vector<MeshVertexId> hull() { return ids({0, 2, 3, 0, 3, 4, 0, 4, 2, 1, 2, 3, 1, 3, 4, 1, 4, 2}); }

// Positively oriented tet from four corners.
void push_positive(const std::vector<Point>& p, std::vector<MeshVertexId>& t, std::array<std::uint32_t, 4> c) {
    if (det(sub(p[c[1]], p[c[0]]), sub(p[c[2]], p[c[0]]), sub(p[c[3]], p[c[0]])) < 0) std::swap(c[2], c[3]);
    for (auto v : c) t.push_back(MeshVertexId(v));
}

}  // namespace

TEST_CASE("min_dihedral_sine: regular tet, corner tet, inverted tet") {
    const double s = 1 / std::sqrt(2.0);
    // Regular tet: every dihedral angle acos(1/3), sine 2 sqrt(2) / 3.
    const Point a{1, 0, -s}, b{-1, 0, -s}, c{0, 1, s}, d{0, -1, s};
    const bool positive = det(sub(b, a), sub(c, a), sub(d, a)) > 0;
    const double q = positive ? min_dihedral_sine(a, b, c, d) : min_dihedral_sine(a, b, d, c);
    CHECK(q == Approx(2 * std::sqrt(2.0) / 3).epsilon(1e-12));
    // Corner tet: three right angles and three of acos(1/sqrt 3), sine sqrt(2/3).
    CHECK(min_dihedral_sine({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}) == Approx(std::sqrt(2.0 / 3)).epsilon(1e-12));
    CHECK(min_dihedral_sine({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}) < 0);  // inverted
    CHECK(min_dihedral_sine({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}) < 0);  // flat
}

TEST_CASE("improve: a tall bipyramid's three tets around its axis become two (3-2 flip)") {
    // h = 3: around the axis each tet has a dihedral angle of 2 atan(3 / 0.5) = 161 deg at its ring
    // edge; the two tets over the ring triangle have none outside [70, 110].
    auto p = bipyramid(3);
    std::vector<MeshVertexId> t, tris = hull();
    for (int i = 0; i < 3; ++i) push_positive(p, t, {0, 1, std::uint32_t(2 + i), std::uint32_t(2 + (i + 1) % 3)});
    std::vector<double> region(3, 1.0);
    const double v0 = volume(p, t);
    const auto before = p;
    const auto st = improve_tets(p, t, region, tris, {.min_dihedral = 25});
    CHECK(st.bad_before == 3);
    CHECK(st.bad_after == 0);
    CHECK(st.edge_removals == 1);
    CHECK(tet_sets(t) == std::set<std::set<std::uint32_t>>{{0, 2, 3, 4}, {1, 2, 3, 4}});
    CHECK(region == std::vector<double>{1.0, 1.0});
    CHECK(volume(p, t) == Approx(3 * std::sqrt(3.0) / 2).epsilon(1e-12));  // 2 x (1/3) (3 sqrt 3 / 4) 3
    CHECK(volume(p, t) == Approx(v0).epsilon(1e-12));
    CHECK(p == before);
    for (std::size_t i = 0; i < t.size(); i += 4)
        for (double a : dihedrals(p[t[i].value], p[t[i + 1].value], p[t[i + 2].value], p[t[i + 3].value]))
            CHECK((a >= 25 && a <= 155));
}

TEST_CASE("improve: a flat bipyramid's two tets become three around its axis (2-3 flip)") {
    // h = 0.15: the two tets over the ring have dihedral angles of atan(0.15 / 0.5) = 16.7 deg at
    // the ring edges; the three around the short axis have none under 30.
    auto p = bipyramid(0.15);
    std::vector<MeshVertexId> t, tris = hull();
    push_positive(p, t, {0, 2, 3, 4});
    push_positive(p, t, {1, 2, 3, 4});
    std::vector<double> region(2, 7.0);
    const auto st = improve_tets(p, t, region, tris, {.min_dihedral = 20});
    CHECK(st.face_flips == 1);
    CHECK(st.bad_after == 0);
    CHECK(tet_sets(t) == std::set<std::set<std::uint32_t>>{{0, 1, 2, 3}, {0, 1, 3, 4}, {0, 1, 4, 2}});
    CHECK(volume(p, t) == Approx(2 * 0.15 * 3 * std::sqrt(3.0) / 4 / 3).epsilon(1e-12));
}

TEST_CASE("improve: no flip joins two regions") {
    auto p = bipyramid(0.15);
    std::vector<MeshVertexId> t, tris = hull();
    push_positive(p, t, {0, 2, 3, 4});
    push_positive(p, t, {1, 2, 3, 4});
    std::vector<double> region{1.0, 2.0};  // (2, 3, 4) would be an interface, were it a triangle
    const auto st = improve_tets(p, t, region, tris, {.min_dihedral = 20});
    CHECK(st.face_flips == 0);
    CHECK(st.bad_after == 2);
    CHECK(tet_sets(t) == std::set<std::set<std::uint32_t>>{{0, 2, 3, 4}, {1, 2, 3, 4}});
    CHECK(region == std::vector<double>{1.0, 2.0});
}

TEST_CASE("improve: a point pushed against a cube's face is smoothed back, the cube's corners stay") {
    // The unit cube's 8 corners and one inside point near the bottom; 12 tets, one per hull
    // triangle (each face split by a diagonal) with the inside point.
    std::vector<Point> p;
    for (int k = 0; k < 8; ++k) p.push_back({double(k & 1), double(k >> 1 & 1), double(k >> 2 & 1)});
    p.push_back({0.5, 0.5, 0.03});
    const std::vector<std::array<std::uint32_t, 4>> quads{{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                          {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
    std::vector<MeshVertexId> tri, t;
    for (const auto& q : quads)
        for (const auto& f : {std::array<std::uint32_t, 3>{q[0], q[1], q[2]}, std::array<std::uint32_t, 3>{q[0], q[2], q[3]}}) {
            for (auto v : f) tri.push_back(MeshVertexId(v));
            push_positive(p, t, {f[0], f[1], f[2], 8});
        }
    std::vector<double> region;
    const auto corners = std::vector<Point>(p.begin(), p.begin() + 8);
    const auto st = improve_tets(p, t, region, tri, {.min_dihedral = 20});
    CHECK(st.smoothed >= 1);
    CHECK(std::vector<Point>(p.begin(), p.begin() + 8) == corners);
    CHECK(p[8][2] > 0.25);  // away from the bottom face
    CHECK(volume(p, t) == Approx(1.0).epsilon(1e-12));
    CHECK(st.min_sine_after > st.min_sine_before);
    // At the centre the worst tet's smallest dihedral angle is the corner-tet-like 35.26 deg (a
    // quarter pyramid of the cube's face): smoothing gets within a few degrees of it.
    double worst = 180;
    for (std::size_t i = 0; i < t.size(); i += 4)
        for (double a : dihedrals(p[t[i].value], p[t[i + 1].value], p[t[i + 2].value], p[t[i + 3].value]))
            worst = std::min(worst, std::min(a, 180 - a));
    CHECK(worst > 30);
}

TEST_CASE("improve: an inside point no position makes good enough is removed (collapse)") {
    // A regular tet split at an inside point: no position of it gives its four tets dihedral
    // angles all in [60, 120], the regular tet alone has 70.5 deg everywhere.
    const double s = 1 / std::sqrt(2.0);
    std::vector<Point> p{{1, 0, -s}, {-1, 0, -s}, {0, 1, s}, {0, -1, s}, {0.1, 0.05, -0.2}};
    std::vector<MeshVertexId> tri = ids({0, 1, 2, 0, 1, 3, 0, 2, 3, 1, 2, 3}), t;
    for (const auto& f : {std::array<std::uint32_t, 3>{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}})
        push_positive(p, t, {f[0], f[1], f[2], 4});
    std::vector<double> region(4, 3.0);
    const auto corners = std::vector<Point>(p.begin(), p.begin() + 4);
    const auto st = improve_tets(p, t, region, tri, {.min_dihedral = 60});
    CHECK(st.collapsed == 1);
    CHECK(st.bad_after == 0);
    CHECK(p == corners);  // the inside point is gone, the corners kept in their order
    CHECK(tet_sets(t) == std::set<std::set<std::uint32_t>>{{0, 1, 2, 3}});
    CHECK(region == std::vector<double>{3.0});
    CHECK(tri == ids({0, 1, 2, 0, 1, 3, 0, 2, 3, 1, 2, 3}));
    for (double a : dihedrals(p[t[0].value], p[t[1].value], p[t[2].value], p[t[3].value]))
        CHECK(a == Approx(std::acos(1.0 / 3) * 180 / M_PI));
}
