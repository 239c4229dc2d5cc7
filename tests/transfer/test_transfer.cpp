// Field transfer on cubes built in code (transfer_meshes.hpp): node fields exact for linear fields,
// cell fields kept per region, integrals kept, integer fields and NaN carried, the errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "meshbrep/errors.hpp"
#include "meshbrep/transfer.hpp"
#include "transfer_meshes.hpp"

using namespace meshbrep;
using meshbrep::test::cube_grid;
using meshbrep::test::GridCells;

namespace {

Point sub3(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

double linear(const Point& p) { return 300 + 50 * p[0] - 20 * p[1] + 5 * p[2]; }

TransferOptions options(CellTransfer mode, unsigned threads = 0) {
    TransferOptions o;
    o.cell_mode = mode;
    o.threads = threads;
    return o;
}

Tag halves(const Point& c) { return c[0] < 0.5 ? 1 : 2; }

// The cube's nodes moved a little (inside nodes jittered, the surface pushed out by up to 1e-3),
// so that the new mesh is another mesh of nearly the same body.
Point jittered(const Point& p) {
    Point q = p;
    for (int k = 0; k < 3; ++k) {
        const bool inside = p[k] > 1e-9 && p[k] < 1 - 1e-9;
        q[k] += inside ? 0.01 * std::sin(7 * p[0] + 3 * p[1] + 5 * p[2] + k) : (p[k] < 0.5 ? -1e-3 : 1e-3) * p[(k + 1) % 3];
    }
    return q;
}

MeshField node_field(const VolumeMesh& m, double (*f)(const Point&)) {
    MeshField out;
    for (const Point& p : m.points) out.values.push_back(f(p));
    return out;
}

const FieldRegionReport& row(const TransferReport& r, const std::string& field, Tag region, int component = 0) {
    for (const auto& x : r.rows)
        if (x.field == field && x.region == region && x.component == component) return x;
    FAIL("no report row for " << field << " in region " << region);
    return r.rows.front();
}

}  // namespace

TEST_CASE("a linear node field is reproduced at every node of an independently meshed cube", "[transfer]") {
    // Old: 3 x 3 x 3 hexes; new: 4 x 4 x 4 hexes as 5 tets each, jittered, the surface off the old one.
    VolumeMesh old_mesh = cube_grid(3, GridCells::hex);
    old_mesh.node_fields["T"] = node_field(old_mesh, linear);
    MeshField u{3, {}};
    for (const Point& p : old_mesh.points) u.values.insert(u.values.end(), {p[0], 2 * p[1] - p[2], -p[0] + 0.5});
    old_mesh.node_fields["u"] = u;
    VolumeMesh new_mesh = cube_grid(4, GridCells::tet5, {}, jittered);
    const TransferReport r = transfer_fields(old_mesh, new_mesh, options(CellTransfer::average, GENERATE(1u, 2u)));
    CHECK(r.nodes_outside > 0);  // the pushed-out surface nodes were extrapolated
    const MeshField& T = new_mesh.node_fields.at("T");
    const MeshField& nu = new_mesh.node_fields.at("u");
    REQUIRE(nu.components == 3);
    for (MeshVertexId v : new_mesh.points.ids()) {
        const Point& p = new_mesh.points[v];
        CHECK(std::abs(T.values[v.value] - linear(p)) < 1e-12 * 300);
        CHECK(std::abs(nu.values[3 * v.value + 1] - (2 * p[1] - p[2])) < 1e-12);
        CHECK(std::abs(nu.values[3 * v.value + 2] - (-p[0] + 0.5)) < 1e-12);
    }
    CHECK(row(r, "T", 1).integral_before == Approx(300 + 25 - 10 + 2.5).epsilon(1e-12));
    CHECK(row(r, "u", 1, 2).cell == false);
}

TEST_CASE("a per-region constant cell field is untouched across an interface", "[transfer]") {
    // Two regions, x < 0.5 (tag 1) and x > 0.5 (tag 2); the new mesh's interface is the old one.
    VolumeMesh old_mesh = cube_grid(4, GridCells::hex, halves);
    MeshField eps;
    for (Tag t : old_mesh.cell_tag) eps.values.push_back(0.1 * t + 0.05);
    old_mesh.cell_fields["eps"] = eps;
    const CellTransfer mode = GENERATE(CellTransfer::average, CellTransfer::conservative);
    VolumeMesh new_mesh = cube_grid(6, GENERATE(GridCells::tet5, GridCells::hex), halves);  // a hex: 6 tets' samples
    transfer_fields(old_mesh, new_mesh, options(mode));
    const MeshField& e = new_mesh.cell_fields.at("eps");
    for (CellId c : new_mesh.cell_ids()) CHECK(e.values[c.value] == Approx(0.1 * new_mesh.cell_tag[c] + 0.05).epsilon(1e-12));
}

TEST_CASE("a smooth cell field keeps its integral per region", "[transfer]") {
    // sig = 100 x (the old cell's centroid), over two regions (grids of even n: the interface at
    // x = 1/2 in both); the new mesh jittered, of tets or of hexes.
    VolumeMesh old_mesh = cube_grid(6, GridCells::hex, halves);
    MeshField sig;
    for (CellId c : old_mesh.cell_ids()) sig.values.push_back(100 * test::centroid(old_mesh, c)[0]);
    old_mesh.cell_fields["sig"] = sig;
    VolumeMesh a = cube_grid(8, GENERATE(GridCells::tet5, GridCells::hex), halves, jittered), b = a;
    const TransferReport average = transfer_fields(old_mesh, a, options(CellTransfer::average));
    const TransferReport conservative = transfer_fields(old_mesh, b, options(CellTransfer::conservative));
    for (Tag t : {1, 2}) {
        const FieldRegionReport& ra = row(average, "sig", t);
        CHECK(ra.integral_before == Approx(t == 1 ? 0.5 * 100 * 0.25 : 0.5 * 100 * 0.75).epsilon(1e-12));
        CHECK(std::abs(ra.integral_after / ra.integral_before - 1) < 0.01);
        const FieldRegionReport& rc = row(conservative, "sig", t);
        CHECK(std::abs(rc.integral_after / rc.integral_before - 1) < 1e-9);
        CHECK(rc.min_after > 0);
        CHECK(rc.max_after < 100);
    }
}

TEST_CASE("the overlap of two known tets", "[transfer][overlap]") {
    // The unit tet (volume 1/6); its translate by x 1/2 cuts off the corner tet of half size
    // (1/48); a big tet with a face on the plane x = 1/2 keeps the rest (1/6 - 1/48 = 7/48).
    const std::array<Point, 4> unit{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    const std::array<Point, 4> shifted{{{0.5, 0, 0}, {1.5, 0, 0}, {0.5, 1, 0}, {0.5, 0, 1}}};
    const std::array<Point, 4> half_space{{{0.5, -10, -10}, {0.5, 30, -10}, {-20, 0, 0}, {0.5, -10, 30}}};
    const std::array<Point, 4> far{{{5, 5, 5}, {6, 5, 5}, {5, 6, 5}, {5, 5, 6}}};
    CHECK(tet_overlap_volume(unit, unit) == Approx(1.0 / 6).epsilon(1e-14));
    CHECK(tet_overlap_volume(unit, shifted) == Approx(1.0 / 48).epsilon(1e-14));
    CHECK(tet_overlap_volume(shifted, unit) == Approx(1.0 / 48).epsilon(1e-14));
    CHECK(tet_overlap_volume(unit, half_space) == Approx(7.0 / 48).epsilon(1e-14));
    CHECK(tet_overlap_volume(half_space, unit) == Approx(7.0 / 48).epsilon(1e-14));
    CHECK(tet_overlap_volume(unit, far) == 0);
}

TEST_CASE("the overlap is symmetric and at most the smaller volume, on tets with corners on each other's planes", "[transfer][overlap]") {
    // Corners on a 5 x 5 x 5 grid of the unit cube: shared corners, corners on the other's edges,
    // coplanar faces; half the pairs share two corners.
    std::uint32_t seed = 12345;
    auto grid = [&] {
        seed = seed * 1664525u + 1013904223u;
        return double((seed >> 16) % 5) / 4;
    };
    auto volume = [](const std::array<Point, 4>& x) {
        const Point u = sub3(x[1], x[0]), v = sub3(x[2], x[0]), w = sub3(x[3], x[0]);
        return std::abs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
    };
    int checked = 0;
    for (int i = 0; i < 40000; ++i) {
        std::array<Point, 4> a, b;
        for (auto* t : {&a, &b})
            for (Point& p : *t) p = {grid(), grid(), grid()};
        if (i % 2) b[0] = a[0], b[1] = a[1];
        const double smaller = std::min(volume(a), volume(b)), ab = tet_overlap_volume(a, b), ba = tet_overlap_volume(b, a);
        if (smaller == 0) continue;
        ++checked;
        CHECK(ab <= smaller * (1 + 1e-12));
        CHECK(std::abs(ab - ba) <= 1e-12 * smaller);
    }
    CHECK(checked > 10000);
}

TEST_CASE("the overlaps of a tet with the cells of another mesh of its cube add up to its volume", "[transfer][overlap]") {
    // Two tet meshes of the unit cube (3 and 4 hexes a side, inside nodes moved): every new tet
    // lies in the old cells, so its overlaps sum to its volume; and every old tet's to its own.
    auto inside_jitter = [](const Point& p) {
        Point q = p;
        for (int k = 0; k < 3; ++k)
            if (p[k] > 1e-9 && p[k] < 1 - 1e-9) q[k] += 0.03 * std::sin(7 * p[0] + 3 * p[1] + 5 * p[2] + k);
        return q;
    };
    const VolumeMesh a = cube_grid(3, GridCells::tet5, {}, inside_jitter), b = cube_grid(4, GridCells::tet5);
    auto corners = [](const VolumeMesh& m, CellId c) {
        const auto n = m.cell_nodes[c];
        return std::array<Point, 4>{m.points[n[0]], m.points[n[1]], m.points[n[2]], m.points[n[3]]};
    };
    auto volume = [](const std::array<Point, 4>& x) {
        const Point u = sub3(x[1], x[0]), v = sub3(x[2], x[0]), w = sub3(x[3], x[0]);
        return std::abs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
    };
    double total = 0;
    for (CellId cb : b.cell_ids()) {
        double sum = 0;
        for (CellId ca : a.cell_ids()) sum += tet_overlap_volume(corners(b, cb), corners(a, ca));
        CHECK(sum == Approx(volume(corners(b, cb))).epsilon(1e-12));
        total += sum;
    }
    CHECK(total == Approx(1).epsilon(1e-12));
}

TEST_CASE("an integer cell field takes the holding cell's value, never an average", "[transfer]") {
    // mat alternates 1, 2 along x in one region: the new cells' values are 1 or 2 and the old
    // cell's at their centroid, in either mode.
    VolumeMesh old_mesh = cube_grid(4, GridCells::hex);
    MeshField mat;
    for (CellId c : old_mesh.cell_ids()) mat.values.push_back(1 + int(4 * test::centroid(old_mesh, c)[0]) % 2);
    old_mesh.cell_fields["mat"] = mat;
    VolumeMesh new_mesh = cube_grid(5, GridCells::tet5, {}, jittered);
    const TransferReport r = transfer_fields(old_mesh, new_mesh, options(GENERATE(CellTransfer::average, CellTransfer::conservative)));
    CHECK(row(r, "mat", 1).integer);
    const MeshField& m = new_mesh.cell_fields.at("mat");
    for (CellId c : new_mesh.cell_ids()) {
        const double x = test::centroid(new_mesh, c)[0];
        CHECK(m.values[c.value] == 1 + int(std::clamp(4 * x, 0.0, 3.999)) % 2);
    }
}

TEST_CASE("NaN is carried and counted", "[transfer]") {
    // 2 x 2 x 2 hexes; the hex at the origin has no sig, its corner node no T.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    VolumeMesh old_mesh = cube_grid(2, GridCells::hex);
    old_mesh.node_fields["T"] = node_field(old_mesh, linear);
    old_mesh.node_fields["T"].values[0] = nan;
    old_mesh.cell_fields["sig"] = MeshField{1, {nan, 2, 3, 4, 5, 6, 7, 8}};
    VolumeMesh new_mesh = cube_grid(8, GridCells::tet5);
    const TransferReport r = transfer_fields(old_mesh, new_mesh);
    CHECK(row(r, "T", 1).nan_before == 1);
    CHECK(row(r, "T", 1).nan_after > 0);
    CHECK(row(r, "sig", 1).nan_before == 1);
    const MeshField& sig = new_mesh.cell_fields.at("sig");
    std::size_t nans = 0;
    for (CellId c : new_mesh.cell_ids()) {
        const Point p = test::centroid(new_mesh, c);
        const bool in_first = p[0] < 0.5 && p[1] < 0.5 && p[2] < 0.5;
        nans += std::isnan(sig.values[c.value]);
        if (!in_first) CHECK(!std::isnan(sig.values[c.value]));
    }
    CHECK(nans > 0);
    CHECK(row(r, "sig", 1).nan_after == nans);
    CHECK(new_mesh.node_fields.at("T").values[0] != new_mesh.node_fields.at("T").values[0]);
}

TEST_CASE("transfer refuses what it cannot carry, in one line", "[transfer][errors]") {
    VolumeMesh old_mesh = cube_grid(2, GridCells::hex, halves);
    old_mesh.node_fields["T"] = node_field(old_mesh, linear);
    SECTION("a field name that does not exist") {
        VolumeMesh new_mesh = cube_grid(3, GridCells::tet5, halves);
        CHECK_THROWS_WITH(transfer_fields(old_mesh, new_mesh, {.fields = {"T", "nosuch"}}), Catch::Contains("no field 'nosuch'"));
    }
    SECTION("a region tag the old mesh does not have") {
        VolumeMesh new_mesh = cube_grid(3, GridCells::tet5, [](const Point& c) { return c[0] < 0.5 ? 1 : 3; });
        CHECK_THROWS_WITH(transfer_fields(old_mesh, new_mesh), Catch::Contains("region tag 3"));
    }
    SECTION("a mesh of another body") {
        VolumeMesh new_mesh = cube_grid(3, GridCells::tet5, halves, [](const Point& p) { return Point{p[0] * 1.5, p[1], p[2]}; });
        CHECK_THROWS_WITH(transfer_fields(old_mesh, new_mesh), Catch::Contains("not of the old mesh's body") && Catch::Contains("node "));
    }
    SECTION("a field of the wrong size") {
        old_mesh.cell_fields["bad"] = MeshField{1, {1, 2}};
        VolumeMesh new_mesh = cube_grid(3, GridCells::tet5, halves);
        CHECK_THROWS_AS(transfer_fields(old_mesh, new_mesh), InvalidInput);
    }
}

TEST_CASE("the transfer gives the same values for any thread count", "[transfer][threads]") {
    VolumeMesh old_mesh = cube_grid(4, GridCells::hex, halves);
    old_mesh.node_fields["T"] = node_field(old_mesh, linear);
    MeshField sig;
    for (CellId c : old_mesh.cell_ids()) sig.values.push_back(100 * test::centroid(old_mesh, c)[0]);
    old_mesh.cell_fields["sig"] = sig;
    const CellTransfer mode = GENERATE(CellTransfer::average, CellTransfer::conservative);
    VolumeMesh one = cube_grid(10, GridCells::tet5, halves, jittered), two = one;
    transfer_fields(old_mesh, one, options(mode, 1));
    transfer_fields(old_mesh, two, options(mode, 2));
    CHECK(one.node_fields.at("T").values == two.node_fields.at("T").values);
    CHECK(one.cell_fields.at("sig").values == two.cell_fields.at("sig").values);
}
