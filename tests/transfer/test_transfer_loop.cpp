// The solver state of a deformed loop mesh (tests/data/loop/SOURCES.md: T linear in space, eps per
// region, sig = 100 x centroid x; meta.json has T's coefficients and the integrals) carried onto
// `meshbrep remesh --size` of it: T exact at every new node, eps unchanged in each region, sig's integral per region
// within 1% (average) and kept to 1e-9 (conservative).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "meshbrep/read.hpp"
#include "meshbrep/transfer.hpp"

using namespace meshbrep;

namespace {

VolumeMesh read_volume(const std::string& path) {
    MeshInput in = read_mesh(path);
    REQUIRE(in.is_volume());
    return std::get<VolumeMesh>(std::move(in.mesh));
}

const FieldRegionReport& row(const TransferReport& r, const std::string& field, Tag region) {
    for (const auto& x : r.rows)
        if (x.field == field && x.region == region) return x;
    FAIL("no report row for " << field << " in region " << region);
    return r.rows.front();
}

}  // namespace

TEST_CASE("a deformed loop mesh's fields carried onto its remesh", "[transfer][loop]") {
    const std::string name = "two_cubes_twisted";  // the loop cases whose input carries the fields: this and tube_twisted
    const std::string dir = std::string(MESHBREP_TEST_DATA) + "/loop/" + name;
    std::ifstream meta_file(dir + "/meta.json");
    const nlohmann::json meta = nlohmann::json::parse(meta_file);
    const std::string out = std::string(MESHBREP_TEST_OUT) + "/transfer_loop_" + name + ".msh";
    std::ostringstream cmd;
    cmd << MESHBREP_CLI << " remesh " << dir << "/input.msh -o " << out << " --features-from " << dir
        << "/reference.msh --size " << meta["size"].get<double>() << " --quality 1.4 --no-fields > " << out << ".log 2>&1";
    REQUIRE(std::system(cmd.str().c_str()) == 0);
    const VolumeMesh old_mesh = read_volume(dir + "/input.msh");
    const VolumeMesh remeshed = read_volume(out);
    const auto& c = meta["T"];
    auto T_at = [&](const Point& p) {
        return c[0].get<double>() + c[1].get<double>() * p[0] + c[2].get<double>() * p[1] + c[3].get<double>() * p[2];
    };
    REQUIRE(old_mesh.node_fields.count("T"));
    REQUIRE(old_mesh.cell_fields.count("eps"));
    REQUIRE(old_mesh.cell_fields.count("sig"));

    VolumeMesh average = remeshed, conservative = remeshed;
    const TransferReport ra = transfer_fields(old_mesh, average);
    TransferOptions conserve;
    conserve.cell_mode = CellTransfer::conservative;
    const TransferReport rc = transfer_fields(old_mesh, conservative, conserve);

    const MeshField& new_T = average.node_fields.at("T");
    for (MeshVertexId v : average.points.ids()) {
        const double want = T_at(average.points[v]);
        CHECK(std::abs(new_T.values[v.value] - want) <= 1e-9 * std::abs(want));
    }
    for (const auto& [tag, eps] : meta["eps"].items()) {
        const Tag t = std::stoi(tag);
        for (const VolumeMesh* m : {&average, &conservative}) {
            const MeshField& e = m->cell_fields.at("eps");
            for (CellId cell : m->cell_ids())
                if (m->cell_tag[cell] == t) CHECK(e.values[cell.value] == Approx(eps.get<double>()).epsilon(1e-6));
        }
        CHECK(row(ra, "eps", t).min_after == row(ra, "eps", t).max_after);
    }
    for (const auto& [tag, integral] : meta["sig_integral"].items()) {
        const Tag t = std::stoi(tag);
        const double want = integral.get<double>();
        CHECK(row(ra, "sig", t).integral_before == Approx(want).epsilon(1e-9));
        CHECK(std::abs(row(ra, "sig", t).integral_after / want - 1) < 0.01);
        CHECK(std::abs(row(rc, "sig", t).integral_after / row(rc, "sig", t).integral_before - 1) < 1e-9);
    }
}
