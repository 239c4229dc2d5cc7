// remesh on hand-built BReps: TetGen in a child process, region tags and TF markers mapped back,
// the surface tags and the TE chains in the output, verification; TetGen failures become
// TetgenError and never kill the caller.
#include <catch2/catch.hpp>

#include <signal.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <set>
#include <string>

#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/remesh.hpp"
#include "remesh_fixtures.hpp"
#include "remesh/tetgen_run.hpp"

using namespace meshbrep;
using meshbrep::test::problems;

TEST_CASE("a cube keeps its 12 boundary triangles, its tag and its volume", "[remesh]") {
    const Brep b = test::cube_brep(7);
    const RemeshResult r = remesh(b);
    INFO(problems(r.report));
    REQUIRE(r.report.ok());
    CHECK(r.report.switches.find('Y') != std::string::npos);
    CHECK(r.mesh.num_cells() >= 5);  // a cube needs 5 or 6 tets without inner points
    for (Tag t : r.mesh.cell_tag) CHECK(t == 7);
    REQUIRE(r.mesh.num_facets() == 12);
    // No input surface tags: every side is a boundary of region 7, one generated tag "7|outside".
    std::set<std::uint32_t> faces;
    for (FacetId f : r.mesh.facet_ids()) {
        CHECK(r.mesh.facet_tag[f] == 1);
        faces.insert(r.facet_face[f].value);
    }
    CHECK(faces == std::set<std::uint32_t>{0, 1, 2, 3, 4, 5});
    CHECK(r.mesh.surface_names == std::map<Tag, std::string>{{1, "7|outside"}});
    REQUIRE(r.report.regions.size() == 1);
    CHECK(r.report.regions[0].volume == Approx(1.0).epsilon(1e-12));
    CHECK(r.report.regions[0].tets == r.mesh.num_cells());
}

TEST_CASE("two cubes: the interface separates the two tags, volumes kept", "[remesh]") {
    // Sides cut into 8 x 8 squares: fine enough for TetGen to refine inside without splitting them.
    const Brep b = test::two_cubes_brep(8);
    RemeshOptions o;
    o.quality = 1.4;
    o.plc.max_volume = 0.01;
    const RemeshResult r = remesh(b, o);
    INFO(problems(r.report));
    REQUIRE(r.report.ok());
    CHECK(r.mesh.num_cells() >= 200);  // volume 2 in tets of at most 0.01
    REQUIRE(r.report.regions.size() == 2);
    CHECK(r.report.regions[0].attribute == 1);
    CHECK(r.report.regions[1].attribute == 2);
    CHECK(r.report.regions[0].volume == Approx(1.0).epsilon(1e-12));
    CHECK(r.report.regions[1].volume == Approx(1.0).epsilon(1e-12));
    // The boundary is kept: 11 TFs x 128 MFs.
    CHECK(r.mesh.num_facets() == 11 * 128);
    CHECK(r.report.max_radius_edge <= 1.4 + 1e-6);
}

TEST_CASE("per-region maximum volume refines only that region", "[remesh]") {
    RemeshOptions o;
    o.plc.region_max_volume = {{2, 0.001}};
    const RemeshResult r = remesh(test::two_cubes_brep(8), o);
    REQUIRE(r.report.ok());
    CHECK(r.report.regions[1].tets >= 1000);
    CHECK(double(r.report.regions[1].tets) > 1.5 * double(r.report.regions[0].tets));
}

TEST_CASE("refining the surface still covers every TF and keeps the volumes", "[remesh]") {
    RemeshOptions o;
    o.refine_surface = true;
    o.plc.max_volume = 0.002;
    o.quality = 1.5;
    const RemeshResult r = remesh(test::two_cubes_brep(), o);
    INFO(problems(r.report));
    REQUIRE(r.report.ok());
    CHECK(r.mesh.num_facets() > 22);
    CHECK(r.report.switches.find('Y') == std::string::npos);
}

TEST_CASE("a region left out is a hole in the one around it", "[remesh]") {
    RemeshOptions o;
    o.plc.skip_regions = {2};
    const RemeshResult r = remesh(test::nested_cubes_brep(), o);
    INFO(problems(r.report));
    REQUIRE(r.report.ok());
    REQUIRE(r.report.regions.size() == 1);
    CHECK(r.report.regions[0].volume == Approx(26.0).epsilon(1e-12));
    for (Tag t : r.mesh.cell_tag) CHECK(t == 1);
    CHECK(r.mesh.num_facets() == 24);

    const RemeshResult all = remesh(test::nested_cubes_brep());
    REQUIRE(all.report.ok());
    CHECK(all.report.regions[1].volume == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("raw TetGen switches are validated", "[remesh][bad]") {
    RemeshOptions o;
    o.tetgen = "q1.2; rm -rf";
    CHECK_THROWS_AS(remesh(test::cube_brep(), o), InvalidInput);
    o.tetgen = std::string(1, 'r');  // not = "r": GCC 12 false -Wrestrict (bug 105329)
    CHECK_THROWS_AS(remesh(test::cube_brep(), o), InvalidInput);
    o.tetgen = "O2T1e-12";
    CHECK(remesh(test::cube_brep(), o).report.ok());
}

TEST_CASE("a PLC check failure stops remesh before TetGen with the TFs named", "[remesh][bad]") {
    const Brep b = test::overlapping_boxes_brep();
    try {
        remesh(b);
        FAIL("no error");
    } catch (const InvalidInput& e) {
        CHECK(std::string(e.what()).find("intersects itself") != std::string::npos);
        CHECK(std::string(e.what()).find("TF") != std::string::npos);
    }
}

TEST_CASE("TetGen crashing on a self-intersecting input is a TetgenError; the caller lives on", "[remesh][tetgen][bad]") {
    // The overlapping boxes handed to TetGen unchecked: TetGen 1.5.0 either throws 3
    // (self-intersection) or dies of a segmentation fault in its child process.
    const Brep b = test::overlapping_boxes_brep();
    RemeshOptions o;
    o.check = false;
    try {
        remesh(b, o);
        FAIL("no error");
    } catch (const TetgenError& e) {
        INFO(e.what());
        CHECK((e.code() == 3 || e.code() == -1));
        CHECK(std::string(e.what()).size() > 10);
    }
}

TEST_CASE("TetGen aborting on a flat input is a TetgenError naming the abort", "[remesh][tetgen][bad]") {
    // Two triangles of the square z = 0: TetGen's exactinit asserts maxz > 0 and calls abort().
    test::BoxBrepBuilder bb;
    const RegionId r = bb.region(1);
    bb.quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, RegionId(), r);
    const Brep b = bb.finish();
    const Plc plc = build_plc(b);
    try {
        run_tetgen(plc, "pzQ");
        FAIL("no error");
    } catch (const TetgenError& e) {
        INFO(e.what());
        CHECK(e.code() == -1);
        CHECK(std::string(e.what()).find("crashed") != std::string::npos);
        CHECK(std::string(e.what()).find("maxz") != std::string::npos);  // TetGen's last words
    }
}

TEST_CASE("run_tetgen on a cube: positive tets, input points first", "[tetgen]") {
    const Brep b = test::cube_brep();
    const Plc plc = build_plc(b);
    const TetgenMesh tm = run_tetgen(plc, "pzQAY");
    REQUIRE(tm.tets.size() >= 5);
    REQUIRE(tm.points.size() >= 8);
    for (std::size_t i = 0; i < tm.input_point.size(); ++i) CHECK(tm.points[i] == plc.points[tm.input_point[i]]);
    for (const auto& t : tm.tets) {
        const auto& a = tm.points[t[0]];
        const auto& bb = tm.points[t[1]];
        const auto& c = tm.points[t[2]];
        const auto& d = tm.points[t[3]];
        const double ux = bb[0] - a[0], uy = bb[1] - a[1], uz = bb[2] - a[2];
        const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
        const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
        const double det = ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
        CHECK(det > 0);
    }
    CHECK(tm.timings.tetgen >= 0);
    CHECK(tm.timings.total >= tm.timings.tetgen);
}

TEST_CASE("run_tetgen: the started callback sees the live child; when it throws, TetGen is stopped", "[tetgen]") {
    const Plc plc = build_plc(test::cube_brep());
    int seen = -1;
    bool alive = false;
    run_tetgen(plc, "pzQ", [&](int pid) { seen = pid, alive = ::kill(pid, 0) == 0; });
    CHECK(seen > 0);
    CHECK(alive);  // not reaped before the callback returns
    // A kill by the callback (as the self-intersection test beside TetGen does) is a TetGen error.
    // (Switch a1e-5 asks for ~10^5 tets: TetGen cannot be done before the signal arrives.)
    CHECK_THROWS_AS(run_tetgen(plc, "pzQa1e-5", [](int pid) { ::kill(pid, SIGKILL); }), TetgenError);
    CHECK_THROWS_AS(run_tetgen(plc, "pzQ", [](int) { throw std::runtime_error("stop"); }), std::runtime_error);
}

TEST_CASE("remesh: with_mesh gets the tagged mesh beside the verification; what it throws comes out", "[remesh]") {
    RemeshOptions o;
    std::size_t tets = 0;
    bool tagged = false;
    o.with_mesh = [&](const RemeshResult& res) {
        const VolumeMesh& m = res.mesh;
        tets = m.num_cells();
        tagged = std::all_of(m.cell_tag.begin(), m.cell_tag.end(), [](Tag t) { return t == 7; }) &&  // cube_brep's tag
                 res.facet_face.size() == m.num_facets() &&
                 std::all_of(m.facet_tag.begin(), m.facet_tag.end(), [](Tag t) { return t == 1; });
    };
    const RemeshResult r = remesh(test::cube_brep(), o);
    CHECK(r.report.ok());
    CHECK(tets == r.mesh.num_cells());
    CHECK(tets >= 5);
    CHECK(tagged);
    o.with_mesh = [](const RemeshResult&) { throw IoError("out.msh", 0, "write failed (disk full?)"); };
    CHECK_THROWS_AS(remesh(test::cube_brep(), o), IoError);
}

TEST_CASE("TetGen's arrays through the pipe (no data file) give the same mesh", "[tetgen]") {
    // Two unit cubes in tets of at most 2e-5: some 65k tets, a result (> 1.5 MB) bigger than the
    // pipe's buffer, so that the child writes while this process reads.
    const Brep b = test::two_cubes_brep(4);
    RemeshOptions o;
    o.quality = 1.4;
    o.plc.max_volume = 2e-5;
    const Plc plc = build_plc(b, o.plc);
    const std::string sw = remesh_switches(plc, o);
    auto arrays = [&](detail::TetgenRun& run) {
        TetgenMesh tm;
        run = detail::run_tetgen_into(plc, sw, {}, [&](const detail::TetgenCounts& n) {
            tm.points.resize(n.points);
            tm.tets.resize(n.tets);
            tm.tet_attribute.resize(n.tets * n.attributes);
            tm.triangles.resize(n.triangles);
            tm.triangle_marker.resize(n.triangles);
            return detail::TetgenArrays{tm.points.data(), tm.tets.data(), tm.tet_attribute.data(), tm.triangles.data(),
                                        tm.triangle_marker.data()};
        });
        return tm;
    };
    detail::TetgenRun file_run, pipe_run;
    const TetgenMesh by_file = arrays(file_run);
    const RemeshResult r_file = remesh(b, o);
    ::setenv("MESHBREP_TETGEN_PIPE", "1", 1);
    const TetgenMesh by_pipe = arrays(pipe_run);
    const RemeshResult r_pipe = remesh(b, o);
    ::unsetenv("MESHBREP_TETGEN_PIPE");
    CHECK(std::string(file_run.transfer) != "pipe");
    CHECK(std::string(pipe_run.transfer) == "pipe");
    REQUIRE(by_file.tets.size() > 50000);
    CHECK(by_pipe.points == by_file.points);
    CHECK(by_pipe.tets == by_file.tets);
    CHECK(by_pipe.tet_attribute == by_file.tet_attribute);
    CHECK(by_pipe.triangles == by_file.triangles);
    CHECK(by_pipe.triangle_marker == by_file.triangle_marker);
    INFO(problems(r_pipe.report));
    REQUIRE(r_pipe.report.ok());
    CHECK(r_pipe.mesh.points.raw() == r_file.mesh.points.raw());
    CHECK(r_pipe.mesh.cell_nodes.items() == r_file.mesh.cell_nodes.items());
    CHECK(r_pipe.mesh.cell_tag.raw() == r_file.mesh.cell_tag.raw());
    CHECK(r_pipe.mesh.facet_nodes.items() == r_file.mesh.facet_nodes.items());
    CHECK(r_pipe.mesh.facet_tag.raw() == r_file.mesh.facet_tag.raw());
}

TEST_CASE("the verification finds broken results: faces shared thrice, unmarked or marked twice, wrong sides", "[remesh]") {
    using Catch::Matchers::Contains;
    const Brep b = test::two_cubes_brep(2);
    const RemeshResult good = remesh(b);
    REQUIRE(good.report.ok());
    const Plc plc = build_plc(b);
    auto verify = [&](RemeshResult r) {
        r.report = {};
        verify_remesh(b, plc, true, r);
        return problems(r.report);
    };
    CHECK(verify(good).empty());
    {  // Tet 0 twice: its inner faces are on three tets (and its region's volume is off).
        RemeshResult r = good;
        const auto c = r.mesh.cell_nodes[CellId(0)];
        r.mesh.cell_nodes.push_row(std::vector<MeshVertexId>(c.begin(), c.end()));
        r.mesh.cell_type.push_back(CellType::tet);
        r.mesh.cell_tag.push_back(r.mesh.cell_tag[CellId(0)]);
        r.cell_region.push_back(r.cell_region[CellId(0)]);
        CHECK_THAT(verify(r), Contains(" faces shared by 3+ tets;"));
    }
    {  // Output triangle 0 twice.
        RemeshResult r = good;
        const auto c = r.mesh.facet_nodes[FacetId(0)];
        r.mesh.facet_nodes.push_row(std::vector<MeshVertexId>(c.begin(), c.end()));
        r.mesh.facet_tag.push_back(r.mesh.facet_tag[FacetId(0)]);
        r.facet_face.push_back(r.facet_face[FacetId(0)]);
        CHECK_THAT(verify(r), Contains("1 triangles marked twice"));
    }
    {  // The last output triangle dropped: its face is on tets but carries no marker.
        RemeshResult r = good;
        r.mesh.facet_nodes.offsets().pop_back();
        r.mesh.facet_nodes.items().resize(r.mesh.facet_nodes.items().size() - 3);
        r.mesh.facet_tag.raw().pop_back();
        r.facet_face.raw().pop_back();
        CHECK_THAT(verify(r), Contains("1 boundary faces without a TF marker") || Contains("1 faces between two regions without a TF marker"));
    }
    {  // A triangle on no tet.
        RemeshResult r = good;
        const std::uint32_t n = std::uint32_t(r.mesh.points.size());
        r.mesh.points.push_back({5, 5, 5});
        r.mesh.points.push_back({6, 5, 5});
        r.mesh.points.push_back({5, 6, 5});
        r.mesh.facet_nodes.push_row(std::vector<MeshVertexId>{MeshVertexId(n), MeshVertexId(n + 1), MeshVertexId(n + 2)});
        r.mesh.facet_tag.push_back(1);
        r.facet_face.push_back(FaceId(0));
        CHECK_THAT(verify(r), Contains("1 marked triangles on no tet"));
    }
    {  // Every tet in region 0: the interface triangles and the second cube's sides have the wrong
       // regions on their sides; the first of them in face order is named.
        RemeshResult r = good;
        for (auto& x : r.cell_region.raw()) x = RegionId(0);
        CHECK_THAT(verify(r), Contains("output triangles separate other regions than their TF's (first: TF "));
    }
}

namespace {

// two_cubes_brep's TFs: 0-4 the sides of region 0 (tag 1), 5-9 those of region 1 (tag 2), 10 the
// interface. Some sides carry input tags (10 "left", 11 unnamed, 20 "right"), the rest none.
const std::vector<Tag> kTwoCubesTags = {10, 10, 11, kNoTag, kNoTag, 20, 20, kNoTag, kNoTag, kNoTag, kNoTag};
const std::map<Tag, std::string> kTwoCubesNames = {{10, "left"}, {20, "right"}};

}  // namespace

TEST_CASE("remesh: the triangles carry the input's surface tags, a TF without one its region pair's", "[remesh][tags]") {
    const Brep b = test::with_surface_tags(test::two_cubes_brep(2), kTwoCubesTags, kTwoCubesNames);
    // Generated above the largest input tag (20), in the order of the pairs: (1,2), (1,outside),
    // (2,outside).
    const std::vector<Tag> want = {10, 10, 11, 22, 22, 20, 20, 23, 23, 23, 21};
    for (bool refine : {false, true}) {
        RemeshOptions o;
        o.refine_surface = refine;
        if (refine) o.plc.max_volume = 0.005, o.quality = 1.3;
        o.region_names = {{1, "steel"}};
        const RemeshResult r = remesh(b, o);
        INFO(problems(r.report) << (refine ? "refined" : "kept"));
        REQUIRE(r.report.ok());
        REQUIRE(r.face_tag.raw() == want);
        std::map<Tag, std::size_t> per_tag;
        for (FacetId f : r.mesh.facet_ids()) {
            REQUIRE(r.facet_face[f].valid());
            CHECK(r.mesh.facet_tag[f] == want[r.facet_face[f].value]);
            ++per_tag[r.mesh.facet_tag[f]];
        }
        // 8 MFs per TF with the boundary kept; more with it refined.
        if (!refine) CHECK(per_tag == std::map<Tag, std::size_t>{{10, 16}, {11, 8}, {20, 16}, {21, 8}, {22, 16}, {23, 24}});
        else CHECK(r.mesh.num_facets() > 88);
        CHECK(per_tag.size() == 6);
        CHECK(r.mesh.surface_names ==
              std::map<Tag, std::string>{{10, "left"}, {20, "right"}, {21, "1|2"}, {22, "1|outside"}, {23, "2|outside"}});
        CHECK(r.mesh.region_names == o.region_names);
        for (CellId c : r.mesh.cell_ids()) CHECK(r.mesh.cell_tag[c] == (r.cell_region[c].value == 0 ? 1 : 2));
    }
}

TEST_CASE("remesh: a cavity's interface and an untagged outer boundary get tags of their own", "[remesh][tags]") {
    // nested_cubes_brep: TFs 0-5 the outer box (region tag 1, outside), 6-11 the cavity (2 in 1).
    std::vector<Tag> tags(12, kNoTag);
    tags[0] = 5;  // one outer side tagged, unnamed
    const Brep b = test::with_surface_tags(test::nested_cubes_brep(), tags);
    const RemeshResult r = remesh(b);
    INFO(problems(r.report));
    REQUIRE(r.report.ok());
    for (FacetId f : r.mesh.facet_ids()) {
        const std::uint32_t tf = r.facet_face[f].value;
        CHECK(r.mesh.facet_tag[f] == (tf == 0 ? 5 : tf < 6 ? 7 : 6));  // (1,2) -> 6, (1,outside) -> 7
    }
    CHECK(r.mesh.surface_names == std::map<Tag, std::string>{{6, "1|2"}, {7, "1|outside"}});
    // Without region tags the pairs are named by TR id + 1, the tags the tets carry.
    Brep untagged = test::nested_cubes_brep();
    untagged.region_tag.raw().assign(2, kNoTag);
    const FaceTags ft = output_face_tags(untagged);
    CHECK(ft.names == std::map<Tag, std::string>{{1, "1|2"}, {2, "1|outside"}});
}

TEST_CASE("remesh: the TVs and TE chains in the output's points, the boundary kept or refined", "[remesh][edges]") {
    // Two unit cubes of 6 tets each, tags 1 and 2: 12 TVs, 20 TEs, 11 TFs.
    VolumeMesh vm;
    auto node = [](int i, int j, int k) { return MeshVertexId(std::uint32_t((k * 2 + j) * 3 + i)); };
    for (int k = 0; k <= 1; ++k)
        for (int j = 0; j <= 1; ++j)
            for (int i = 0; i <= 2; ++i) vm.points.push_back({double(i), double(j), double(k)});
    // Each cube in 6 tets around its diagonal (Kuhn), positively oriented.
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    const bool odd[6] = {false, true, true, false, false, true};
    for (int i = 0; i < 2; ++i)
        for (int q = 0; q < 6; ++q) {
            int c[3] = {i, 0, 0};
            std::vector<MeshVertexId> nodes{node(c[0], c[1], c[2])};
            for (int s = 0; s < 3; ++s) {
                c[perms[q][s]] += 1;
                nodes.push_back(node(c[0], c[1], c[2]));
            }
            if (odd[q]) std::swap(nodes[2], nodes[3]);
            vm.cell_type.push_back(CellType::tet);
            vm.cell_nodes.push_row(nodes);
            vm.cell_tag.push_back(Tag(i + 1));
        }
    const ExtractResult ex = extract_volume(vm);
    const Brep& b = ex.brep;
    REQUIRE(b.num_vertices() == 12);
    REQUIRE(b.num_edges() == 20);
    for (bool refine : {false, true}) {
        RemeshOptions o;
        o.refine_surface = refine;
        if (refine) o.plc.max_volume = 0.002, o.quality = 1.2;
        const RemeshResult r = remesh(b, o);
        INFO(problems(r.report) << (refine ? "refined" : "kept"));
        REQUIRE(r.report.ok());
        REQUIRE(r.vertex_node.size() == b.num_vertices());
        REQUIRE(r.edge_nodes.size() == b.num_edges());
        const auto& P = r.mesh.points;
        for (VertexId v : b.vertex_mesh_vertex.ids()) {
            REQUIRE(r.vertex_node[v].valid());
            CHECK(P[r.vertex_node[v]] == b.mesh.points[b.vertex_mesh_vertex[v]]);
        }
        // The output triangles' edges, to find each chain's pieces among them.
        std::set<std::pair<std::uint32_t, std::uint32_t>> tri_edges;
        for (FacetId f : r.mesh.facet_ids()) {
            const auto c = r.mesh.facet_nodes[f];
            for (int k = 0; k < 3; ++k)
                tri_edges.insert(std::minmax(c[k].value, c[(k + 1) % 3].value));
        }
        std::size_t pieces = 0;
        for (EdgeId e : b.edge_ends.ids()) {
            const auto chain = r.edge_nodes[e];
            const auto mv = b.edge_chain[e];
            REQUIRE(chain.size() >= mv.size());
            if (!refine) CHECK(chain.size() == mv.size());
            pieces += chain.size() - 1;
            CHECK(chain.front() == r.vertex_node[b.edge_ends[e][0]]);
            CHECK(chain.back() == r.vertex_node[b.edge_ends[e][1]]);
            // Each piece an edge of an output triangle; together as long as the TE (a straight line
            // of length 1 here), every point on it.
            const Point a = b.mesh.points[mv.front()], d = sub(b.mesh.points[mv.back()], a);
            double length = 0;
            for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
                CHECK(tri_edges.count(std::minmax(chain[i].value, chain[i + 1].value)) == 1);
                length += norm(sub(P[chain[i + 1]], P[chain[i]]));
                CHECK(norm(cross(sub(P[chain[i]], a), d)) < 1e-12);
            }
            CHECK(length == Approx(norm(d)).epsilon(1e-12));
        }
        if (refine) CHECK(pieces > b.num_edges());  // TetGen split some of the TEs' MEs
        else CHECK(pieces == b.num_edges());
    }
}
