// In-memory API (api.hpp): meshes from arrays in any index base, the checks naming the bad element,
// BRep queries, remesh with tags, patches and the new-triangle -> TF map, the log callback.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "meshbrep/meshbrep.hpp"

using namespace meshbrep;

namespace {

// Two unit cubes side by side, materials 7 (x in 0..1) and 8 (x in 1..2), 6 tets each around the
// cube diagonal; node (i, j, k) = base + i + 3 j + 6 k.
//
//     k=1:  18--19--20        z
//           |  7 |  8 |       |  y
//     k=0:  0---1---2  (j=0)   | /
//                              |/___ x
struct TwoCubes {
    std::vector<double> xyz;
    std::vector<std::int64_t> tets;
    std::vector<Tag> tags;
    std::vector<std::int64_t> patch;  // the face x = 0: two triangles
    std::vector<Tag> patch_tag{101, 101};
};

TwoCubes two_cubes(std::int64_t base) {
    TwoCubes m;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i) m.xyz.insert(m.xyz.end(), {double(i), double(j), double(k)});
    auto id = [base](int i, int j, int k) { return base + i + 3 * j + 6 * k; };
    const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {1, 0, 2}, {2, 1, 0}};
    for (int cube = 0; cube < 2; ++cube)
        for (int p = 0; p < 6; ++p) {
            int c[3] = {cube, 0, 0};
            std::int64_t v[4];
            v[0] = id(c[0], c[1], c[2]);
            for (int s = 0; s < 3; ++s) {
                ++c[perms[p][s]];
                v[s + 1] = id(c[0], c[1], c[2]);
            }
            if (p >= 3) std::swap(v[1], v[2]);  // odd permutations: make the tet positive
            m.tets.insert(m.tets.end(), v, v + 4);
            m.tags.push_back(7 + cube);
        }
    // x = 0 face, split along its diagonal (0,0,0)-(0,1,1) like the tets split it.
    m.patch = {id(0, 0, 0), id(0, 1, 0), id(0, 1, 1), id(0, 0, 0), id(0, 1, 1), id(0, 0, 1)};
    return m;
}

VolumeMesh build(const TwoCubes& m, std::int64_t base, bool with_patch = false) {
    const CellBlock<std::int64_t> cells[] = {{CellType::tet, m.tets, m.tags}};
    const FacetBlock<std::int64_t> facets[] = {{3, m.patch, m.patch_tag}};
    return volume_mesh_from_arrays<std::int64_t>(m.xyz, cells,
                                                 with_patch ? std::span(facets) : std::span<const FacetBlock<std::int64_t>>{},
                                                 base);
}

std::string error_of(const auto& f) {
    try {
        f();
    } catch (const InvalidInput& e) {
        return e.what();
    }
    return "";
}

double triangle_area(const VolumeMesh& m, FacetId f) {
    auto n = m.facet_nodes[f];
    const Point &a = m.points[n[0]], &b = m.points[n[1]], &c = m.points[n[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2], z = u[0] * v[1] - u[1] * v[0];
    return 0.5 * std::sqrt(x * x + y * y + z * z);
}

}  // namespace

TEST_CASE("any index base gives the same mesh", "[api]") {
    const VolumeMesh m0 = build(two_cubes(0), 0);
    for (std::int64_t base : {1, 100, -5}) {
        const VolumeMesh m = build(two_cubes(base), base);
        CHECK(m.points == m0.points);
        CHECK(m.cell_nodes == m0.cell_nodes);
        CHECK(m.cell_tag == m0.cell_tag);
    }
    CHECK(m0.num_cells() == 12);
    CHECK(m0.points.size() == 12);
    // 32-bit indices, the same numbers.
    const TwoCubes t = two_cubes(1);
    std::vector<std::int32_t> t32(t.tets.begin(), t.tets.end());
    const CellBlock<std::int32_t> cells[] = {{CellType::tet, t32, t.tags}};
    CHECK(volume_mesh_from_arrays<std::int32_t>(t.xyz, cells, {}, 1).cell_nodes == m0.cell_nodes);
}

TEST_CASE("bad arrays throw InvalidInput naming the element", "[api][errors]") {
    TwoCubes t = two_cubes(1);
    SECTION("node out of range, in the caller's numbering") {
        t.tets[4 * 5 + 2] = 13;  // nodes are 1..12
        CHECK(error_of([&] { build(t, 1); }) == "cell 5 (block 0, tet 5): node 13 out of range [1, 12]");
        t.tets[4 * 5 + 2] = 0;
        CHECK(error_of([&] { build(t, 1); }) == "cell 5 (block 0, tet 5): node 0 out of range [1, 12]");
    }
    SECTION("repeated corner") {
        t.tets[4 * 3 + 1] = t.tets[4 * 3];
        CHECK(error_of([&] { build(t, 1); }).find("cell 3 (block 0, tet 3): node") == 0);
    }
    SECTION("non-finite coordinate") {
        t.xyz[3 * 4 + 2] = NAN;
        CHECK(error_of([&] { build(t, 1); }) == "point 4: coordinate 2 is not finite");
    }
    SECTION("lengths") {
        t.xyz.pop_back();
        CHECK(error_of([&] { build(t, 1); }) == "points: 35 coordinates is not a multiple of 3");
        t = two_cubes(1);
        t.tags.pop_back();
        CHECK(error_of([&] { build(t, 1); }) == "cell block 0: 11 tags for 12 elements");
        t = two_cubes(1);
        t.tets.pop_back();
        CHECK(error_of([&] { build(t, 1); }) == "cell block 0: 47 indices is not a multiple of 4");
    }
    SECTION("facets") {
        t.patch[4] = 99;
        CHECK(error_of([&] { build(t, 1, true); }) == "facet 1 (block 0, triangle 1): node 99 out of range [1, 12]");
    }
    SECTION("surface triangles") {
        const std::vector<double> xyz{0, 0, 0, 1, 0, 0, 0, 1, 0};
        const std::vector<std::int32_t> tri{0, 1, 3};
        CHECK(error_of([&] { surface_mesh_from_arrays<std::int32_t>(xyz, tri); }) ==
              "triangle 0: node 3 out of range [0, 2]");
    }
}

TEST_CASE("queries on the BRep of two cubes of two materials", "[api][brep]") {
    // Outside: 5 square faces per cube (faces in one plane but on different materials are different
    // TFs); one interface square x = 1 between 7 and 8. Two TRs, each with one closed shell of 6 TFs.
    const ExtractResult r = extract(build(two_cubes(0), 0));
    const Brep& b = r.brep;
    REQUIRE(r.verify.ok());
    CHECK(b.num_faces() == 11);
    CHECK(b.num_regions() == 2);
    CHECK(shells_ok(b));
    const auto inter = faces_between(b, 7, 8);
    REQUIRE(inter.size() == 1);
    CHECK(face_triangles(b, inter[0]).size() == 2);
    CHECK(faces_between(b, 8, 7) == inter);
    CHECK(faces_between(b, 7, kNoTag).size() == 5);
    CHECK(faces_between(b, kNoTag, 8).size() == 5);
    // Normals point out of the region of smaller id (DESIGN.md): the interface faces from 7 to 8.
    CHECK(face_side_tags(b, inter[0]) == std::pair<Tag, Tag>{8, 7});
    // A square TF is bounded by one loop of 4 TEs.
    CHECK(face_boundary(b, inter[0]).size() == 4);
    for (std::uint32_t s = 0; s < b.num_shells(); ++s) {
        CHECK(shell_faces(b, ShellId(s)).size() == 6);
        CHECK(shell_check(b, ShellId(s)).closed);
        CHECK(shell_check(b, ShellId(s)).genus == 0);
    }
}

TEST_CASE("remesh keeps tags, volumes and patches, and maps new triangles to TFs", "[api][remesh]") {
    std::vector<std::string> lines;
    Options opt;
    opt.remesh.plc.max_volume = 0.005;
    opt.log = [&](std::string_view stage, std::string_view msg) { lines.push_back(std::string(stage) + ": " + std::string(msg)); };
    const RemeshOutput out = remesh_volume(build(two_cubes(1), 1, true), opt);
    CHECK(out.report.ok());
    // -Y keeps the 2 triangles per square; TetGen rejects points that encroach on them, so a coarse
    // cube may get no interior point: at least the 6 tets per cube.
    CHECK(out.mesh.num_cells() >= 12);
    CHECK(!lines.empty());
    CHECK(std::any_of(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("remesh: TetGen", 0) == 0; }));

    // Tags and volumes: each cube has volume 1.
    const auto vols = tag_volumes(out.mesh);
    REQUIRE(vols.size() == 2);
    CHECK(vols[0].first == 7);
    CHECK(vols[0].second == Approx(1).epsilon(1e-12));
    CHECK(vols[1].first == 8);
    CHECK(vols[1].second == Approx(1).epsilon(1e-12));

    // Every new triangle lies on a TF; the areas per TF add up to the unit squares (11 TFs).
    REQUIRE(out.facet_face.size() == out.mesh.num_facets());
    std::vector<double> area(out.brep.num_faces(), 0);
    for (std::uint32_t f = 0; f < out.mesh.num_facets(); ++f) {
        const FaceId tf = out.facet_face[FacetId(f)];
        REQUIRE(tf.valid());
        area[tf.value] += triangle_area(out.mesh, FacetId(f));
    }
    for (double a : area) CHECK(a == Approx(1).epsilon(1e-12));

    // Patch tag 101 carried to the new triangles of the x = 0 TF, only there; the others get the
    // tags generated above it per region pair: (7, 8) 102, (7, outside) 103, (8, outside) 104.
    const auto patch = faces_with_surface_tag(out.brep, 101);
    REQUIRE(patch.size() == 1);
    for (std::uint32_t f = 0; f < out.mesh.num_facets(); ++f) {
        const FaceId tf = out.facet_face[FacetId(f)];
        const auto [a, b] = face_side_tags(out.brep, tf);
        const Tag want = tf == patch[0] ? 101 : a != kNoTag && b != kNoTag ? 102 : (a == 7 || b == 7) ? 103 : 104;
        CHECK(out.mesh.facet_tag[FacetId(f)] == want);
    }
    CHECK(out.mesh.surface_names.at(102) == "7|8");
    CHECK(out.mesh.surface_names.at(104) == "8|outside");

    // As arrays, 1-based.
    const MeshArrays a = to_arrays(out, 1);
    CHECK(a.points.size() == 3 * out.mesh.points.size());
    CHECK(*std::min_element(a.tets.begin(), a.tets.end()) == 1);
    CHECK(*std::max_element(a.tets.begin(), a.tets.end()) == std::int64_t(out.mesh.points.size()));
    CHECK(std::set<Tag>(a.tet_tags.begin(), a.tet_tags.end()) == std::set<Tag>{7, 8});
    CHECK(a.triangle_face.size() == out.mesh.num_facets());

    const Quality q = tet_quality(out.mesh);
    CHECK(q.tets == out.mesh.num_cells());
    CHECK(q.inverted == 0);
    CHECK(q.min_dihedral > 0);
}

TEST_CASE("quality of the regular tet and of a flat one", "[api][quality]") {
    // Regular tet: dihedral acos(1/3) = 70.53 deg, radius-edge sqrt(6)/4 = 0.612.
    const std::vector<double> xyz{1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
    std::vector<std::int32_t> tet{0, 1, 2, 3};
    const CellBlock<std::int32_t> cells[] = {{CellType::tet, tet, {}}};
    Quality q = tet_quality(volume_mesh_from_arrays<std::int32_t>(xyz, cells, {}));
    if (q.inverted) {
        std::swap(tet[1], tet[2]);
        const CellBlock<std::int32_t> c2[] = {{CellType::tet, tet, {}}};
        q = tet_quality(volume_mesh_from_arrays<std::int32_t>(xyz, c2, {}));
    }
    CHECK(q.inverted == 0);
    CHECK(q.min_dihedral == Approx(std::acos(1.0 / 3) * 180 / M_PI));
    CHECK(q.max_radius_edge == Approx(std::sqrt(6.0) / 4));
}
