// face_distances: the two-sided Hausdorff bound per TF, against distances known exactly. The old
// surface is a subdivided cube; the new one is the same triangles with the inside points of one
// side pushed out along its normal by a bump. The new triangles are flat pieces over the old plane,
// so the farthest new point from the old side is the highest moved point (a triangle's distance to
// a plane is largest at a corner), and no old point is farther from the new side than that: the
// true distance is the largest push, H. The bound must lie in [H, 1.5 H] (the file's slack), the
// untouched sides must get 0 (to 1e-12 of their size), and 1 and 2 threads must agree bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "meshbrep/extract.hpp"
#include "meshbrep/resurface.hpp"
#include "meshbrep/surface_distance.hpp"
#include "test_support.hpp"
#include "util/point_triangle.hpp"

using namespace meshbrep;

namespace {

struct Bumped {
    Brep old;
    SurfaceMesh moved;
    FaceId side;     // the TF on z = 1, whose inside points moved
    double push = 0; // the largest push, the true distance
};

Bumped bumped_cube(int n, double height) {
    auto r = extract_surface(test::box(n, n, n));
    REQUIRE(r.verify.ok());
    Bumped b{r.brep, r.brep.mesh, FaceId(), 0};
    for (FaceId f : b.old.face_ids()) {
        const auto& t = b.old.mesh.triangles[b.old.face_mesh_faces[f][0]];
        if (b.old.mesh.points[t[0]][2] == 1 && b.old.mesh.points[t[1]][2] == 1 && b.old.mesh.points[t[2]][2] == 1) b.side = f;
    }
    REQUIRE(b.side.valid());
    for (auto& p : b.moved.points) {
        if (p[2] != 1 || p[0] <= 0 || p[0] >= 1 || p[1] <= 0 || p[1] >= 1) continue;
        const double z = height * std::sin(M_PI * p[0]) * std::sin(M_PI * p[1]);
        p[2] += z;
        b.push = std::max(b.push, z);
    }
    return b;
}

}  // namespace

TEST_CASE("face_distances: a bumped side is within [H, 1.5 H], the others at 0", "[verify][distance]") {
    for (int n : {4, 24}) {  // 2 x 16 and 2 x 576 triangles a side: one block of 256 and several
        const Bumped b = bumped_cube(n, 0.05);
        const auto d = face_distances(b.old, b.moved, b.old.mesh_face_face, 1);
        REQUIRE(d.size() == b.old.num_faces());
        INFO("n " << n << ", push " << b.push);
        for (FaceId f : b.old.face_ids()) {
            const FaceDistance& x = d[f.value];
            CHECK(x.old_area == Approx(1.0));
            if (f == b.side) {
                CHECK(x.hausdorff() >= b.push * (1 - 1e-12));
                CHECK(x.hausdorff() <= 1.5 * b.push + 1e-11);  // eps: 1e-12 of the side's diagonal
                CHECK(x.new_to_old >= b.push * (1 - 1e-12));
                CHECK(x.new_area > 1.0);
            } else {
                CHECK(x.hausdorff() <= 1e-11);
                CHECK(x.new_area == Approx(1.0));
            }
        }
    }
}

TEST_CASE("face_distances: the same bits on 1 and 2 threads", "[verify][distance]") {
    const Bumped b = bumped_cube(24, 0.02);
    const auto one = face_distances(b.old, b.moved, b.old.mesh_face_face, 1);
    const auto two = face_distances(b.old, b.moved, b.old.mesh_face_face, 2);
    REQUIRE(one.size() == two.size());
    for (std::size_t f = 0; f < one.size(); ++f) {
        CHECK(one[f].new_to_old == two[f].new_to_old);
        CHECK(one[f].old_to_new == two[f].old_to_new);
    }
}

// resurface's distance deferred (as remesh runs it beside TetGen): no thread before start() (the
// CLI forks TetGen's child first), and what the measure in line gives, whether it was started on
// its own thread or measured by finish_distance itself.
TEST_CASE("resurface: the deferred distance check equals the one in line", "[verify][distance]") {
    const auto cylinder = extract_surface(test::cylinder(24, 6, 1.0, 2.0));
    REQUIRE(cylinder.verify.ok());
    SurfaceSizingOptions sizing;
    sizing.size = 0.4;
    const Resurfaced now = resurface(cylinder.brep, sizing, {});
    CHECK(now.max_distance > 0);
    for (const bool started : {true, false}) {
        Resurfaced later = resurface(cylinder.brep, sizing, {}, true, /*defer_distance=*/true);
        REQUIRE(later.deferred);
        CHECK_FALSE(later.deferred->thread.joinable());
        CHECK(later.face_distance.empty());
        if (started) {
            later.deferred->start();
            CHECK(later.deferred->thread.joinable());
        }
        finish_distance(later);
        CHECK_FALSE(later.deferred);
        REQUIRE(later.face_distance.size() == now.face_distance.size());
        for (std::size_t f = 0; f < now.face_distance.size(); ++f) {
            CHECK(later.face_distance[f].new_to_old == now.face_distance[f].new_to_old);
            CHECK(later.face_distance[f].old_to_new == now.face_distance[f].old_to_new);
        }
        CHECK(later.max_distance == now.max_distance);
        REQUIRE(later.region_change.size() == now.region_change.size());
        for (std::size_t r = 0; r < now.region_change.size(); ++r)
            CHECK(later.region_change[r].bound == now.region_change[r].bound);
        finish_distance(later);  // a second call does nothing
    }
}

namespace {

// The side of the unit cube a TF lies on: axis * 2 + (1 if at 1), from its first triangle.
int side_of(const SurfaceMesh& m, const std::array<MeshVertexId, 3>& t) {
    for (int k = 0; k < 3; ++k)
        if (m.points[t[0]][k] == m.points[t[1]][k] && m.points[t[1]][k] == m.points[t[2]][k]) return 2 * k + (m.points[t[0]][k] == 1);
    return -1;
}

// A bump on the side z = 1 of the unit cube (0 on its edges).
void bump(SurfaceMesh& m, double height) {
    for (auto& p : m.points)
        if (p[2] == 1 && p[0] > 0 && p[0] < 1 && p[1] > 0 && p[1] < 1) p[2] += height * std::sin(M_PI * p[0]) * std::sin(M_PI * p[1]);
}

// The largest distance from A's points (corners and a grid of 45 points in each triangle) to
// B's triangles, by brute force: a lower bound of the one-sided Hausdorff distance.
double sampled(const std::vector<std::array<Point, 3>>& a, const std::vector<std::array<Point, 3>>& b) {
    double worst = 0;
    for (const auto& t : a)
        for (int i = 0; i <= 8; ++i)
            for (int j = 0; i + j <= 8; ++j) {
                Point p{};
                for (int k = 0; k < 3; ++k) p[k] = (t[0][k] * (8 - i - j) + t[1][k] * i + t[2][k] * j) / 8;
                double d2 = INFINITY;
                for (const auto& u : b) d2 = std::min(d2, point_triangle_dist2(p, u[0], u[1], u[2]));
                worst = std::max(worst, std::sqrt(d2));
            }
    return worst;
}

}  // namespace

// Two different triangulations of one cube (a 4 x 4 and a 9 x 9 grid a side), one side bumped in
// both: where the triangles of one side meet at a corner inside a side of the other, the bound of
// one triangle or of the edge between two is loose; the bound by the fan around that corner is
// tight. The flat sides coincide (distance 0); on the bumped side the bound lies between the
// brute-force sampled distance and 1.5 times it.
TEST_CASE("face_distances: two triangulations of one surface, corners inside the other's sides", "[verify][distance]") {
    auto old_r = extract_surface(test::box(4, 4, 4)), new_r = extract_surface(test::box(9, 9, 9));
    REQUIRE(old_r.verify.ok());
    REQUIRE(new_r.verify.ok());
    Brep old = old_r.brep;
    SurfaceMesh now = new_r.brep.mesh;
    std::map<int, FaceId> old_side;
    for (FaceId f : old.face_ids()) old_side[side_of(old.mesh, old.mesh.triangles[old.face_mesh_faces[f][0]])] = f;
    REQUIRE(old_side.size() == 6);
    IdVector<MeshFaceId, FaceId> new_face;
    for (MeshFaceId t : now.triangle_ids()) new_face.push_back(old_side.at(side_of(now, now.triangles[t])));
    bump(old.mesh, 0.1);
    bump(now, 0.1);
    const auto d = face_distances(old, now, new_face, 1);
    for (const auto& [side, f] : old_side) {
        INFO("side " << side);
        if (side != 5) {
            CHECK(d[f.value].hausdorff() <= 1e-11);
            continue;
        }
        std::vector<std::array<Point, 3>> a, b;
        for (MeshFaceId t : old.face_mesh_faces[f]) {
            const auto& x = old.mesh.triangles[t];
            a.push_back({old.mesh.points[x[0]], old.mesh.points[x[1]], old.mesh.points[x[2]]});
        }
        for (MeshFaceId t : now.triangle_ids())
            if (new_face[t] == f) {
                const auto& x = now.triangles[t];
                b.push_back({now.points[x[0]], now.points[x[1]], now.points[x[2]]});
            }
        const double to_old = sampled(b, a), to_new = sampled(a, b);
        INFO("sampled new -> old " << to_old << ", old -> new " << to_new);
        CHECK(d[f.value].new_to_old >= to_old);
        CHECK(d[f.value].old_to_new >= to_new);
        CHECK(d[f.value].new_to_old <= 1.5 * to_old * 1.01);
        CHECK(d[f.value].old_to_new <= 1.5 * to_new * 1.01);
    }
}
