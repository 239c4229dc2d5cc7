// surface_from_soup: welding, polygon triangulation (non-convex too), degenerate and duplicate
// removal, unused points, tags. Tiny soups built in code; expected values argued from geometry.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "meshbrep/errors.hpp"
#include "meshbrep/surface_from_soup.hpp"
#include "soup_builder.hpp"

using namespace meshbrep;
using meshbrep::test::make_soup;

namespace {

double tri_area_z(const SurfaceMesh& m, MeshFaceId f) {  // signed area of the xy projection
    const auto& t = m.triangles[f];
    const Point &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

double polygon_area_z(const std::vector<Point>& pts) {
    double a = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Point &p = pts[i], &q = pts[(i + 1) % pts.size()];
        a += p[0] * q[1] - q[0] * p[1];
    }
    return 0.5 * a;
}

// Point strictly inside (or on the boundary of) a simple polygon, by crossing number.
bool inside_polygon(const std::vector<Point>& poly, double x, double y) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Point &a = poly[i], &b = poly[j];
        if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
    }
    return in;
}

void check_exact_cover(const std::vector<Point>& poly) {
    std::vector<std::uint32_t> idx(poly.size());
    for (std::uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
    auto r = surface_from_soup(make_soup(poly, {idx}));
    REQUIRE(r.mesh.num_triangles() == poly.size() - 2);
    CHECK(r.report.nonsimple_polygons == 0);
    double sum = 0;
    for (std::uint32_t f = 0; f < r.mesh.num_triangles(); ++f) {
        double a = tri_area_z(r.mesh, MeshFaceId(f));
        CHECK(a > 0);  // same orientation as the polygon, none flipped
        sum += a;
        const auto& t = r.mesh.triangles[MeshFaceId(f)];
        double cx = 0, cy = 0;
        for (auto v : t) cx += r.mesh.points[v][0] / 3, cy += r.mesh.points[v][1] / 3;
        CHECK(inside_polygon(poly, cx, cy));  // no triangle outside
    }
    CHECK(sum == Approx(polygon_area_z(poly)).epsilon(1e-12));
}

}  // namespace

TEST_CASE("two triangles given by six corners weld into a 4-vertex square", "[soup]") {
    //  3---2
    //  | / |    triangles (0,1,2) and (0,2,3) with unshared corners
    //  0---1
    auto s = make_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {3, 4, 5}});
    auto r = surface_from_soup(s);
    CHECK(r.mesh.num_vertices() == 4);
    CHECK(r.mesh.num_triangles() == 2);
    CHECK(r.report.input_points == 6);
    CHECK(r.report.welded_points == 2);
    CHECK(r.report.triangles == 2);
    // Output follows input order: the first triangle keeps its corners 0,1,2.
    CHECK(r.mesh.triangles[MeshFaceId(0)] == std::array{MeshVertexId(0), MeshVertexId(1), MeshVertexId(2)});
    CHECK(r.mesh.triangles[MeshFaceId(1)] == std::array{MeshVertexId(0), MeshVertexId(2), MeshVertexId(3)});
    CHECK(r.triangle_polygon[MeshFaceId(1)] == PolygonId(1));
}

TEST_CASE("surface_from_soup on an rvalue empties the points only, with the same result", "[soup]") {
    // a quad and a duplicate triangle: the polygons and their tags must survive for conservation
    auto s = make_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {{0, 1, 2, 3}, {4, 5, 6}});
    s.polygon_tag.raw() = {7, 8};
    const SoupResult kept = surface_from_soup(s);
    PolygonSoup moved = s;
    const SoupResult freed = surface_from_soup(std::move(moved));
    CHECK(freed.mesh.points == kept.mesh.points);
    CHECK(freed.mesh.triangles == kept.mesh.triangles);
    CHECK(freed.mesh.surface_tag == kept.mesh.surface_tag);
    CHECK(freed.report.duplicate_merged == 1);
    CHECK(moved.points.empty());
    CHECK(moved.polygons.items() == s.polygons.items());
    CHECK(moved.polygon_tag == s.polygon_tag);
}

TEST_CASE("exact weld treats -0.0 and 0.0 as one coordinate, and nearly equal as distinct", "[soup]") {
    auto s = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.0, -0.0, 0}, {0, 1, 0}, {0, 0, 1e-300}},
                       {{0, 1, 2}, {3, 4, 5}});
    auto r = surface_from_soup(s);
    CHECK(r.report.welded_points == 2);  // -0.0 joins 0.0; 1e-300 stays apart
    CHECK(r.mesh.num_vertices() == 4);
}

TEST_CASE("tolerance weld joins points closer than tolerance x diagonal, deterministically", "[soup]") {
    // Unit square diagonal sqrt(2); tolerance 1e-6 -> eps ~ 1.4e-6. Corner 4 is 1e-7 off corner 0.
    auto s = make_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1e-7, 0, 0}, {1, 1, 1e-7}},
                       {{0, 1, 2}, {4, 5, 3}});
    auto exact = surface_from_soup(s);
    CHECK(exact.mesh.num_vertices() == 6);
    auto r = surface_from_soup(s, {.tolerance = 1e-6});
    CHECK(r.report.welded_points == 2);
    REQUIRE(r.mesh.num_vertices() == 4);
    CHECK(r.mesh.points[MeshVertexId(0)] == Point{0, 0, 0});  // the first occurrence represents
    CHECK(r.mesh.triangles[MeshFaceId(1)] == std::array{MeshVertexId(0), MeshVertexId(2), MeshVertexId(3)});
}

TEST_CASE("degenerate triangles are dropped and counted: repeated corner and zero area", "[soup]") {
    auto s = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {0, 0, 0}},
                       {{0, 1, 2}, {0, 1, 4}, {0, 1, 3}});  // (0,1,4): 4 welds onto 0; (0,1,3): collinear
    auto r = surface_from_soup(s);
    CHECK(r.mesh.num_triangles() == 1);
    CHECK(r.report.degenerate_dropped == 2);
    CHECK(r.report.unused_points == 1);  // point (2,0,0) only in the collinear triangle
    CHECK(r.mesh.num_vertices() == 3);
}

TEST_CASE("duplicate triangles in either orientation are merged, keeping the first", "[soup]") {
    auto s = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {2, 1, 0}, {1, 2, 0}});
    auto r = surface_from_soup(s);
    REQUIRE(r.mesh.num_triangles() == 1);
    CHECK(r.report.duplicate_merged == 2);
    CHECK(r.mesh.triangles[MeshFaceId(0)] == std::array{MeshVertexId(0), MeshVertexId(1), MeshVertexId(2)});
}

TEST_CASE("duplicates around a vertex of many triangles: each first copy kept, in input order", "[soup]") {
    // A fan of 60 triangles (apex, r_k, r_k+1) around the apex, point 0, the smallest corner of
    // every one of them (so all 60 + copies share one bucket, more than a short sort takes). Every
    // third fan triangle comes again later, in reverse orientation, and triangle 7 twice more.
    // Tags record the input polygon, so the kept ones can be named.
    constexpr std::uint32_t kFan = 60;
    std::vector<Point> pts{{0, 0, 0}};
    for (std::uint32_t k = 0; k <= kFan; ++k) {
        const double a = 0.05 * k;
        pts.push_back({std::cos(a), std::sin(a), 0.1 * k});
    }
    std::vector<std::vector<std::uint32_t>> polys;
    std::vector<Tag> tags;
    for (std::uint32_t k = 0; k < kFan; ++k) polys.push_back({0, k + 1, k + 2}), tags.push_back(Tag(k));
    std::uint32_t copies = 0;
    for (std::uint32_t k = 0; k < kFan; k += 3) polys.push_back({k + 2, k + 1, 0}), tags.push_back(Tag(1000 + k)), ++copies;
    polys.push_back({8, 0, 9}), tags.push_back(Tag(2000));  // triangle 7 rotated
    polys.push_back({9, 0, 8}), tags.push_back(Tag(2001));  // and reversed
    copies += 2;
    auto r = surface_from_soup(make_soup(pts, polys, tags));
    CHECK(r.report.duplicate_merged == copies);
    REQUIRE(r.mesh.num_triangles() == kFan);
    for (std::uint32_t k = 0; k < kFan; ++k) {
        CHECK(r.mesh.surface_tag[MeshFaceId(k)] == Tag(k));
        CHECK(r.mesh.triangles[MeshFaceId(k)] == std::array{MeshVertexId(0), MeshVertexId(k + 1), MeshVertexId(k + 2)});
    }
}

TEST_CASE("points referenced by no polygon are removed and counted", "[soup]") {
    auto s = make_soup({{5, 5, 5}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {7, 7, 7}}, {{1, 2, 3}});
    auto r = surface_from_soup(s);
    CHECK(r.report.unused_points == 2);
    CHECK(r.mesh.num_vertices() == 3);
    CHECK(r.mesh.points[MeshVertexId(0)] == Point{0, 0, 0});
}

TEST_CASE("polygon tags become surface tags with their names", "[soup]") {
    // a quad (tag 7) and a triangle (tag 9)
    auto s = make_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2, 3}, {0, 4, 1}}, {7, 9});
    s.tag_names[7] = "bottom";
    auto r = surface_from_soup(s);
    REQUIRE(r.mesh.num_triangles() == 3);
    REQUIRE(r.mesh.has_surface_tags());
    CHECK(r.mesh.surface_tag[MeshFaceId(0)] == 7);
    CHECK(r.mesh.surface_tag[MeshFaceId(1)] == 7);
    CHECK(r.mesh.surface_tag[MeshFaceId(2)] == 9);
    CHECK(r.mesh.tag_names.at(7) == "bottom");
    CHECK(r.triangle_polygon[MeshFaceId(2)] == PolygonId(1));
}

TEST_CASE("a non-convex quad (dart) is split along its inner diagonal", "[soup][triangulate]") {
    //  2
    //  | .          reflex corner 1 at (0.5,0.5): diagonal 0-2 leaves the quad, 1-3 is inside;
    //  |  1         area = 1 (shoelace)
    //  |    .
    //  3-----0
    std::vector<Point> dart = {{2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}, {0, 0, 0}};
    CHECK(polygon_area_z(dart) == 1);
    check_exact_cover(dart);
}

TEST_CASE("an L-shaped hexagon triangulates into 4 triangles covering exactly its area", "[soup][triangulate]") {
    //  5--4
    //  |  |
    //  |  3-----2
    //  |        |
    //  0--------1      area = 2x1 + 1x1 = 3
    std::vector<Point> L = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
    check_exact_cover(L);
    CHECK(polygon_area_z(L) == 3);
}

TEST_CASE("a five-pointed star (10-gon) triangulates into 8 triangles covering exactly its area", "[soup][triangulate]") {
    std::vector<Point> star;
    for (int i = 0; i < 10; ++i) {
        double r = i % 2 ? 0.4 : 1.0, a = M_PI / 2 + i * M_PI / 5;
        star.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
    check_exact_cover(star);
}

TEST_CASE("a tilted non-planar polygon uses its Newell plane; orientation kept", "[soup][triangulate]") {
    // L-hexagon lifted onto the plane z = x + y (normal (-1,-1,1)), listed clockwise seen from +z
    // would flip; here ccw, so every triangle normal has a positive z component.
    std::vector<Point> L = {{0, 0, 0}, {2, 0, 2}, {2, 1, 3}, {1, 1, 2}, {1, 2, 3}, {0, 2, 2}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 3, 4, 5};
    auto r = surface_from_soup(make_soup(L, {idx}));
    REQUIRE(r.mesh.num_triangles() == 4);
    double sum = 0;
    for (std::uint32_t f = 0; f < 4; ++f) {
        double a = tri_area_z(r.mesh, MeshFaceId(f));
        CHECK(a > 0);
        sum += a;
    }
    CHECK(sum == Approx(3));
}

TEST_CASE("a self-intersecting polygon is triangulated as a fan and reported", "[soup][triangulate]") {
    // bow tie 0-1-2-3 with crossing edges 1-2 and 3-0
    auto s = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 1}}, {{0, 1, 2, 3}, {0, 1, 4}});
    auto r = surface_from_soup(s);
    CHECK(r.report.nonsimple_polygons == 1);
    REQUIRE(r.report.nonsimple_polygon_ids.size() == 1);
    CHECK(r.report.nonsimple_polygon_ids[0] == PolygonId(0));
    CHECK(r.mesh.num_triangles() == 3);  // never silently dropped
}

TEST_CASE("a polygon with a corner repeated after welding loses the repeat", "[soup]") {
    // square 0,1,2,3 given with corner 1 twice (and a copy of it, index 4)
    auto s = make_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 0}}, {{0, 1, 4, 2, 3}});
    auto r = surface_from_soup(s);
    CHECK(r.mesh.num_triangles() == 2);
    // as a pentagon it is 3 triangles; the one between the two copies of corner 1 has zero area
    // (counted, so that input = kept + dropped)
    CHECK(r.report.degenerate_dropped == 1);
    CHECK(r.report.input_triangles == 3);
    CHECK(r.report.nonsimple_polygons == 0);
}

TEST_CASE("bad soups are rejected: index out of range, bad tolerance", "[soup]") {
    auto s = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 3}});
    CHECK_THROWS_AS(surface_from_soup(s), InvalidInput);
    auto ok = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
    CHECK_THROWS_AS(surface_from_soup(ok, {.tolerance = -1}), InvalidInput);
    CHECK_THROWS_AS(surface_from_soup(ok, {.tolerance = NAN}), InvalidInput);
}

TEST_CASE("exact weld of a large grid soup is fast and exact", "[soup][speed]") {
    // n x n grid of unit squares, each as two triangles with private corners: (n+1)^2 vertices.
    const std::uint32_t n = 300;
    PolygonSoup s;
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < n; ++j) {
            double x = i, y = j;
            Point a{x, y, 0}, b{x + 1, y, 0}, c{x + 1, y + 1, 0}, d{x, y + 1, 0};
            for (const auto& tri : {std::array{a, b, c}, std::array{a, c, d}}) {
                for (const auto& p : tri) {
                    s.polygons.push_item(s.points.next_id());
                    s.points.push_back(p);
                }
                s.polygons.close_row();
            }
        }
    auto r = surface_from_soup(s);
    CHECK(r.mesh.num_vertices() == (n + 1) * (n + 1));
    CHECK(r.mesh.num_triangles() == 2 * n * n);
    auto rt = surface_from_soup(s, {.tolerance = 1e-9});
    CHECK(rt.mesh.num_vertices() == (n + 1) * (n + 1));
    CHECK(rt.mesh.triangles == r.mesh.triangles);
}

TEST_CASE("the exact weld on 2..4 threads gives the one-thread result", "[soup]") {
    // 600,000 corners drawn from 40,000 grid points (so about 15 copies each, in random order),
    // some with -0.0 for 0.0: big enough that the threaded weld runs in 3 chunks of corners (at
    // least 65,536 each) and its triangle pass in 3 chunks of triangles. Every 1000th triangle
    // repeats a corner (degenerate), every 997th repeats one 500 before it, reversed (a duplicate):
    // both in every chunk.
    PolygonSoup soup;
    std::uint64_t x = 88172645463325252ULL;
    auto next = [&] { return x ^= x << 13, x ^= x >> 7, x ^= x << 17, x; };
    constexpr std::uint32_t n = 600'000;
    for (std::uint32_t i = 0; i < n; ++i) {
        const auto k = next() % 40'000;
        double p[3] = {double(k % 40), double(k / 40 % 40), double(k / 1600)};
        for (double& c : p)
            if (c == 0 && next() % 2) c = -0.0;
        soup.points.push_back({p[0], p[1], p[2]});
    }
    auto& pts = soup.points;
    auto at = [](std::uint32_t i) { return MeshVertexId(i); };
    for (std::uint32_t t = 0; t < n / 3; ++t) {
        if (t % 1000 == 999) pts[at(3 * t + 1)] = pts[at(3 * t)];
        if (t % 997 == 996)
            for (std::uint32_t c = 0; c < 3; ++c) pts[at(3 * t + c)] = pts[at(3 * (t - 500) + 2 - c)];
    }
    for (std::uint32_t i = 0; i + 2 < n; i += 3)
        soup.polygons.push_row(std::vector<MeshVertexId>{MeshVertexId(i), MeshVertexId(i + 1), MeshVertexId(i + 2)});
    const SoupResult one = surface_from_soup(soup, {.tolerance = 0, .threads = 1});
    CHECK(one.report.welded_points > 550'000);
    CHECK(one.report.degenerate_dropped >= 200);
    CHECK(one.report.duplicate_merged >= 200);
    for (unsigned threads : {2u, 3u, 4u}) {
        const SoupResult many = surface_from_soup(soup, {.tolerance = 0, .threads = threads});
        CHECK(many.mesh.points == one.mesh.points);
        CHECK(many.mesh.triangles == one.mesh.triangles);
        CHECK(many.triangle_polygon == one.triangle_polygon);
        CHECK(many.report.welded_points == one.report.welded_points);
        CHECK(many.report.degenerate_dropped == one.report.degenerate_dropped);
        CHECK(many.report.duplicate_merged == one.report.duplicate_merged);
    }
}

TEST_CASE("the weld's hash tables grow past their first size and keep every point", "[soup]") {
    // 240,000 corners, each a new point except every 8th, which repeats a random earlier one: about
    // 210,000 distinct points, more than the first table size of the one-thread weld (it doubles
    // twice) and of each thread's table. The reference is a std::map over the coordinates.
    PolygonSoup soup;
    std::uint64_t x = 0x243f6a8885a308d3ULL;
    auto next = [&] { return x ^= x << 13, x ^= x >> 7, x ^= x << 17, x; };
    std::map<std::array<double, 3>, std::uint32_t> first;
    std::size_t repeats = 0;
    for (std::uint32_t i = 0; i < 240'000; ++i) {
        Point p;
        if (i % 8 == 7) {
            p = soup.points[MeshVertexId(static_cast<std::uint32_t>(next() % i))];
        } else {
            p = {double(next() % 1'000'003), double(next() % 999'983), double(i)};  // z = i: new
        }
        repeats += !first.emplace(std::array<double, 3>{p[0], p[1], p[2]}, i).second;
        soup.points.push_back(p);
    }
    for (std::uint32_t i = 0; i + 2 < 240'000; i += 3)
        soup.polygons.push_row(std::vector<MeshVertexId>{MeshVertexId(i), MeshVertexId(i + 1), MeshVertexId(i + 2)});
    const SoupResult one = surface_from_soup(soup, {.tolerance = 0, .threads = 1});
    CHECK(one.report.welded_points == repeats);
    CHECK(one.mesh.num_vertices() + one.report.unused_points == first.size());
    // every kept triangle has its polygon's corners, in its polygon's order
    bool corners_kept = true;
    for (std::uint32_t t = 0; t < one.mesh.num_triangles(); ++t) {
        const auto& tri = one.mesh.triangles[MeshFaceId(t)];
        const auto row = soup.polygons[one.triangle_polygon[MeshFaceId(t)]];
        for (int k = 0; k < 3; ++k) corners_kept &= one.mesh.points[tri[k]] == soup.points[row[k]];
    }
    CHECK(corners_kept);
    for (unsigned threads : {2u, 3u}) {
        const SoupResult many = surface_from_soup(soup, {.tolerance = 0, .threads = threads});
        CHECK(many.mesh.points == one.mesh.points);
        CHECK(many.mesh.triangles == one.mesh.triangles);
        CHECK(many.report.welded_points == repeats);
    }
}
