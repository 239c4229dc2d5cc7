// Morton order of a polygon soup (spatial_order.hpp) and extract with TriangleOrder::morton: codes and
// orders worked out by hand, the radix sort against a comparison sort, and the BRep of a reordered
// soup against the input order's (the same TFs, TEs and counts; ids mapped back).
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/spatial_order.hpp"
#include "robust_support.hpp"
#include "soup_builder.hpp"
#include "test_support.hpp"
#include "test_volume_meshes.hpp"

using namespace meshbrep;
using meshbrep::test::make_soup;

namespace {

// A triangle with private corners around centroid C (an STL facet).
void add_facet(PolygonSoup& s, Point c) {
    for (const Point d : {Point{-0.1, -0.1, 0}, Point{0.2, -0.1, 0}, Point{-0.1, 0.2, 0}}) {
        s.polygons.push_item(s.points.next_id());
        s.points.push_back({c[0] + d[0], c[1] + d[1], c[2] + d[2]});
    }
    s.polygons.close_row();
}

std::vector<std::uint32_t> values(const std::vector<PolygonId>& order) {
    std::vector<std::uint32_t> v;
    for (PolygonId p : order) v.push_back(p.value);
    return v;
}

// The corners of MF f as a set of coordinates, and those of polygon p of the soup.
std::set<Point> corners(const SurfaceMesh& m, MeshFaceId f) {
    return {m.points[m.triangles[f][0]], m.points[m.triangles[f][1]], m.points[m.triangles[f][2]]};
}

}  // namespace

TEST_CASE("morton_code interleaves x, y, z bits from bit 0", "[order]") {
    CHECK(morton_code(0, 0, 0) == 0);
    CHECK(morton_code(1, 0, 0) == 1);
    CHECK(morton_code(0, 1, 0) == 2);
    CHECK(morton_code(0, 0, 1) == 4);
    CHECK(morton_code(2, 0, 0) == 8);       // bit 1 of x -> bit 3
    // x = 0b11, y = 0b01, z = 0b10: bit 0 of each gives zyx = 011, bit 1 gives 101
    CHECK(morton_code(3, 1, 2) == 0b101'011);
    CHECK(morton_code((1u << 21) - 1, 0, 0) == 0x1249249249249249ULL);
    CHECK(morton_code(0, (1u << 21) - 1, 0) == 0x2492492492492492ULL);
    CHECK(morton_code(0, 0, (1u << 21) - 1) == 0x4924924924924924ULL);
    CHECK(morton_code(1u << 21, 0, 0) == 0);  // only the 21 low bits count
}

TEST_CASE("morton_polygon_order sorts centroids along the Z curve, ties in input order", "[order]") {
    // Centroids at the corners of the unit square (the box of the centroids: the grid spans it):
    // (0,0) has code 0, (1,0) x bits only, (0,1) y bits only, (1,1) both. Polygon 4 ties with 1.
    PolygonSoup s;
    for (const Point c : {Point{1, 1, 0}, Point{0, 0, 0}, Point{1, 0, 0}, Point{0, 1, 0}, Point{0, 0, 0}}) add_facet(s, c);
    CHECK(values(morton_polygon_order(s)) == std::vector<std::uint32_t>{1, 4, 2, 3, 0});
    // The centroid is the mean of all corners, for any polygon size.
    PolygonSoup q = make_soup({{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}, {3, 0, 0}, {4, 0, 0}, {4, 1, 0}},
                              {{0, 1, 2, 3}, {4, 5, 6}});  // centroids (2, 2) and (11/3, 1/3)
    // box: x 2..11/3, y 1/3..2 (sides 5/3 each; two polygons: a 2-bit grid, 0..3): the square at grid (0, 3) has y bits
    // only, the triangle at (3, 0) (or (2, 0), rounded) x bits only, the smaller code
    CHECK(values(morton_polygon_order(q)) == std::vector<std::uint32_t>{1, 0});
    CHECK(morton_polygon_order(PolygonSoup{}).empty());
    // every centroid the same: no digit moves anything, the input order stands
    PolygonSoup same;
    for (int i = 0; i < 5; ++i) add_facet(same, {1, 2, 3});
    CHECK(values(morton_polygon_order(same)) == std::vector<std::uint32_t>{0, 1, 2, 3, 4});
}

TEST_CASE("morton_grid_bits: ceil(log2(n) / 2) + 1 bits per axis, 2 to 10", "[order]") {
    // n: ceil(log2 n) -> bits
    CHECK(morton_grid_bits(0) == 2);
    CHECK(morton_grid_bits(1) == 2);          // 0 -> 1, at least 2
    CHECK(morton_grid_bits(5) == 3);          // 3 -> 2 + 1
    CHECK(morton_grid_bits(9444) == 8);       // 14 -> 7 + 1 (the bench's 10k part)
    CHECK(morton_grid_bits(65536) == 9);      // 16 -> 8 + 1
    CHECK(morton_grid_bits(65537) == 10);     // 17 -> 9 + 1
    CHECK(morton_grid_bits(262144) == 10);    // 18 -> 9 + 1, the last size below the cap
    CHECK(morton_grid_bits(262145) == 10);    // 19 -> 10 + 1, capped at 10 (30-bit codes)
    CHECK(morton_grid_bits(3283410) == 10);   // 22 -> 12, capped (the 3.3M part)
    CHECK(morton_grid_bits(std::size_t(1) << 62) == 10);
}

TEST_CASE("morton_polygon_order past 2^16 polygons (radix sort) equals a comparison sort of the codes", "[order]") {
    // 150,000 facets whose centroids fall on a coarse 23^3 lattice: many exact ties.
    std::mt19937 rng(7);
    PolygonSoup s;
    for (int i = 0; i < 150000; ++i) add_facet(s, {double(rng() % 23), double(rng() % 23), double(rng() % 23)});
    const std::vector<PolygonId> order = morton_polygon_order(s);
    // the reference: codes from the centroids as the header defines them (150,000 polygons: 2^18
    // is the next power of two, so ceil(18 / 2) + 1 = 10 bits per axis), then (code, index)
    REQUIRE(morton_grid_bits(150000) == 10);
    const std::size_t n = s.polygons.size();
    std::vector<Point> cen(n);
    Point lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (std::uint32_t p = 0; p < n; ++p) {
        Point c{0, 0, 0};
        for (MeshVertexId v : s.polygons[PolygonId(p)])
            for (int a = 0; a < 3; ++a) c[a] += s.points[v][a];
        for (int a = 0; a < 3; ++a) c[a] /= 3, lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
        cen[p] = c;
    }
    const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    std::vector<std::pair<std::uint64_t, std::uint32_t>> ref(n);
    for (std::uint32_t p = 0; p < n; ++p) {
        std::uint32_t q[3];
        for (int a = 0; a < 3; ++a) q[a] = static_cast<std::uint32_t>((cen[p][a] - lo[a]) * (((1u << 10) - 1) / side));
        ref[p] = {morton_code(q[0], q[1], q[2]), p};
    }
    std::sort(ref.begin(), ref.end());
    REQUIRE(order.size() == n);
    std::size_t same = 0;
    for (std::size_t i = 0; i < n; ++i) same += order[i].value == ref[i].second;
    CHECK(same == n);
}

TEST_CASE("reorder_polygons renumbers points by first use, unused ones last, tags along", "[order]") {
    const Point A{0, 0, 0}, B{1, 0, 0}, C{0, 1, 0}, D{1, 1, 0}, E{5, 5, 5};
    PolygonSoup s = make_soup({A, B, C, D, E}, {{0, 1, 2}, {3, 2, 1}}, {7, 8});
    s.tag_names = {{7, "seven"}};
    const PolygonSoup r = reorder_polygons(s, {PolygonId(1), PolygonId(0)});
    // polygon 1 first: D C B become 0 1 2; then polygon 0: A is new (3), B and C are known; E unused
    CHECK(r.points.raw() == std::vector<Point>{D, C, B, A, E});
    REQUIRE(r.polygons.size() == 2);
    CHECK(std::vector<MeshVertexId>(r.polygons[PolygonId(0)].begin(), r.polygons[PolygonId(0)].end()) ==
          std::vector<MeshVertexId>{MeshVertexId(0), MeshVertexId(1), MeshVertexId(2)});
    CHECK(std::vector<MeshVertexId>(r.polygons[PolygonId(1)].begin(), r.polygons[PolygonId(1)].end()) ==
          std::vector<MeshVertexId>{MeshVertexId(3), MeshVertexId(2), MeshVertexId(1)});
    CHECK(r.polygon_tag.raw() == std::vector<Tag>{8, 7});
    CHECK(r.tag_names == s.tag_names);
    PolygonSoup owned = s;
    const PolygonSoup r2 = reorder_polygons(owned, {PolygonId(1), PolygonId(0)}, &owned.points);
    CHECK(owned.points.empty());
    CHECK(r2.points.raw() == r.points.raw());
}

TEST_CASE("extract in Morton order: the same BRep as in input order, ids mapped back", "[order][extract]") {
    // An unwelded, scrambled torus and box (STL-like: private corners, triangles in random order).
    for (const SurfaceMesh& shape : {meshbrep::test::torus(24, 12), meshbrep::test::box(3, 2, 2)}) {
        const SurfaceMesh mixed = meshbrep::test::scramble(shape, 11, true, true, false).mesh;
        const PolygonSoup soup = meshbrep::test::unwelded_soup_of(mixed);
        ExtractOptions in;
        in.order = TriangleOrder::input;
        const ExtractResult a = extract_soup(soup, in);
        ExtractOptions o;
        o.order = TriangleOrder::morton;
        const ExtractResult b = extract_soup(soup, o);
        CHECK(a.order == TriangleOrder::input);
        CHECK(b.order == TriangleOrder::morton);
        // the default (automatic) is Morton order for a soup
        const ExtractResult dflt = extract_soup(soup);
        CHECK(dflt.order == TriangleOrder::morton);
        CHECK(dflt.triangle_polygon == b.triangle_polygon);
        CHECK(dflt.brep.mesh.triangles == b.brep.mesh.triangles);
        REQUIRE(a.verify.ok());
        REQUIRE(b.verify.ok());
        CHECK(summary(a.brep) == summary(b.brep));
        CHECK(meshbrep::test::partition(a.brep) == meshbrep::test::partition(b.brep));
        CHECK(meshbrep::test::edge_partition(a.brep) == meshbrep::test::edge_partition(b.brep));
        std::multiset<long long> ea, eb;
        for (const ShellCheck& c : a.brep.shell_checks) ea.insert(c.euler);
        for (const ShellCheck& c : b.brep.shell_checks) eb.insert(c.euler);
        CHECK(ea == eb);
        // input order: MF i is polygon i; Morton: a permutation, each MF with its polygon's corners
        const std::uint32_t nf = static_cast<std::uint32_t>(mixed.num_triangles());
        REQUIRE(a.triangle_polygon.size() == nf);
        REQUIRE(b.triangle_polygon.size() == nf);
        std::vector<int> seen(nf, 0);
        bool moved = false;
        for (std::uint32_t f = 0; f < nf; ++f) {
            CHECK(a.triangle_polygon[MeshFaceId(f)] == PolygonId(f));
            const PolygonId p = b.triangle_polygon[MeshFaceId(f)];
            REQUIRE(p.value < nf);
            ++seen[p.value];
            moved = moved || p.value != f;
            std::set<Point> want;
            for (MeshVertexId v : soup.polygons[p]) want.insert(soup.points[v]);
            CHECK(corners(b.brep.mesh, MeshFaceId(f)) == want);
        }
        CHECK(std::count(seen.begin(), seen.end(), 1) == nf);
        CHECK(moved);
        // the rvalue overload (points freed once reordered) gives the same
        PolygonSoup owned = soup;
        const ExtractResult c = extract_soup(std::move(owned), o);
        CHECK(c.brep.mesh.triangles == b.brep.mesh.triangles);
        CHECK(c.triangle_polygon == b.triangle_polygon);
        CHECK(c.notes == b.notes);
        // any thread count
        o.threads = 2;
        const ExtractResult d = extract_soup(soup, o);
        CHECK(d.brep.mesh.triangles == b.brep.mesh.triangles);
        CHECK(d.brep.mesh_face_face == b.brep.mesh_face_face);
    }
}

TEST_CASE("extract in Morton order: notes and errors name the input's polygons and corners", "[order][extract]") {
    ExtractOptions o;
    o.order = TriangleOrder::morton;
    // Input: a triangle, then a bow tie (not simple: fanned and reported). The bow tie's centroid
    // (0.5, 0.5, 0) has the smaller code in the centroids' box, so it comes first in Morton order.
    const PolygonSoup s = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 1}}, {{0, 1, 4}, {0, 1, 2, 3}});
    REQUIRE(values(morton_polygon_order(s)) == std::vector<std::uint32_t>{1, 0});
    const ExtractResult r = extract_soup(s, o);
    bool named = false;
    for (const std::string& n : r.notes) named = named || n.find("not simple") != std::string::npos && n.ends_with("polygons 1");
    CHECK(named);
    CHECK(r.triangle_polygon.raw() == std::vector<PolygonId>{PolygonId(1), PolygonId(1), PolygonId(0)});
    // a corner out of range: the error names the input's corner, as in input order
    const PolygonSoup bad = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {2, 1, 3}});
    std::string input_error, morton_error;
    try { extract_soup(bad); } catch (const InvalidInput& e) { input_error = e.what(); }
    try { extract_soup(bad, o); } catch (const InvalidInput& e) { morton_error = e.what(); }
    CHECK(input_error == "polygon soup: corner 5 refers to point 3 of 3");
    CHECK(morton_error == input_error);
    // dropped triangles are counted the same in both orders
    PolygonSoup dup = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 2, 0}}, {{0, 1, 2}, {0, 2, 1}, {0, 1, 3}, {3, 3, 1}});
    ExtractOptions in;
    in.order = TriangleOrder::input;
    const ExtractResult di = extract_soup(dup, in), dm = extract_soup(dup, o);
    CHECK(di.conservation.duplicate == 1);
    CHECK(dm.conservation.duplicate == 1);
    CHECK(di.conservation.degenerate == dm.conservation.degenerate);
    CHECK(dm.verify.ok());
}

TEST_CASE("Morton order on a surface or volume mesh is noted, not silently ignored", "[order][extract]") {
    ExtractOptions o;
    o.order = TriangleOrder::morton;
    const ExtractResult s = extract_surface(meshbrep::test::cube(), o);
    CHECK(std::count(s.notes.begin(), s.notes.end(),
                     "order: Morton order is for polygon input; a surface mesh keeps its triangles' order") == 1);
    CHECK(s.brep.mesh.triangles == extract_surface(meshbrep::test::cube()).brep.mesh.triangles);
    CHECK(s.triangle_polygon.empty());
    const VolumeMesh m = ::test::tet_block({2, 1, 1}, [](int i, int, int) { return Tag(1 + i); });
    const ExtractResult v = extract_volume(m, o);
    CHECK(std::count(v.notes.begin(), v.notes.end(),
                     "order: Morton order is for polygon input; a volume mesh's boundary keeps its cells' order") == 1);
    CHECK(v.brep.mesh.triangles == extract_volume(m).brep.mesh.triangles);
    // the default (automatic) keeps a surface or volume mesh's order without a note
    for (const ExtractResult& r : {extract_surface(meshbrep::test::cube()), extract_volume(m)}) {
        CHECK(r.order == TriangleOrder::input);
        CHECK(std::none_of(r.notes.begin(), r.notes.end(), [](const std::string& n) { return n.starts_with("order:"); }));
    }
}

TEST_CASE("surface_from_soup in an order: the mesh of the reordered soup, with the input's polygon ids", "[order][soup]") {
    // STL layout (welded through the order, on 1 and 2 threads: 450k corners split) and a soup
    // with shared corners and a bow tie (welded from a reordered copy)
    std::mt19937 rng(3);
    PolygonSoup stl;
    for (int i = 0; i < 150000; ++i) add_facet(stl, {double(rng() % 97), double(rng() % 97), double(rng() % 5)});
    REQUIRE(has_stl_layout(stl));
    const PolygonSoup shared = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 1}, {3, 3, 3}},
                                         {{0, 1, 4}, {0, 1, 2, 3}, {1, 3, 4}}, {5, 6, 7});
    CHECK_FALSE(has_stl_layout(shared));
    for (const PolygonSoup* s : {static_cast<const PolygonSoup*>(&stl), &shared}) {
        const std::vector<PolygonId> order = morton_polygon_order(*s);
        for (unsigned threads : {1u, 2u}) {
            const SoupResult want = surface_from_soup(reorder_polygons(*s, order), {.threads = threads});
            const SoupResult got = surface_from_soup(*s, {.threads = threads}, order);
            CHECK(got.mesh.points == want.mesh.points);
            CHECK(got.mesh.triangles == want.mesh.triangles);
            CHECK(got.mesh.surface_tag == want.mesh.surface_tag);
            REQUIRE(got.triangle_polygon.size() == want.triangle_polygon.size());
            bool mapped = true;
            for (std::size_t i = 0; i < got.triangle_polygon.size(); ++i) {
                const MeshFaceId f(static_cast<std::uint32_t>(i));
                mapped = mapped && got.triangle_polygon[f] == order[want.triangle_polygon[f].value];
            }
            CHECK(mapped);
            CHECK(got.report.welded_points == want.report.welded_points);
            CHECK(got.report.unused_points == want.report.unused_points);
            CHECK(got.report.nonsimple_polygons == want.report.nonsimple_polygons);
            PolygonSoup owned = *s;
            const SoupResult moved = surface_from_soup(std::move(owned), {.threads = threads}, order);
            CHECK(owned.points.empty());
            CHECK(moved.mesh.triangles == got.mesh.triangles);
        }
    }
    // the bow tie (input polygon 1) is reported by its input id
    const SoupResult b = surface_from_soup(shared, {}, morton_polygon_order(shared));
    REQUIRE(b.report.nonsimple_polygon_ids.size() == 1);
    CHECK(b.report.nonsimple_polygon_ids[0] == PolygonId(1));
    // an order that is not a permutation of the polygons, named by its position
    auto error = [](auto f) {
        try { f(); } catch (const InvalidInput& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    CHECK(error([&] { surface_from_soup(shared, {}, {PolygonId(0), PolygonId(0), PolygonId(1)}); }) ==
          "polygon order: position 1 names polygon 0, named before");
    CHECK(error([&] { surface_from_soup(shared, {}, {PolygonId(0), PolygonId(1)}); }) == "polygon order of 2 for 3 polygons");
    CHECK(error([&] { reorder_polygons(shared, {PolygonId(0), PolygonId(1), PolygonId(3)}); }) ==
          "polygon order: position 2 names polygon 3 of 3");
    // a bad corner: the input's corner named before anything is reordered
    const PolygonSoup bad = make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {2, 1, 3}});
    const std::string want = "polygon soup: corner 5 refers to point 3 of 3";
    CHECK(error([&] { morton_polygon_order(bad); }) == want);
    CHECK(error([&] { reorder_polygons(bad, {PolygonId(1), PolygonId(0)}); }) == want);
    CHECK(error([&] { surface_from_soup(bad, {}, {PolygonId(1), PolygonId(0)}); }) == want);
}

TEST_CASE("order names: auto, input and morton, anything else an error", "[order]") {
    CHECK(triangle_order("input") == TriangleOrder::input);
    CHECK(triangle_order("morton") == TriangleOrder::morton);
    CHECK(triangle_order("auto") == TriangleOrder::automatic);
    CHECK(std::string(order_name(TriangleOrder::automatic)) == "auto");
    CHECK(polygon_order(TriangleOrder::automatic) == TriangleOrder::morton);
    CHECK(polygon_order(TriangleOrder::input) == TriangleOrder::input);
    CHECK(ExtractOptions{}.order == TriangleOrder::automatic);
    CHECK(std::string(order_name(TriangleOrder::morton)) == "morton");
    CHECK(std::string(order_name(TriangleOrder::input)) == "input");
    CHECK_THROWS_AS(triangle_order("hilbert"), InvalidInput);
}
