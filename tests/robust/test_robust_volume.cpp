// Property tests of the volume path: random tagged lattices of tets, hexes and mixed
// cells (pyramids, wedge columns) with holes, whose regions, volumes and face counts follow from the
// lattice alone; and every kind of drop (duplicated, degenerate cells, unused nodes, unmatched and
// repeated facets, sheets) reported and balanced. Fixed seeds.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

#include "robust_support.hpp"
#include "test_volume_meshes.hpp"

using namespace meshbrep;
using meshbrep::test::attempt;
using meshbrep::test::Rng;

namespace {

enum class Kind { kuhn, hex, mixed };

// A lattice of unit cubes with a random tag (1..3) or a hole each, and the expected results
// counted on the lattice: a cube face is on the boundary when one side is a hole or outside, on an
// interface when the tags differ, inside a region otherwise; regions are the face-connected sets of
// cubes of one tag (flood below), each of volume = its number of cubes.
struct Lattice {
    ::test::Grid g;
    std::vector<Tag> tag;  // per cube, ::test::kHole for none
    Tag at(int i, int j, int k) const {
        if (i < 0 || j < 0 || k < 0 || i >= g.nx || j >= g.ny || k >= g.nz) return ::test::kHole;
        return tag[(k * g.ny + j) * g.nx + i];
    }
};

Lattice random_lattice(Rng& rng) {
    Lattice l{{1 + int(rng.below(4)), 1 + int(rng.below(4)), 1 + int(rng.below(3))}, {}};
    const std::uint32_t tags = 1 + rng.below(3);
    for (int c = 0; c < l.g.nx * l.g.ny * l.g.nz; ++c) l.tag.push_back(rng.below(6) == 0 ? ::test::kHole : Tag(1 + rng.below(tags)));
    return l;
}

struct Expected {
    std::uint64_t boundary = 0, interface = 0, same = 0, cubes = 0;
    std::vector<std::pair<Tag, double>> regions;  // (tag, volume), sorted
};

Expected expected(const Lattice& l) {
    Expected e;
    const int n = l.g.nx * l.g.ny * l.g.nz;
    std::vector<int> comp(n, -1);
    const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int k = 0; k < l.g.nz; ++k)
        for (int j = 0; j < l.g.ny; ++j)
            for (int i = 0; i < l.g.nx; ++i) {
                const Tag t = l.at(i, j, k);
                if (t == ::test::kHole) continue;
                ++e.cubes;
                for (const auto& s : d) {
                    const Tag u = l.at(i + s[0], j + s[1], k + s[2]);
                    if (u == ::test::kHole) e.boundary += 2;
                    else if (u != t) e.interface += 1;  // seen from both cubes: 2 triangles / 2
                    else e.same += 1;
                }
                const int c = (k * l.g.ny + j) * l.g.nx + i;
                if (comp[c] >= 0) continue;
                // flood the cubes of tag t face-connected to this one (explicit stack)
                double cubes = 0;
                std::vector<std::array<int, 3>> stack{{i, j, k}};
                comp[c] = int(e.regions.size());
                while (!stack.empty()) {
                    auto [a, b, z] = stack.back();
                    stack.pop_back();
                    ++cubes;
                    for (const auto& s : d) {
                        const int x = a + s[0], y = b + s[1], w = z + s[2];
                        if (l.at(x, y, w) != t) continue;
                        const int cc = (w * l.g.ny + y) * l.g.nx + x;
                        if (comp[cc] >= 0) continue;
                        comp[cc] = comp[c];
                        stack.push_back({x, y, w});
                    }
                }
                e.regions.push_back({t, cubes});
            }
    std::sort(e.regions.begin(), e.regions.end());
    return e;
}

// Mixed cells on the lattice: columns (i, j) either all wedges (each cube cut by its vertical
// diagonal plane (0,0)-(1,1) into two prisms, so that the triangles on its top and bottom match the
// next cube's) or cubes that are hexes or 6 pyramids about a centre node (every face a quad either
// way, so hexes and pyramid cubes conform). Returns the cell-face triangles inside each cube's own
// cells (pyramids 12, wedges 2: the diagonal quad, hexes 0).
VolumeMesh mixed_block(const Lattice& l, Rng& rng, std::uint64_t& inner) {
    using ::test::add_cell;
    VolumeMesh m;
    ::test::add_grid_points(m, l.g);
    std::vector<char> wedge_column(l.g.nx * l.g.ny);
    for (auto& w : wedge_column) w = rng.below(4) == 0;
    inner = 0;
    for (int k = 0; k < l.g.nz; ++k)
        for (int j = 0; j < l.g.ny; ++j)
            for (int i = 0; i < l.g.nx; ++i) {
                const Tag t = l.at(i, j, k);
                if (t == ::test::kHole) continue;
                auto n = [&](int a, int b, int c) { return l.g.node(i + a, j + b, k + c); };
                const std::uint32_t c[8] = {n(0, 0, 0), n(1, 0, 0), n(1, 1, 0), n(0, 1, 0),
                                            n(0, 0, 1), n(1, 0, 1), n(1, 1, 1), n(0, 1, 1)};
                if (wedge_column[j * l.g.nx + i]) {
                    // prisms 0 1 2 | 4 5 6 and 0 2 3 | 4 6 7 (bottom triangle counter-clockwise seen from above
                    // is inward: wedge faces 0-2-1 outward means 0 1 2 counter-clockwise from above)
                    add_cell(m, CellType::wedge, {c[0], c[1], c[2], c[4], c[5], c[6]}, t);
                    add_cell(m, CellType::wedge, {c[0], c[2], c[3], c[4], c[6], c[7]}, t);
                    inner += 2;
                } else if (rng.below(2)) {
                    add_cell(m, CellType::hex, {c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]}, t);
                } else {
                    const auto centre = static_cast<std::uint32_t>(m.points.size());
                    m.points.push_back({i + 0.5, j + 0.5, k + 0.5});
                    // each hex face (outward corner order) as a pyramid base; the pyramid's base 0-3
                    // must run so that its apex is above it (base normal towards the apex)
                    const int faces[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
                    for (const auto& f : faces) add_cell(m, CellType::pyramid, {c[f[0]], c[f[1]], c[f[2]], c[f[3]], centre}, t);
                    inner += 12;
                }
            }
    return m;
}

std::vector<std::pair<Tag, double>> regions_of(const Brep& b) {
    std::vector<std::pair<Tag, double>> r;
    for (std::uint32_t i = 0; i < b.num_regions(); ++i) r.push_back({b.region_tag[RegionId(i)], b.region_volume[RegionId(i)]});
    std::sort(r.begin(), r.end());
    return r;
}

bool has_note(const ExtractResult& r, const std::string& part) {
    for (const auto& n : r.notes)
        if (n.find(part) != std::string::npos) return true;
    return false;
}

ExtractResult must_extract(const VolumeMesh& m) {
    auto r = attempt([&] { return extract_volume(m); });
    REQUIRE(r);
    return std::move(*r);
}

}  // namespace

TEST_CASE("random tagged lattices of tets, hexes and mixed cells: regions, volumes, faces", "[robust][volume]") {
    for (unsigned seed = 0; seed < 200; ++seed) {
        Rng rng(seed);
        const Lattice l = random_lattice(rng);
        const Kind kind = Kind(seed % 3);
        INFO("seed " << seed << " kind " << int(kind) << " lattice " << l.g.nx << "x" << l.g.ny << "x" << l.g.nz);
        const Expected e = expected(l);
        if (e.cubes == 0) continue;
        std::uint64_t inner = 0;  // cell-face triangles inside the cubes
        auto tag = [&](int i, int j, int k) { return l.at(i, j, k); };
        VolumeMesh m;
        if (kind == Kind::kuhn) m = ::test::tet_block(l.g, tag, seed % 2 == 1), inner = 6 * e.cubes;  // 24 tet faces - 12 on the cube
        else if (kind == Kind::hex) m = ::test::hex_block(l.g, tag);
        else m = mixed_block(l, rng, inner);
        // half of the cases with every node moved by up to 0.15 per axis: the topology stays, the
        // cube volumes do not (hex faces warp; both cells of a face split it alike, so the cells'
        // and the shells' volumes still agree)
        const bool jitter = seed % 4 >= 2;
        if (jitter)
            for (Point& p : m.points)
                for (double& x : p) x += 0.3 * (rng.unit() - 0.5);
        const ExtractResult r = must_extract(m);
        const Conservation& c = r.conservation;
        CHECK(c.boundary == e.boundary);
        CHECK(c.interface == e.interface);
        CHECK(c.interior == e.same + inner);  // each same-tag cube face seen from both cubes, 2 triangles
        CHECK(c.cells_in_regions == m.num_cells());
        const auto got = regions_of(r.brep);
        REQUIRE(got.size() == e.regions.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
            CHECK(got[i].first == e.regions[i].first);
            if (!jitter) CHECK(got[i].second == Approx(e.regions[i].second).epsilon(1e-12));
        }
        for (std::uint32_t i = 0; i < r.brep.num_regions(); ++i)  // cells and shells agree
            CHECK(region_volume_from_shells(r.brep, RegionId(i)) == Approx(r.brep.region_volume[RegionId(i)]).epsilon(1e-12));
    }
}

TEST_CASE("every dropped cell, node and facet is reported and balanced", "[robust][volume][drop]") {
    // Two tag-1 cubes side by side (12 Kuhn tets) and a tag-2 cube on top of the first.
    //   z=1 [2]
    //   z=0 [1][1]
    const ::test::Grid g{2, 1, 2};
    auto base = [&] { return ::test::tet_block(g, [](int i, int, int k) { return k == 0 ? Tag(1) : i == 0 ? Tag(2) : ::test::kHole; }); };
    const ExtractResult clean = must_extract(base());
    REQUIRE(clean.brep.num_regions() == 2);

    SECTION("duplicated cells are dropped, each keeps the TR of its copy") {
        for (unsigned seed = 0; seed < 10; ++seed) {
            Rng rng(seed);
            VolumeMesh m = base();
            const std::uint32_t copies = 1 + rng.below(4);
            for (std::uint32_t i = 0; i < copies; ++i) {
                const CellId c(rng.below(std::uint32_t(m.num_cells())));
                std::vector<std::uint32_t> nodes;
                for (auto v : m.cell_nodes[c]) nodes.push_back(v.value);
                ::test::add_cell(m, m.cell_type[c], nodes, m.cell_tag[c]);
            }
            const ExtractResult r = must_extract(m);
            // a copy of a copy is a copy: all of them dropped
            CHECK(r.conservation.dropped_cells == copies);
            CHECK(r.conservation.of_dropped_cells == 4 * copies);
            CHECK(summary(r.brep) == summary(clean.brep));
            CHECK(regions_of(r.brep) == regions_of(clean.brep));
            CHECK(has_note(r, "duplicated cells (same nodes as an earlier cell) were dropped"));
            const std::string cells = std::to_string(18 + copies);  // 3 cubes of 6 tets, and the copies
            CHECK(has_note(r, cells + " cells, " + cells + " in one TR each (" + std::to_string(copies) +
                                  " dropped duplicates in the TR of their copy)"));
        }
    }
    SECTION("a copy with another tag is invalid: the region of its volume is undefined") {
        VolumeMesh m = base();
        std::vector<std::uint32_t> nodes;
        for (auto v : m.cell_nodes[CellId(0)]) nodes.push_back(v.value);
        ::test::add_cell(m, CellType::tet, nodes, 7);
        CHECK_THROWS_AS(extract_volume(m), InvalidInput);
        CHECK_THROWS_WITH(extract_volume(m), Catch::Contains("have the same nodes but different tags"));
    }
    SECTION("unused nodes are left out and listed") {
        VolumeMesh m = base();
        m.points.push_back({5, 5, 5});
        m.points.push_back({6, 5, 5});
        const ExtractResult r = must_extract(m);
        // the lattice's nodes (2,0,2) = 14 and (2,1,2) = 17 are only on the hole already
        CHECK(has_note(clean, "2 nodes are used by no cell and were left out: nodes 14, 17"));
        CHECK(has_note(r, "4 nodes are used by no cell and were left out: nodes 14, 17, 18, 19"));
        CHECK(summary(r.brep) == summary(clean.brep));
    }
    SECTION("a degenerate (flat) cell is kept, reported, and adds no volume") {
        VolumeMesh m = base();
        const auto n0 = std::uint32_t(m.points.size());
        for (Point p : {Point{5, 0, 0}, Point{6, 0, 0}, Point{5, 1, 0}, Point{6, 1, 0}}) m.points.push_back(p);
        ::test::add_cell(m, CellType::tet, {n0, n0 + 1, n0 + 2, n0 + 3}, 1);
        const ExtractResult r = must_extract(m);
        CHECK(has_note(r, "1 degenerate cells (zero volume): cells 18"));
        CHECK(r.conservation.cells_volume == Approx(clean.conservation.cells_volume));
        CHECK(r.brep.num_regions() == 3);  // the flat cell is a region of its own, of volume 0
    }
    SECTION("tagged facets: on the boundary, on the interface, inside a region, matching nothing, repeated") {
        VolumeMesh m = base();
        auto n = [&](int i, int j, int k) { return g.node(i, j, k); };
        // Kuhn tets of a cube run 000 -> one axis -> two axes -> 111, so its face y = 0 has the
        // triangles 000 100 101 and 000 001 101, its face z = 1 001 101 111 and 001 011 111, its face
        // x = 1 100 110 111 and 100 101 111 (the next cube's, by symmetry, the same).
        ::test::add_facet(m, {n(0, 0, 0), n(1, 0, 0), n(1, 0, 1)}, 10);  // on the boundary y = 0
        ::test::add_facet(m, {n(0, 0, 1), n(1, 0, 1), n(1, 1, 1)}, 11);  // on the interface z = 1
        ::test::add_facet(m, {n(1, 0, 0), n(1, 1, 0), n(1, 1, 1)}, 12);  // between the two tag-1 cubes
        ::test::add_facet(m, {n(0, 0, 0), n(2, 0, 0), n(2, 1, 2)}, 13);  // on no cell face
        ::test::add_facet(m, {n(1, 1, 1), n(0, 0, 1), n(1, 0, 1)}, 14);  // facet 11 again
        auto r = attempt([&] { return extract_volume(m); });
        REQUIRE(r);
        const Conservation& c = r->conservation;
        CHECK(c.facets == 5);
        CHECK(c.facets_on_faces == 3);
        CHECK(c.facets_unmatched == 1);
        CHECK(c.facets_repeated == 1);
        CHECK(c.sheet == 1);  // facet 12, between two cells of one region
        CHECK(has_note(*r, "1 tagged facets match no cell face and were ignored: facets 3"));
        CHECK(has_note(*r, "tagged facets repeat another facet"));
        CHECK(has_note(*r, "1 triangles of tagged facets lie between two cells of the same tag"));
        CHECK(has_note(*r, "balance: 5 tagged facets = "));
    }
}

TEST_CASE("invalid volume input is an InvalidInput that says why", "[robust][volume][invalid]") {
    const ::test::Grid g{1, 1, 1};
    VolumeMesh good = ::test::tet_block(g, [](int, int, int) { return Tag(1); });
    SECTION("a cell naming a node that does not exist") {
        VolumeMesh m = good;
        ::test::add_cell(m, CellType::tet, {0, 1, 2, 99}, 1);
        CHECK_THROWS_WITH(extract_volume(m), Catch::Contains("references node 99 of 8"));
    }
    SECTION("a cell with a repeated node (its faces are undefined)") {
        VolumeMesh m = good;
        ::test::add_cell(m, CellType::tet, {0, 1, 2, 2}, 1);
        CHECK_THROWS_WITH(extract_volume(m), Catch::Contains("twice"));
    }
    SECTION("a face shared by three cells (regions around it undefined)") {
        VolumeMesh m = good;
        const auto apex = std::uint32_t(m.points.size());
        m.points.push_back({0.2, 0.2, -1});
        m.points.push_back({0.8, 0.3, -1});
        std::vector<std::uint32_t> f;
        for (auto v : m.cell_nodes[CellId(0)]) f.push_back(v.value);
        ::test::add_cell(m, CellType::tet, {f[0], f[1], f[2], apex}, 2);
        ::test::add_cell(m, CellType::tet, {f[0], f[2], f[1], apex + 1}, 3);
        CHECK_THROWS_WITH(extract_volume(m), Catch::Contains("shared by 3 or more cells"));
    }
}

TEST_CASE("random tet soups: overlapping, inverted, flat, shared by many; verified or refused", "[robust][volume][soup]") {
    // Random tets on a few lattice or random points with random tags. Faces shared by 3+ cells and
    // copies with other tags are truly invalid (the region there is undefined): InvalidInput.
    // Everything else (overlaps, inversions, flat cells, duplicates) must give a verified BRep.
    int refused = 0, built = 0;
    for (unsigned seed = 0; seed < 150; ++seed) {
        INFO("seed " << seed);
        Rng rng(5000 + seed);
        VolumeMesh m;
        const bool lattice = seed % 2 == 0;
        const std::uint32_t np = 4 + rng.below(lattice ? 20 : 12), nc = 1 + rng.below(12);
        for (std::uint32_t i = 0; i < np; ++i) {
            if (lattice) m.points.push_back({double(rng.below(3)), double(rng.below(3)), double(rng.below(3))});
            else m.points.push_back({rng.unit(), rng.unit(), rng.unit()});
        }
        for (std::uint32_t c = 0; c < nc; ++c) {
            std::vector<std::uint32_t> n;
            while (n.size() < 4) {
                const std::uint32_t v = rng.below(np);
                if (std::find(n.begin(), n.end(), v) == n.end()) n.push_back(v);
            }
            ::test::add_cell(m, CellType::tet, n, Tag(1 + rng.below(2)));
        }
        auto r = attempt([&] { return extract_volume(m); });
        (r ? built : refused) += 1;
        if (r) CHECK(r->conservation.cells_in_regions == nc);
    }
    CHECK(built > 50);  // most are valid, if tangled
}

TEST_CASE("volume meshes 1e6 from the origin or 1e-6 across keep their regions and volumes", "[robust][volume][scale]") {
    // The conservation bound (src/verify/conservation.cpp) is relative to each cell's extent, so it must hold
    // at any scale and offset: a failure would show as a verify problem here.
    for (unsigned seed = 0; seed < 24; ++seed) {
        Rng rng(7000 + seed);
        const Lattice l = random_lattice(rng);
        const Expected e = expected(l);
        if (e.cubes == 0) continue;
        auto tag = [&](int i, int j, int k) { return l.at(i, j, k); };
        VolumeMesh m = seed % 2 ? ::test::hex_block(l.g, tag) : ::test::tet_block(l.g, tag);
        const double scale = seed % 3 == 0 ? 1e-6 : seed % 3 == 1 ? 1.0 : 1e3;
        const double offset = seed % 4 < 2 ? 1e6 : -3e5;
        INFO("seed " << seed << " scale " << scale << " offset " << offset);
        if (scale == 1e-6) continue;  // 1e-6 cells at 1e6: below the coordinates' resolution
        for (Point& p : m.points)
            for (double& x : p) x = offset + scale * x;
        const ExtractResult r = must_extract(m);
        const auto got = regions_of(r.brep);
        REQUIRE(got.size() == e.regions.size());
        // coordinates rounded by |offset| 2^-53 ~ 1e-10 against cells of size scale: ~1e-10 / scale
        for (std::size_t i = 0; i < got.size(); ++i)
            CHECK(got[i].second == Approx(e.regions[i].second * scale * scale * scale).epsilon(1e-6 / scale));
    }
    for (unsigned seed = 0; seed < 8; ++seed) {  // tiny at the origin: exact up to rounding
        Rng rng(7100 + seed);
        const Lattice l = random_lattice(rng);
        const Expected e = expected(l);
        if (e.cubes == 0) continue;
        VolumeMesh m = ::test::tet_block(l.g, [&](int i, int j, int k) { return l.at(i, j, k); });
        for (Point& p : m.points)
            for (double& x : p) x *= 1e-6;
        const ExtractResult r = must_extract(m);
        const auto got = regions_of(r.brep);
        REQUIRE(got.size() == e.regions.size());
        for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i].second == Approx(e.regions[i].second * 1e-18).epsilon(1e-12));
    }
}

TEST_CASE("coincident but unwelded nodes: two cubes that only touch", "[robust][volume][weld]") {
    // Two tag-1 hex cubes side by side whose shared face has its own copies of the 4 nodes in each
    // cube: topologically apart, so 2 TRs, every face on the boundary (2 x 6 quads = 24 triangles),
    // and the two coincident faces are reported as nothing else.
    VolumeMesh m;
    for (int c = 0; c < 2; ++c)
        for (int k = 0; k < 2; ++k)
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 2; ++i) m.points.push_back({double(c + i), double(j), double(k)});
    for (std::uint32_t c = 0; c < 2; ++c) {
        const std::uint32_t b = 8 * c;
        ::test::add_cell(m, CellType::hex, {b, b + 1, b + 3, b + 2, b + 4, b + 5, b + 7, b + 6}, 1);
    }
    const ExtractResult r = must_extract(m);
    CHECK(r.brep.num_regions() == 2);
    CHECK(r.conservation.boundary == 24);
    CHECK(r.conservation.interface == 0);
    CHECK(r.conservation.cells_volume == Approx(2));
}
