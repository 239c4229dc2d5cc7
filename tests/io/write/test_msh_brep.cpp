// MSH 4.1 writer on hand-built boxes (test_msh_brep_fixtures.hpp): entities, signs, node
// placement and element classification, read back by a small ASCII reader written here.
#include <catch2/catch.hpp>

#include <cstring>
#include <set>
#include <sstream>

#include "meshbrep/errors.hpp"
#include "test_msh_brep_fixtures.hpp"

using namespace meshbrep;

namespace {

struct Entity {
    int tag = 0;
    std::vector<double> box;
    std::vector<long> physicals, bounds;
};

struct Block {
    int dim = 0, tag = 0, type = 0;
    std::vector<std::vector<long>> rows;  // nodes: {tag}; elements: {tag, nodes...}
    std::vector<Point> coords;
};

struct Msh {
    std::map<std::pair<int, long>, std::string> names;
    std::array<std::vector<Entity>, 4> entities;
    std::vector<Block> nodes, elements;
    long num_nodes = 0, num_elements = 0;
};

// Reads the ASCII MSH 4.1 our writer produces (no parametric nodes, tokens separated by spaces).
Msh read_ascii(const std::string& text) {
    std::istringstream in(text);
    Msh m;
    std::string word;
    while (in >> word) {
        if (word == "$PhysicalNames") {
            int n;
            in >> n;
            for (int i = 0; i < n; ++i) {
                int d;
                long t;
                std::string name;
                in >> d >> t;
                std::getline(in, name);
                m.names[{d, t}] = name.substr(name.find('"') + 1, name.rfind('"') - name.find('"') - 1);
            }
        } else if (word == "$Entities") {
            std::size_t count[4];
            in >> count[0] >> count[1] >> count[2] >> count[3];
            for (int d = 0; d < 4; ++d)
                for (std::size_t i = 0; i < count[d]; ++i) {
                    Entity e;
                    in >> e.tag;
                    e.box.resize(d == 0 ? 3 : 6);
                    for (double& x : e.box) in >> x;
                    std::size_t np;
                    in >> np;
                    e.physicals.resize(np);
                    for (long& p : e.physicals) in >> p;
                    if (d > 0) {
                        std::size_t nb;
                        in >> nb;
                        e.bounds.resize(nb);
                        for (long& b : e.bounds) in >> b;
                    }
                    m.entities[d].push_back(e);
                }
        } else if (word == "$Nodes" || word == "$Elements") {
            const bool nodes = word == "$Nodes";
            std::size_t blocks, total, lo, hi;
            in >> blocks >> total >> lo >> hi;
            (nodes ? m.num_nodes : m.num_elements) = static_cast<long>(total);
            for (std::size_t b = 0; b < blocks; ++b) {
                Block blk;
                std::size_t n;
                in >> blk.dim >> blk.tag >> blk.type >> n;
                const int per_row = nodes ? 1 : 1 + std::map<int, int>{{15, 1}, {1, 2}, {2, 3}, {4, 4}, {5, 8}, {6, 6}, {7, 5}}[blk.type];
                for (std::size_t i = 0; i < n; ++i) {
                    std::vector<long> row(per_row);
                    for (long& x : row) in >> x;
                    blk.rows.push_back(row);
                }
                if (nodes)
                    for (std::size_t i = 0; i < n; ++i) {
                        Point p;
                        in >> p[0] >> p[1] >> p[2];
                        blk.coords.push_back(p);
                    }
                (nodes ? m.nodes : m.elements).push_back(blk);
            }
        }
    }
    return m;
}

std::string msh_text(const Brep& b, const MshOptions& o = {}) {
    std::ostringstream out;
    write_msh(out, b, o);
    return out.str();
}

// Count of nodes written in blocks of dimension d.
long nodes_in_dim(const Msh& m, int d) {
    long n = 0;
    for (const auto& b : m.nodes) n += b.dim == d ? static_cast<long>(b.rows.size()) : 0;
    return n;
}

long elements_of_type(const Msh& m, int type) {
    long n = 0;
    for (const auto& b : m.elements) n += b.type == type ? static_cast<long>(b.rows.size()) : 0;
    return n;
}

}  // namespace

TEST_CASE("cube: entities are the BRep, with Gmsh's signs", "[msh]") {
    auto model = fixture::cube(2);
    const Brep& b = model.brep;
    REQUIRE(summary(b) == Summary{.tv = 8, .te = 12, .tl = 6, .tf = 6, .ts = 1, .tr = 1});
    const Msh m = read_ascii(msh_text(b));
    CHECK(m.entities[0].size() == 8);
    CHECK(m.entities[1].size() == 12);
    CHECK(m.entities[2].size() == 6);
    CHECK(m.entities[3].size() == 1);
    // Curves: start TV positive, end TV negative.
    for (std::uint32_t e = 0; e < 12; ++e) {
        const auto ends = b.edge_ends[EdgeId(e)];
        CHECK(m.entities[1][e].bounds == std::vector<long>{long(ends[0].value) + 1, -long(ends[1].value) - 1});
    }
    // Surfaces: the loop's TEUs; every side of a closed box uses each TE once each way overall.
    std::map<long, int> use_sum;
    for (std::uint32_t f = 0; f < 6; ++f) {
        const auto& bounds = m.entities[2][f].bounds;
        REQUIRE(bounds.size() == 4);
        auto uses = b.loop_uses[LoopId(f)];
        for (int k = 0; k < 4; ++k) {
            CHECK(std::abs(bounds[k]) == long(uses[k].edge.value) + 1);
            CHECK((bounds[k] < 0) == uses[k].reversed);
            use_sum[std::abs(bounds[k])] += bounds[k] > 0 ? 1 : -1;
        }
    }
    for (auto [e, sum] : use_sum) CHECK(sum == 0);
    // The volume: every side's normal points out of the cube, so all six are positive.
    CHECK(m.entities[3][0].bounds == std::vector<long>{1, 2, 3, 4, 5, 6});
    CHECK(m.entities[3][0].box == std::vector<double>{0, 0, 0, 1, 1, 1});
    CHECK(m.entities[3][0].physicals == std::vector<long>{7});
}

TEST_CASE("cube: each node once, in the entity of lowest dimension", "[msh]") {
    // n = 2: the surface grid has 6*2^2 + 2 = 26 MVs: 8 corners, one mid-point per box edge (12),
    // one centre per side (6); 48 triangles, 2 lines per TE.
    auto model = fixture::cube(2);
    const Msh m = read_ascii(msh_text(model.brep));
    CHECK(m.num_nodes == 26);
    CHECK(nodes_in_dim(m, 0) == 8);
    CHECK(nodes_in_dim(m, 1) == 12);
    CHECK(nodes_in_dim(m, 2) == 6);
    std::set<long> tags;
    for (const auto& blk : m.nodes)
        for (std::size_t i = 0; i < blk.rows.size(); ++i) {
            CHECK(tags.insert(blk.rows[i][0]).second);
            CHECK(blk.coords[i] == model.brep.mesh.points[MeshVertexId(std::uint32_t(blk.rows[i][0] - 1))]);
        }
    CHECK(m.num_elements == 8 + 24 + 48);
    CHECK(elements_of_type(m, 15) == 8);
    CHECK(elements_of_type(m, 1) == 24);
    CHECK(elements_of_type(m, 2) == 48);
    // A corner node sits in a point block; the centre of a side in its surface block.
    for (const auto& blk : m.nodes)
        for (const auto& row : blk.rows) {
            const Point& p = model.brep.mesh.points[MeshVertexId(std::uint32_t(row[0] - 1))];
            int halves = 0;
            for (double x : p) halves += x == 0.5;
            CHECK(blk.dim == halves);
        }
    // Lines follow their TE's chain; triangles keep their orientation.
    for (const auto& blk : m.elements) {
        if (blk.type == 1) {
            auto chain = model.brep.edge_chain[EdgeId(std::uint32_t(blk.tag - 1))];
            for (std::size_t i = 0; i < blk.rows.size(); ++i) {
                CHECK(blk.rows[i][1] == long(chain[i].value) + 1);
                CHECK(blk.rows[i][2] == long(chain[i + 1].value) + 1);
            }
        }
        if (blk.type == 2) {
            auto tris = model.brep.face_mesh_faces[FaceId(std::uint32_t(blk.tag - 1))];
            REQUIRE(tris.size() == blk.rows.size());
            for (std::size_t i = 0; i < tris.size(); ++i)
                for (int k = 0; k < 3; ++k)
                    CHECK(blk.rows[i][1 + k] == long(model.brep.mesh.triangles[tris[i]][k].value) + 1);
        }
    }
}

TEST_CASE("two blocks: the shared side is positive for the left block, negative for the right", "[msh]") {
    auto model = fixture::two_blocks(1);
    const Brep& b = model.brep;
    REQUIRE(summary(b) == Summary{.tv = 12, .te = 20, .tl = 11, .tf = 11, .ts = 2, .tr = 2});
    const Msh m = read_ascii(msh_text(b));
    CHECK(m.entities[3][0].bounds == std::vector<long>{1, 2, 3, 4, 5, 6});
    CHECK(m.entities[3][1].bounds == std::vector<long>{-6, 7, 8, 9, 10, 11});
    CHECK(m.entities[3][0].physicals == std::vector<long>{100});
    CHECK(m.entities[3][1].physicals == std::vector<long>{107});
    CHECK(m.entities[3][1].box == std::vector<double>{1, 0, 0, 2, 1, 1});
    CHECK(m.entities[2][5].physicals == std::vector<long>{2});
    CHECK(m.entities[2][0].physicals == std::vector<long>{1});
    CHECK(m.names.at({2, 1}) == "outer");
    CHECK(m.names.at({2, 2}) == "interface");
    CHECK(m.names.size() == 2);  // no region names in a surface BRep
    MshOptions o;
    o.region_names = {{100, "steel"}, {107, "copper"}};
    const Msh named = read_ascii(msh_text(b, o));
    CHECK(named.names.at({3, 100}) == "steel");
    CHECK(named.names.at({3, 107}) == "copper");
}

TEST_CASE("volume cells are written on their TRs; inner nodes in the volume blocks", "[msh][volume]") {
    // n = 2: 5 x 3 x 3 grid nodes = 45; not on the surface: (x, 0.5, 0.5) for x = 0.5 and 1.5
    // (x = 1 is on the shared side), one inside each block. 8 hexes per block.
    auto model = fixture::two_blocks(2);
    VolumeMesh vol;
    VolumeCells cells;
    fixture::add_hexes(vol, cells.cell_region, model, {0, 0, 0}, {1, 1, 1}, 0, 100);
    fixture::add_hexes(vol, cells.cell_region, model, {1, 0, 0}, {2, 1, 1}, 1, 107);
    vol.region_names = {{100, "left"}};
    REQUIRE(vol.points.size() == 45);
    cells.mesh = &vol;
    MshOptions o;
    o.volume = &cells;
    const Msh m = read_ascii(msh_text(model.brep, o));
    CHECK(m.num_nodes == 45);
    CHECK(nodes_in_dim(m, 3) == 2);
    CHECK(elements_of_type(m, 5) == 16);
    for (const auto& blk : m.nodes)
        if (blk.dim == 3) {
            REQUIRE(blk.coords.size() == 1);
            CHECK(blk.coords[0] == Point{blk.tag == 1 ? 0.5 : 1.5, 0.5, 0.5});
        }
    for (const auto& blk : m.elements)
        if (blk.type == 5) CHECK(blk.rows.size() == 8);
    CHECK(m.names.at({3, 100}) == "left");

    SECTION("the same with the volume's nodes in another order, through surface_node") {
        VolumeMesh shuffled = vol;
        const std::uint32_t n = static_cast<std::uint32_t>(vol.points.size());
        for (std::uint32_t i = 0; i < n; ++i) shuffled.points[MeshVertexId(n - 1 - i)] = vol.points[MeshVertexId(i)];
        for (auto& c : shuffled.cell_nodes.items()) c = MeshVertexId(n - 1 - c.value);
        VolumeCells sc = cells;
        sc.mesh = &shuffled;
        for (std::uint32_t m2 = 0; m2 < model.brep.mesh.num_vertices(); ++m2)
            sc.surface_node.push_back(MeshVertexId(n - 1 - m2));
        o.volume = &sc;
        const Msh s = read_ascii(msh_text(model.brep, o));
        CHECK(s.num_nodes == 45);
        CHECK(nodes_in_dim(s, 0) == 12);
        CHECK(nodes_in_dim(s, 3) == 2);
        for (const auto& blk : s.nodes)
            for (std::size_t i = 0; i < blk.rows.size(); ++i)
                CHECK(blk.coords[i] == shuffled.points[MeshVertexId(std::uint32_t(blk.rows[i][0] - 1))]);

        const std::string with_map = msh_text(model.brep, o);
        sc.surface_node.clear();  // not the identity: found by coordinates, the same file
        CHECK(msh_text(model.brep, o) == with_map);
        shuffled.points.push_back(model.brep.mesh.points[MeshVertexId(0)]);  // two coincident nodes
        CHECK_THROWS_AS(msh_text(model.brep, o), InvalidInput);       // ambiguous: refused
    }
}

TEST_CASE("binary MSH: header, then the same sections", "[msh][binary]") {
    auto model = fixture::cube(1);
    MshOptions o;
    o.binary = true;
    const std::string bin = msh_text(model.brep, o);
    REQUIRE(bin.rfind("$MeshFormat\n4.1 1 8\n", 0) == 0);
    std::int32_t one = 0;
    std::memcpy(&one, bin.data() + 20, 4);
    CHECK(one == 1);
    CHECK(bin.substr(24, 15) == "\n$EndMeshFormat");
    CHECK(bin.size() > 13);
    CHECK(bin.substr(bin.size() - 13) == "$EndElements\n");
    // $Entities: 4 size_t counts, then point 1 as int tag and 3 doubles.
    const auto at = bin.find("$Entities\n") + 10;
    std::uint64_t counts[4];
    std::memcpy(counts, bin.data() + at, sizeof counts);
    CHECK(counts[0] == 8);
    CHECK(counts[1] == 12);
    CHECK(counts[2] == 6);
    CHECK(counts[3] == 1);
}

TEST_CASE("untagged regions get physical volumes by TR id; non-positive tags are reported", "[msh]") {
    auto model = fixture::two_blocks(1);
    model.brep.region_tag = IdVector<RegionId, Tag>(2, kNoTag);
    Msh m = read_ascii(msh_text(model.brep));
    CHECK(m.entities[3][0].physicals == std::vector<long>{1});
    CHECK(m.entities[3][1].physicals == std::vector<long>{2});
    model.brep.region_tag[RegionId(1)] = 0;
    model.brep.region_tag[RegionId(0)] = 5;
    std::ostringstream out;
    const auto notes = write_msh(out, model.brep);
    REQUIRE(notes.size() == 1);
    CHECK(notes[0].find("region tag 0") != std::string::npos);
    m = read_ascii(out.str());
    CHECK(m.entities[3][0].physicals == std::vector<long>{5});
    CHECK(m.entities[3][1].physicals.empty());
}

TEST_CASE("inconsistent BRep tables are refused", "[msh][errors]") {
    auto model = fixture::cube(1);
    Brep broken = model.brep;
    broken.shell_uses.items()[0].face = FaceId(99);
    CHECK_THROWS_AS(msh_text(broken), InvalidInput);
    broken = model.brep;
    broken.mesh.triangles[MeshFaceId(0)][1] = MeshVertexId(1000);
    CHECK_THROWS_AS(msh_text(broken), InvalidInput);
    CHECK_THROWS_AS(write_msh("/nonexistent-dir/x.msh", model.brep), IoError);
}
