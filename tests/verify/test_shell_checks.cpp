// check_shell / check_shells on hand-filled BReps: the §9 invariants of closed, open, sheet,
// toroidal and non-orientable shells, and the divergence-theorem shell volume.
#include <catch2/catch.hpp>

#include <cmath>

#include "meshbrep/shell_checks.hpp"

using namespace meshbrep;

namespace {

// A Brep whose TFs are given as lists of MF ids and one shell using them.
Brep make_brep(std::vector<Point> pts, std::vector<std::array<std::uint32_t, 3>> tris,
               std::vector<std::vector<std::uint32_t>> faces, std::vector<FaceUse> uses) {
    Brep b;
    for (const auto& p : pts) b.mesh.points.push_back(p);
    for (const auto& t : tris) b.mesh.triangles.push_back({MeshVertexId(t[0]), MeshVertexId(t[1]), MeshVertexId(t[2])});
    for (const auto& f : faces) {
        for (auto m : f) b.face_mesh_faces.push_item(MeshFaceId(m));
        b.face_mesh_faces.close_row();
        b.face_regions.push_back({});
    }
    b.shell_uses.push_row(uses);
    b.shell_region.push_back(RegionId(0));
    b.region_shells.push_row(std::vector<ShellId>{ShellId(0)});
    b.region_tag.push_back(kNoTag);
    b.region_volume.push_back(0);
    return b;
}

//        3
//       /|\        unit corner tet: 0 origin, 1 = x, 2 = y, 3 = z
//      / | \       triangles oriented outward
//     0--|--2
//      \ | /
//        1
const std::vector<Point> tet_points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<std::array<std::uint32_t, 3>> tet_tris{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

// An n x m grid on a torus (both directions periodic), two triangles per cell, consistently oriented.
void torus(int n, int m, std::vector<Point>& pts, std::vector<std::array<std::uint32_t, 3>>& tris) {
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
            pts.push_back({(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v)});
        }
    auto id = [&](int i, int j) { return std::uint32_t(((i + n) % n) * m + (j + m) % m); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
}

}  // namespace

TEST_CASE("a tet surface as one TF: closed, orientable, chi 2, genus 0", "[shell_checks]") {
    auto b = make_brep(tet_points, tet_tris, {{0, 1, 2, 3}}, {{FaceId(0), false}});
    auto c = check_shell(b, ShellId(0));
    CHECK(c.components == 1);
    CHECK(c.orientable);
    CHECK(c.closed);
    CHECK(c.mesh_vertices == 4);
    CHECK(c.mesh_edges == 6);
    CHECK(c.mesh_faces == 4);
    CHECK(c.euler == 2);
    CHECK(c.boundary_loops == 0);
    REQUIRE(c.genus);
    CHECK(*c.genus == 0);
    CHECK(shell_volume(b, ShellId(0)) == Approx(1.0 / 6.0));
    check_shells(b);
    REQUIRE(b.shell_checks.size() == 1);
    CHECK(b.shell_checks[ShellId(0)] == c);
}

TEST_CASE("four TFs of a tet, one used reversed: not orientable", "[shell_checks]") {
    auto b = make_brep(tet_points, tet_tris, {{0}, {1}, {2}, {3}},
                       {{FaceId(0), false}, {FaceId(1), false}, {FaceId(2), true}, {FaceId(3), false}});
    auto c = check_shell(b, ShellId(0));
    CHECK_FALSE(c.orientable);
    CHECK(c.closed);
    CHECK(c.euler == 2);
    CHECK_FALSE(c.genus);
}

TEST_CASE("all uses reversed: the shell encloses a negative volume (a void)", "[shell_checks]") {
    auto b = make_brep(tet_points, tet_tris, {{0, 1}, {2, 3}}, {{FaceId(0), true}, {FaceId(1), true}});
    auto c = check_shell(b, ShellId(0));
    CHECK(c.orientable);
    CHECK(c.closed);
    CHECK(shell_volume(b, ShellId(0)) == Approx(-1.0 / 6.0));
}

TEST_CASE("a sheet TF used twice: open, one boundary cycle, its MFs counted once", "[shell_checks]") {
    //  2
    //  | \      two triangles forming the unit square 0-1-3-2, one TF used both ways
    //  0--1  3 at (1,1)
    auto b = make_brep({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 2}, {1, 3, 2}}, {{0, 1}},
                       {{FaceId(0), false}, {FaceId(0), true}});
    auto c = check_shell(b, ShellId(0));
    CHECK_FALSE(c.closed);
    CHECK(c.orientable);
    CHECK(c.mesh_faces == 2);
    CHECK(c.mesh_edges == 5);
    CHECK(c.mesh_vertices == 4);
    CHECK(c.euler == 1);
    CHECK(c.boundary_loops == 1);
    REQUIRE(c.genus);
    CHECK(*c.genus == 0);
    CHECK(shell_volume(b, ShellId(0)) == 0.0);
}

TEST_CASE("a torus: chi 0, genus 1; an open band of it: two boundary cycles, genus 0", "[shell_checks]") {
    std::vector<Point> pts;
    std::vector<std::array<std::uint32_t, 3>> tris;
    torus(8, 6, pts, tris);
    std::vector<std::uint32_t> all(tris.size());
    for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    auto b = make_brep(pts, tris, {all}, {{FaceId(0), false}});
    auto c = check_shell(b, ShellId(0));
    CHECK(c.closed);
    CHECK(c.orientable);
    CHECK(c.euler == 0);
    CHECK(c.boundary_loops == 0);
    REQUIRE(c.genus);
    CHECK(*c.genus == 1);
    // volume of the torus with R = 2, r = 1 is 2 pi^2 R r^2; the polyhedral one is a bit smaller
    CHECK(shell_volume(b, ShellId(0)) > 0.7 * 2 * M_PI * M_PI * 2);
    CHECK(shell_volume(b, ShellId(0)) < 2 * M_PI * M_PI * 2);

    // first ring of cells only (i = 0): a band with two boundary circles
    std::vector<std::uint32_t> band;
    for (std::uint32_t t = 0; t < 2 * 6; ++t) band.push_back(t);
    auto b2 = make_brep(pts, tris, {band}, {{FaceId(0), false}});
    auto c2 = check_shell(b2, ShellId(0));
    CHECK(c2.closed);  // every TF used once: closed by the DESIGN.md definition
    CHECK(c2.euler == 0);
    CHECK(c2.boundary_loops == 2);
    REQUIRE(c2.genus);
    CHECK(*c2.genus == 0);
}

TEST_CASE("a Moebius band is not orientable", "[shell_checks]") {
    // strip of 6 quads (12 triangles) around a circle, glued with a half twist: top row 0..5,
    // bottom row 6..11, the last quad joins (5, 11) to (6, 0) instead of (0, 6)
    std::vector<Point> pts;
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 6; ++i) {
            double u = 2 * M_PI * i / 6, h = k ? -0.3 : 0.3;
            double a = u / 2;  // half twist
            pts.push_back({(2 + h * std::cos(a)) * std::cos(u), (2 + h * std::cos(a)) * std::sin(u), h * std::sin(a)});
        }
    std::vector<std::array<std::uint32_t, 3>> tris;
    for (std::uint32_t i = 0; i < 5; ++i) {
        tris.push_back({i, i + 1, i + 7});
        tris.push_back({i, i + 7, i + 6});
    }
    tris.push_back({5, 6, 0});
    tris.push_back({5, 0, 11});
    std::vector<std::uint32_t> all(tris.size());
    for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    auto b = make_brep(pts, tris, {all}, {{FaceId(0), false}});
    auto c = check_shell(b, ShellId(0));
    CHECK_FALSE(c.orientable);
    CHECK(c.components == 1);
    CHECK(c.euler == 0);
    CHECK(c.boundary_loops == 1);
    CHECK_FALSE(c.genus);
}

TEST_CASE("two separate tets in one shell: two components, no genus", "[shell_checks]") {
    auto pts = tet_points;
    for (auto p : tet_points) pts.push_back({p[0] + 5, p[1], p[2]});
    auto tris = tet_tris;
    for (auto t : tet_tris) tris.push_back({t[0] + 4, t[1] + 4, t[2] + 4});
    auto b = make_brep(pts, tris, {{0, 1, 2, 3}, {4, 5, 6, 7}}, {{FaceId(0), false}, {FaceId(1), false}});
    auto c = check_shell(b, ShellId(0));
    CHECK(c.components == 2);
    CHECK(c.euler == 4);
    CHECK_FALSE(c.genus);
    CHECK(region_volume_from_shells(b, RegionId(0)) == Approx(2.0 / 6.0));
}
