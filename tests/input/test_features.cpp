// Features that travel with the mesh: a deformed mesh takes its BRep from a reference with the
// same node ids (features_of + classify_surface), or from its file's own $Entities, never from
// angles the deformation destroyed. Expected counts are the CAD models' (tests/data/cad-truth/*/
// truth.json, written by the CAD kernel, not by meshbrep).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/features.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/write_brep.hpp"

using namespace meshbrep;

namespace {

const std::string kData = MESHBREP_TEST_DATA;

VolumeMesh read_volume(const std::string& path) {
    MeshInput in = read_mesh(path);
    REQUIRE(in.is_volume());
    return std::get<VolumeMesh>(std::move(in.mesh));
}

Summary truth_counts(const std::string& name) {
    std::ifstream f(kData + "/cad-truth/" + name + "/truth.json");
    const auto j = nlohmann::json::parse(f);
    const auto& c = j["counts"];
    Summary s;
    s.tf = c["tf"];
    s.te = c["te"];
    s.ts = c["ts"];
    s.tr = c["tr"];
    return s;
}

bool same_counts(const Summary& a, const Summary& b) { return a.tf == b.tf && a.te == b.te && a.ts == b.ts && a.tr == b.tr; }

// A forming step: twist by TURN radians about the z axis through (cx, cy) over the height, squash
// the height by SQUASH, shear x by SHEAR per unit height, bend by BEND (y moves with x^2). Smooth
// and one to one, so no tet inverts; the crease angles of flat faces change everywhere.
void deform(VolumeMesh& m, double turn, double squash, double shear, double bend) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const Point& p : m.points)
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    const double cx = (lo[0] + hi[0]) / 2, cy = (lo[1] + hi[1]) / 2, h = hi[2] - lo[2];
    for (Point& p : m.points.raw()) {
        const double t = (p[2] - lo[2]) / h;
        const double a = turn * t, x = p[0] - cx, y = p[1] - cy;
        const double xr = cx + x * std::cos(a) - y * std::sin(a), yr = cy + x * std::sin(a) + y * std::cos(a);
        p = {xr + shear * t * h, yr + bend * (xr - cx) * (xr - cx), lo[2] + squash * (p[2] - lo[2])};
    }
}

}  // namespace

TEST_CASE("features from the undeformed mesh: every cad-truth volume keeps its BRep through a deformation",
          "[features]") {
    const std::string name = GENERATE(as<std::string>{}, "box_with_void", "cube", "cylinder", "tube", "two_cubes",
                                      "two_cubes_hex");
    INFO(name);
    const VolumeMesh ref = read_volume(kData + "/cad-truth/" + name + "/volume.msh");
    const ExtractResult r = extract_volume(ref, {.crease_deg = 30});
    REQUIRE(r.verify.ok());
    REQUIRE(same_counts(summary(r.brep), truth_counts(name)));
    REQUIRE(r.mesh_vertex_node.size() == r.brep.mesh.num_vertices());

    VolumeMesh def = ref;
    deform(def, std::numbers::pi / 2, 0.4, 0.3, 0.4);
    def.features = features_of(r, "the reference");
    const ExtractResult d = extract_volume(def, {.crease_deg = 30});
    REQUIRE(d.verify.ok());
    CHECK(d.features == "the reference");
    CHECK(summary(d.brep) == summary(r.brep));
    // the same entities, adjacency and classification, MF by MF and ME by ME (same cells: same MFs)
    CHECK(d.brep.mesh_face_face == r.brep.mesh_face_face);
    CHECK(d.brep.face_regions == r.brep.face_regions);
    CHECK(d.brep.edge_chain == r.brep.edge_chain);
    CHECK(d.brep.vertex_mesh_vertex == r.brep.vertex_mesh_vertex);
    CHECK(d.brep.loop_uses == r.brep.loop_uses);
    CHECK(d.brep.shell_uses == r.brep.shell_uses);
    CHECK(d.brep.region_tag == r.brep.region_tag);
}

TEST_CASE("features from the reference: the shared deformed meshes get the CAD model's BRep, the angles do not",
          "[features]") {
    for (auto [loop, model] : {std::pair{"two_cubes_twisted", "two_cubes"}, std::pair{"tube_twisted", "tube"}}) {
        INFO(loop);
        const std::string dir = kData + "/loop/" + loop;
        const VolumeMesh ref = read_volume(dir + "/reference.msh");
        VolumeMesh def = read_volume(dir + "/input.msh");
        const ExtractResult by_angles = extract_volume(def);
        CHECK_FALSE(same_counts(summary(by_angles.brep), truth_counts(model)));  // the angles lose the features
        CHECK(by_angles.features == "angles");
        def.features = features_of(extract_volume(ref), "reference.msh");
        const ExtractResult d = extract_volume(def);
        REQUIRE(d.verify.ok());
        CHECK(same_counts(summary(d.brep), truth_counts(model)));
        CHECK(d.features == "reference.msh");
    }
}

TEST_CASE("features from a reference: a boundary triangle the reference does not have is an error naming it",
          "[features][bad]") {
    const VolumeMesh ref = read_volume(kData + "/cad-truth/cube/volume.msh");
    const ExtractResult r = extract_volume(ref);
    VolumeMesh def = ref;
    // drop the first cell: its faces inside the cube become boundary triangles the reference lacks
    VolumeMesh cut;
    cut.points = def.points;
    for (CellId c : def.cell_ids()) {
        if (c.value == 0) continue;
        cut.cell_type.push_back(def.cell_type[c]);
        cut.cell_nodes.push_row(def.cell_nodes[c]);
        cut.cell_tag.push_back(def.cell_tag[c]);
    }
    cut.features = features_of(r, "REF.msh");
    CHECK_THROWS_WITH(extract_volume(cut, {.input_name = "IN.msh"}),
                      Catch::Matchers::StartsWith("IN.msh: ") && Catch::Matchers::Contains("of REF.msh"));
    // a surface result has no node ids to lend
    ExtractResult surface = r;
    surface.mesh_vertex_node.clear();
    CHECK_THROWS_AS(features_of(surface, "S"), InvalidInput);
}

TEST_CASE("features from the file's own entities: an MSH 4.1 BRep file, deformed, reads its BRep back",
          "[features][msh]") {
    const std::string name = GENERATE(as<std::string>{}, "two_cubes", "tube", "box_with_void");
    INFO(name);
    const VolumeMesh ref = read_volume(kData + "/cad-truth/" + name + "/volume.msh");
    const ExtractResult r = extract_volume(ref);
    REQUIRE(same_counts(summary(r.brep), truth_counts(name)));
    // the BRep as MSH 4.1 entities with the tets (what extract --msh writes for a volume input)
    const std::string path = std::string(MESHBREP_TEST_OUT) + "/features_" + name + ".msh";
    VolumeCells cells{&ref, r.cell_region, r.mesh_vertex_node};
    MshOptions o;
    o.volume = &cells;
    write_msh(path, r.brep, o);
    VolumeMesh back = read_volume(path);
    REQUIRE_FALSE(back.features.empty());
    CHECK(back.features.source == "the entities of " + path);
    deform(back, std::numbers::pi / 2, 0.4, 0.3, 0.4);
    const ExtractResult by_angles_lost = [&] {
        VolumeMesh plain = back;
        plain.features = {};
        return extract_volume(plain);
    }();
    const ExtractResult d = extract_volume(back);
    REQUIRE(d.verify.ok());
    CHECK(d.features == "the entities of " + path);
    CHECK(same_counts(summary(d.brep), truth_counts(name)));
    CHECK(d.brep.num_vertices() == r.brep.num_vertices());
    CHECK(d.brep.num_loops() == r.brep.num_loops());
    if (name == "two_cubes") CHECK_FALSE(same_counts(summary(by_angles_lost.brep), truth_counts(name)));
}
