// Property tests of the surface path on hostile but readable topology: random soups,
// non-manifold vertices and edges, duplicated, zero-area and sliver triangles, nearly coplanar
// fans, a Klein bottle, a single triangle, unwelded and far-away or tiny surfaces. Fixed seeds;
// every case must give a verified BRep (conservation included) or a clear InvalidInput.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "meshbrep/read.hpp"
#include "meshbrep/surface_from_soup.hpp"
#include "robust_support.hpp"
#include "util/vec3.hpp"

using namespace meshbrep;
using namespace meshbrep::test;

namespace {

constexpr double pi = std::numbers::pi;

using Tris = std::vector<std::array<std::uint32_t, 3>>;

double det3(const Point& a, const Point& b, const Point& c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// The four outward triangles of tet p[a] p[b] p[c] p[d] (any corner order).
void add_tet(const std::vector<Point>& p, Tris& t, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    if (det3(sub(p[b], p[a]), sub(p[c], p[a]), sub(p[d], p[a])) < 0) std::swap(c, d);
    // positive a b c d: outward faces a c b, a b d, a d c, b c d
    t.push_back({a, c, b});
    t.push_back({a, b, d});
    t.push_back({a, d, c});
    t.push_back({b, c, d});
}

// K tets around the common edge A = (0,0,0), B = (0,0,1): tet i has its other corners on the circle
// z = 0.5 at angles i (SPAN + GAP) and that + SPAN (K (SPAN + GAP) < 2 pi: disjoint but for AB, which
// then has 2K triangles; neighbouring tets' faces at AB are GAP apart). Each tet's volume is
// sin(SPAN) / 6 (det of B - A, C - A, D - A).
//
//        C1  D1            top view: the wedges fan around AB (a point in the middle)
//          \ |  / C0
//           \| /
//    C2 ---- AB ---- D0
SurfaceMesh tets_around_edge(int k, double span, double gap = 0.3) {
    std::vector<Point> p{{0, 0, 0}, {0, 0, 1}};
    Tris t;
    for (int i = 0; i < k; ++i) {
        const double a = i * (span + gap);
        p.push_back({std::cos(a), std::sin(a), 0.5});
        p.push_back({std::cos(a + span), std::sin(a + span), 0.5});
        add_tet(p, t, 0, 1, std::uint32_t(p.size() - 2), std::uint32_t(p.size() - 1));
    }
    return make_mesh(p, t);
}

// K open triangles (pages) A B C_i around the edge AB, C_i at angle ANGLE(i) on the circle z = 0.5.
template <class Angle>
SurfaceMesh book(int k, Angle angle) {
    std::vector<Point> p{{0, 0, 0}, {0, 0, 1}};
    Tris t;
    for (int i = 0; i < k; ++i) {
        p.push_back({std::cos(angle(i)), std::sin(angle(i)), 0.5});
        t.push_back({0, 1, std::uint32_t(p.size() - 1)});
    }
    return make_mesh(p, t);
}

// Figure-8 immersion of the Klein bottle on an N x M grid: (u, v) -> ((R + cos(u/2) sin v -
// sin(u/2) sin 2v) cos u, (...) sin u, sin(u/2) sin v + cos(u/2) sin 2v), v at half steps (j + 1/2)
// 2 pi / M with M even so that no two grid points coincide (v = 0 and v = pi would). Going once
// around u turns v into -v, so column N is column 0 with row j glued to row M - 1 - j: a closed
// non-orientable surface with V = NM, E = 3NM, F = 2NM, chi = 0.
SurfaceMesh klein_bottle(int n, int m, double R = 3) {
    std::vector<Point> p;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            const double u = 2 * pi * i / n, v = 2 * pi * (j + 0.5) / m;
            const double w = R + std::cos(u / 2) * std::sin(v) - std::sin(u / 2) * std::sin(2 * v);
            p.push_back({w * std::cos(u), w * std::sin(u), std::sin(u / 2) * std::sin(v) + std::cos(u / 2) * std::sin(2 * v)});
        }
    auto at = [&](int i, int j) {
        j %= m;
        if (i == n) i = 0, j = m - 1 - j;
        return static_cast<std::uint32_t>(i * m + j);
    };
    Tris t;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return make_mesh(p, t);
}

// Unit cube whose front top edge (y = 0, z = 1) is split at P = (s, 0, 1), both faces there using
// P; for s near 0 or 1 the triangle (0,0,0) P (0,0,1) or its mirror is a sliver of area ~ s / 2.
SurfaceMesh sliver_cube(double s) {
    std::vector<Point> p{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {s, 0, 1}};
    Tris t{{0, 2, 1}, {0, 3, 2},              // bottom
           {4, 8, 7}, {8, 5, 6}, {8, 6, 7},   // top, through P
           {0, 1, 8}, {1, 5, 8}, {0, 8, 4},   // front, through P
           {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    return make_mesh(p, t);
}

ExtractResult must_extract(const PolygonSoup& soup, const ExtractOptions& o = {}) {
    auto r = attempt([&] { return extract_soup(soup, o); });
    REQUIRE(r);
    return std::move(*r);
}

ExtractResult must_extract(const SurfaceMesh& mesh, const ExtractOptions& o = {}) {
    auto r = attempt([&] { return extract_surface(mesh, o); });
    REQUIRE(r);
    return std::move(*r);
}

bool has_note(const ExtractResult& r, const std::string& part) {
    for (const auto& n : r.notes)
        if (n.find(part) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST_CASE("random triangle soups on a coarse grid: verified, every triangle accounted for", "[robust][soup]") {
    // Points on a 4 x 4 x 4 lattice and random corner indices: repeated corners, collinear and
    // coplanar triangles, duplicates, edges with many triangles, pinched vertices, all at once.
    for (unsigned seed = 0; seed < 150; ++seed) {
        INFO("seed " << seed);
        Rng rng(seed);
        PolygonSoup soup;
        const std::uint32_t np = 3 + rng.below(12), nt = 1 + rng.below(30);
        for (std::uint32_t i = 0; i < np; ++i) soup.points.push_back({double(rng.below(4)), double(rng.below(4)), double(rng.below(4))});
        for (std::uint32_t i = 0; i < nt; ++i) {
            const std::uint32_t corners = rng.below(4) == 0 ? 4 : 3;
            for (std::uint32_t k = 0; k < corners; ++k) soup.polygons.push_item(MeshVertexId(rng.below(np)));
            soup.polygons.close_row();
        }
        // Nothing here is invalid (a soup of finite points may be any complex) but a soup whose
        // every triangle is degenerate: it leaves nothing to extract, which is an error.
        const SoupResult welded = surface_from_soup(soup);
        if (welded.mesh.num_triangles() == 0) {
            CHECK_THROWS_WITH(extract_soup(soup), Catch::Matchers::Contains("nothing left after dropping"));
            continue;
        }
        auto r = attempt([&] { return extract_soup(soup); });
        REQUIRE(r);
        const Conservation& c = r->conservation;
        CHECK(c.input_triangles == c.on_faces + c.degenerate + c.duplicate);
    }
}

TEST_CASE("random triangle soups in general position and their scrambles", "[robust][soup]") {
    for (unsigned seed = 0; seed < 60; ++seed) {
        INFO("seed " << seed);
        Rng rng(1000 + seed);
        std::vector<Point> p;
        Tris t;
        const std::uint32_t np = 4 + rng.below(10), nt = 1 + rng.below(20);
        for (std::uint32_t i = 0; i < np; ++i) p.push_back({rng.unit(), rng.unit(), rng.unit()});
        for (std::uint32_t i = 0; i < nt; ++i) {
            std::uint32_t a = rng.below(np), b = rng.below(np), c = rng.below(np);
            if (a != b && b != c && a != c) t.push_back({a, b, c});
        }
        if (t.empty()) continue;
        SurfaceMesh mesh = make_mesh(p, t);
        // extract_surface is given no duplicates here: it does not drop them (that is the soup's job)
        const ExtractResult soup = must_extract(soup_of(mesh));
        const ExtractResult moved = must_extract(soup_of(scramble(mesh, seed).mesh));
        CHECK(summary(soup.brep) == summary(moved.brep));
    }
}

TEST_CASE("non-manifold vertices: bow tie, two tets at a vertex, the pinched cow", "[robust][nonmanifold]") {
    SECTION("bow tie: two coplanar triangles sharing one vertex") {
        // 5 TVs (4 corners turning by more than 45 degrees, the pinch where 4 TEs meet), 6 TEs
        SurfaceMesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}}, {{0, 1, 2}, {0, 3, 4}});
        const ExtractResult r = must_extract(soup_of(m));
        CHECK(summary(r.brep) == Summary{5, 6, 2, 2, 0, 0});  // open sheets bound no region
    }
    SECTION("two tets sharing a vertex") {
        std::vector<Point> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
        Tris t;
        add_tet(p, t, 0, 1, 2, 3);
        add_tet(p, t, 0, 4, 5, 6);
        for (unsigned seed = 0; seed < 10; ++seed) {
            const ExtractResult r = must_extract(soup_of(scramble(make_mesh(p, t), seed).mesh));
            // each tet: 4 TV, 6 TE, 4 TF; the shared vertex counted once
            CHECK(summary(r.brep) == Summary{7, 12, 8, 8, 2, 2});
            CHECK(total_volume(r.brep) == Approx(2.0 / 6));
        }
    }
    SECTION("cow.obj: closed, one pinched vertex") {
        MeshInput in = read_mesh(data_path("surface/cow.obj"));
        const ExtractResult r = must_extract(std::get<PolygonSoup>(in.mesh));
        // SOURCES.md: 2903 V, 5804 F, no boundary edge, so E = 3F/2 = 8706 and chi = 1: a sphere
        // (chi 2) with two of its vertices identified loses one vertex.
        CHECK(r.brep.mesh.num_vertices() == 2903);
        CHECK(r.brep.mesh_edges.size() == 8706);
        REQUIRE(r.brep.num_shells() == 1);
        const ShellCheck& c = r.brep.shell_checks[ShellId(0)];
        CHECK(c.closed);
        CHECK(c.orientable);
        CHECK(c.components == 1);
        CHECK(c.euler == 1);
        CHECK(!c.genus);  // 2 - chi - b = 1 is odd: no genus (not a manifold)
        CHECK(r.brep.num_regions() == 1);
        CHECK(r.brep.region_volume[RegionId(0)] > 0);
    }
}

TEST_CASE("edges with 4, 6, 8 triangles: tets around a common edge", "[robust][nonmanifold]") {
    const double span = 1.0;
    for (int k = 1; k <= 4; ++k) {
        for (double gap : {0.5, 1e-3, 1e-9, 1e-14}) {  // the last ones: nearly coplanar neighbours
            INFO("k " << k << " gap " << gap);
            const SurfaceMesh mesh = tets_around_edge(k, span, gap);
            for (unsigned seed = 0; seed < 4; ++seed) {
                const ExtractResult r = must_extract(soup_of(seed ? scramble(mesh, seed).mesh : mesh));
                // AB and the 2k other corners are TVs; AB is one TE, each tet adds 5 more; every
                // triangle is a TF (a tet's dihedral angles are below 150 degrees) with one loop;
                // each tet is a region bounded by its own shell.
                CHECK(summary(r.brep) == Summary{std::size_t(2 + 2 * k), std::size_t(1 + 5 * k), std::size_t(4 * k),
                                                 std::size_t(4 * k), std::size_t(k), std::size_t(k)});
                for (double v : r.brep.region_volume) CHECK(v == Approx(std::sin(span) / 6).epsilon(1e-9));
                const MeshEdges& e = r.brep.mesh_edges;
                std::size_t widest = 0;
                for (std::uint32_t i = 0; i < e.size(); ++i) widest = std::max(widest, e.faces[MeshEdgeId(i)].size());
                CHECK(widest == std::size_t(k == 1 ? 2 : 2 * k));
            }
        }
    }
}

TEST_CASE("nearly coplanar non-manifold fans: pages a hair apart", "[robust][nonmanifold]") {
    for (int k = 3; k <= 8; ++k)
        for (double gap : {1e-3, 1e-9, 1e-13}) {
            INFO("k " << k << " gap " << gap);
            const SurfaceMesh mesh = book(k, [&](int i) { return gap * i; });
            for (unsigned seed = 0; seed < 3; ++seed) {
                const ExtractResult r = must_extract(soup_of(seed ? scramble(mesh, seed, true, true, false).mesh : mesh));
                // each page its own TF (the spine has k triangles); TVs A, B and each C_i (its two
                // edges turn by 127 degrees); TEs the spine and two per page. Pages bound nothing.
                CHECK(summary(r.brep) == Summary{std::size_t(2 + k), std::size_t(1 + 2 * k), std::size_t(k), std::size_t(k), 0, 0});
            }
        }
}

TEST_CASE("duplicated and zero-area triangles are dropped with their counts", "[robust][drop]") {
    const SurfaceMesh clean = box(2, 2, 2);  // 48 triangles, vertices on the half-unit lattice
    const ExtractResult base = must_extract(soup_of(clean));
    // the collinear triple (0,0,0) (0.5,0,0) (1,0,0) exists on the lattice: find its vertex ids
    auto find = [&](Point q) {
        for (std::uint32_t v = 0; v < clean.num_vertices(); ++v)
            if (clean.points[MeshVertexId(v)] == q) return v;
        FAIL("no vertex");
        return 0u;
    };
    const std::uint32_t a = find({0, 0, 0}), b = find({0.5, 0, 0}), c = find({1, 0, 0});
    for (unsigned seed = 0; seed < 30; ++seed) {
        INFO("seed " << seed);
        Rng rng(seed);
        PolygonSoup soup = soup_of(clean);
        const std::uint32_t duplicates = rng.below(6), collinear = rng.below(3), repeated = rng.below(3);
        for (std::uint32_t i = 0; i < duplicates; ++i) {
            auto t = clean.triangles[MeshFaceId(rng.below(48))];
            if (rng.below(2)) std::swap(t[1], t[2]);  // reversed copies are duplicates too
            soup.polygons.push_row(t);
        }
        for (std::uint32_t i = 0; i < collinear; ++i) soup.polygons.push_row(std::array{MeshVertexId(a), MeshVertexId(b), MeshVertexId(c)});
        for (std::uint32_t i = 0; i < repeated; ++i) {
            // a corner that is a coincident copy of another: welded, then repeated
            const MeshVertexId v(rng.below(std::uint32_t(clean.num_vertices())));
            soup.points.push_back(clean.points[v]);
            soup.polygons.push_row(std::array{v, MeshVertexId(std::uint32_t(soup.points.size() - 1)), MeshVertexId(c)});
        }
        const ExtractResult r = must_extract(soup);
        CHECK(summary(r.brep) == summary(base.brep));
        // a triangle whose corners a duplicate with itself or with another dropped one also counts as a
        // duplicate, so the degenerate ones are counted first, exactly
        CHECK(r.conservation.degenerate == collinear + repeated);
        CHECK(r.conservation.duplicate == duplicates);
        CHECK(r.conservation.input_triangles == 48 + duplicates + collinear + repeated);
        CHECK(has_note(r, "balance: " + std::to_string(48 + duplicates + collinear + repeated) + " input triangles"));
    }
}

TEST_CASE("a polygon with repeated corners loses the triangles they span, counted as degenerate", "[robust][drop]") {
    // Square 0 1 2 3 given as the hexagon 0 1 1 2 3 3: 4 triangles as a hexagon, 2 of them zero-area.
    PolygonSoup soup;
    for (Point q : {Point{0, 0, 0}, Point{1, 0, 0}, Point{1, 1, 0}, Point{0, 1, 0}}) soup.points.push_back(q);
    soup.polygons.push_row(std::array{MeshVertexId(0), MeshVertexId(1), MeshVertexId(1), MeshVertexId(2), MeshVertexId(3), MeshVertexId(3)});
    const ExtractResult r = must_extract(soup);
    CHECK(r.brep.mesh.num_triangles() == 2);
    CHECK(r.conservation.input_triangles == 4);
    CHECK(r.conservation.degenerate == 2);
}

TEST_CASE("slivers: a cube with a crease point near a corner", "[robust][sliver]") {
    for (double s : {0.5, 1e-3, 1e-9, 1e-14, 1 - 1e-9}) {
        INFO("s " << s);
        for (unsigned seed = 0; seed < 4; ++seed) {
            const ExtractResult r = must_extract(soup_of(seed ? scramble(sliver_cube(s), seed, true, true, false).mesh : sliver_cube(s)));
            // P is inside the crease edge, where two collinear TEs would meet: not a TV, so still the
            // cube's 8 TV, 12 TE, 6 TF; one closed shell of volume 1. (Below the degeneracy threshold,
            // area < 1e-12 x longest side squared, the sliver borrows a plane across its longest
            // side; at s = 1e-14 two sides tie to rounding, and the choice must not depend on the
            // corner order: joining the side face x = 0 would make P a TV, 9 TV, 13 TE.)
            CHECK(summary(r.brep) == Summary{8, 12, 6, 6, 1, 1});
            CHECK(total_volume(r.brep) == Approx(1).epsilon(1e-12));
        }
    }
}

TEST_CASE("a Klein bottle is closed, not orientable and bounds no region", "[robust][klein]") {
    for (auto [n, m] : {std::pair{16, 8}, std::pair{24, 12}, std::pair{31, 10}}) {
        INFO(n << " x " << m);
        const SurfaceMesh k = klein_bottle(n, m);
        for (unsigned seed = 0; seed < 4; ++seed) {
            const ExtractResult r = must_extract(soup_of(seed ? scramble(k, seed).mesh : k), options(180, 180));
            CHECK(!r.brep.orientable);
            CHECK(r.brep.mesh.num_vertices() == std::size_t(n * m));
            CHECK(r.brep.mesh_edges.size() == std::size_t(3 * n * m));
            // no region (README: a closed non-orientable surface bounds none) and so no shell
            CHECK(r.brep.num_regions() == 0);
            // with no crease, TEs only where oriented neighbours disagree: the TFs are the pieces
            // of the surface cut there, each orientable (its loops keep it on their left), so at
            // least one TF and, K not being orientable, at least one TE (the seam). (The flood's
            // seam happens to be one closed curve here, K cut open into one TF, but that depends on
            // the flood, not on K.)
            CHECK(r.brep.num_faces() >= 1);
            CHECK(r.brep.num_edges() >= 1);
            CHECK(r.brep.num_shells() == 0);
            CHECK(has_note(r, "1 of 1 surface pieces are not orientable"));
            CHECK(has_note(r, "not orientable"));
        }
    }
}

TEST_CASE("a single triangle", "[robust][single]") {
    const SurfaceMesh t = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
    // corners turn by 90 and 135 degrees: 3 TV, 3 TE, 1 loop, 1 TF; an open sheet bounds nothing
    CHECK(summary(must_extract(soup_of(t)).brep) == Summary{3, 3, 1, 1, 0, 0});
    CHECK(summary(must_extract(t).brep) == Summary{3, 3, 1, 1, 0, 0});
}

TEST_CASE("coincident but unwelded vertices", "[robust][weld]") {
    for (const SurfaceMesh& m : {box(1, 1, 1), sphere(6, 10), torus(12, 8)}) {
        const ExtractResult welded = must_extract(soup_of(m));
        const ExtractResult r = must_extract(unwelded_soup_of(m));
        CHECK(summary(r.brep) == summary(welded.brep));
        CHECK(total_volume(r.brep) == Approx(total_volume(welded.brep)));
        CHECK(has_note(r, "weld: " + std::to_string(3 * m.num_triangles() - m.num_vertices()) + " of "));
        // the same mesh without welding (extract_surface): every triangle its own piece, so every
        // triangle is a TF and nothing is closed
        SurfaceMesh apart;
        const PolygonSoup s = unwelded_soup_of(m);
        apart.points = s.points;
        for (std::uint32_t f = 0; f < m.num_triangles(); ++f)
            apart.triangles.push_back({MeshVertexId(3 * f), MeshVertexId(3 * f + 1), MeshVertexId(3 * f + 2)});
        const ExtractResult open = must_extract(apart);
        CHECK(open.brep.num_faces() == m.num_triangles());
        CHECK(open.brep.num_regions() == 0);
    }
}

TEST_CASE("surfaces 1e6 units from the origin or 1e-6 units across", "[robust][scale]") {
    struct Shape {
        SurfaceMesh mesh;
        double volume;  // of the unit version, independent of the program: tets exactly, box exactly
    };
    const Shape shapes[] = {{box(2, 1, 3), 1.0}, {tets_around_edge(3, 1.0), 3 * std::sin(1.0) / 6}, {torus(16, 8), 0}};
    const double scales[] = {1e-6, 1.0, 1e3};
    const double offsets[] = {0.0, 1e6, -1e6};
    for (const Shape& shape : shapes) {
        const ExtractResult unit = must_extract(soup_of(shape.mesh));
        const double v1 = shape.volume ? shape.volume : total_volume(unit.brep);
        for (double scale : scales)
            for (double offset : offsets) {
                if (scale == 1e-6 && offset != 0) continue;  // 1e-6 across at 1e6: below the coordinates' resolution
                INFO("scale " << scale << " offset " << offset);
                const ExtractResult r = must_extract(soup_of(transformed(shape.mesh, scale, {offset, offset / 2, -offset})));
                CHECK(summary(r.brep) == summary(unit.brep));
                // moving to 1e6 rounds each coordinate by up to 1e6 * 2^-53 ~ 1e-10 relative to a
                // unit shape: the volume keeps ~9 digits
                CHECK(total_volume(r.brep) == Approx(v1 * scale * scale * scale).epsilon(offset ? 1e-8 : 1e-12));
            }
    }
}

TEST_CASE("invalid surface input is an InvalidInput that says why", "[robust][invalid]") {
    SECTION("a corner index out of range (no point to take it from)") {
        PolygonSoup soup;
        soup.points.push_back({0, 0, 0});
        soup.polygons.push_row(std::array{MeshVertexId(0), MeshVertexId(1), MeshVertexId(2)});
        CHECK_THROWS_WITH(extract_soup(soup), Catch::Contains("refers to point 1 of 1"));
    }
    SECTION("a non-finite coordinate (no geometry)") {
        SurfaceMesh m = box(1, 1, 1);
        m.points[MeshVertexId(3)][1] = std::nan("");
        CHECK_THROWS_WITH(extract_soup(soup_of(m)), Catch::Contains("non-finite"));
        CHECK_THROWS_WITH(extract_surface(m), Catch::Contains("non-finite"));
    }
    SECTION("a surface mesh triangle naming a vertex that does not exist") {
        SurfaceMesh m = box(1, 1, 1);
        m.triangles[MeshFaceId(5)][2] = MeshVertexId(99);
        CHECK_THROWS_WITH(extract_surface(m), Catch::Contains("vertex 99"));
    }
    SECTION("a surface mesh triangle with a repeated corner (extract_surface does not weld or drop)") {
        SurfaceMesh m = box(1, 1, 1);
        m.triangles[MeshFaceId(5)][2] = m.triangles[MeshFaceId(5)][1];
        CHECK_THROWS_WITH(extract_surface(m), Catch::Contains("repeats"));
    }
}

TEST_CASE("dense random soups: hundreds of triangles on a tiny lattice, far from the origin too", "[robust][soup]") {
    for (unsigned seed = 0; seed < 40; ++seed) {
        INFO("seed " << seed);
        Rng rng(2000 + seed);
        PolygonSoup soup;
        const double offset = seed % 2 ? 1e6 : 0;
        for (int i = 0; i < 27; ++i) soup.points.push_back({offset + i % 3, offset + (i / 3) % 3, offset + i / 9});
        const std::uint32_t nt = 100 + rng.below(300);
        for (std::uint32_t i = 0; i < nt; ++i) {
            const std::uint32_t corners = 3 + (rng.below(5) == 0 ? rng.below(3) : 0);  // some quads, pentagons
            for (std::uint32_t k = 0; k < corners; ++k) soup.polygons.push_item(MeshVertexId(rng.below(27)));
            soup.polygons.close_row();
        }
        auto r = attempt([&] { return extract_soup(soup, options(seed % 3 ? 30 : 180)); });
        REQUIRE(r);
    }
}
