// Writes the hand-built boxes of test_msh_brep_fixtures.hpp as MSH (ASCII and binary), VTU and
// the BRep JSON (write_brep_json) into a folder, for the Python checks with Gmsh's and meshio's own readers.
#include <filesystem>
#include <iostream>

#include "meshbrep/json.hpp"
#include "test_msh_brep_fixtures.hpp"

using namespace meshbrep;

namespace {

void write_all(const std::string& prefix, const Brep& b, const VolumeCells* cells) {
    MshOptions msh;
    msh.volume = cells;
    write_msh(prefix + ".msh", b, msh);
    msh.binary = true;
    write_msh(prefix + ".bin.msh", b, msh);
    VtuOptions vtu;
    vtu.volume = cells;
    write_vtu(prefix + ".vtu", b, vtu);
    vtu.binary = false;
    write_vtu(prefix + ".ascii.vtu", b, vtu);
    write_brep_json(prefix + ".json", b);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: " << argv[0] << " OUTPUT_DIR\n";
        return 2;
    }
    const std::string dir = argv[1];
    std::filesystem::create_directories(dir);
    write_all(dir + "/cube", fixture::cube(2).brep, nullptr);
    write_all(dir + "/two_blocks", fixture::two_blocks(2).brep, nullptr);
    auto model = fixture::two_blocks(2);
    VolumeMesh vol;
    VolumeCells cells;
    fixture::add_hexes(vol, cells.cell_region, model, {0, 0, 0}, {1, 1, 1}, 0, 100);
    fixture::add_hexes(vol, cells.cell_region, model, {1, 0, 0}, {2, 1, 1}, 1, 107);
    vol.region_names = {{100, "left"}, {107, "right"}};
    cells.mesh = &vol;
    write_all(dir + "/two_blocks_hex", model.brep, &cells);
    return 0;
}
