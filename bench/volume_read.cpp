// Read-speed benchmark (not a ctest test): build/bench_volume_read FILE [REPEATS]. Reports the time to
// load (and gunzip) the file and the time to parse it, best of REPEATS, wall and CPU, in MB/s.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/read/file_bytes.hpp"
#include "io/read/readers.hpp"
#include "util/stopwatch.hpp"

using namespace meshbrep;


int main(int argc, char** argv) {
    if (argc < 2) { std::fprintf(stderr, "usage: bench_volume_read FILE [REPEATS]\n"); return 2; }
    std::string path = argv[1];
    int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
    std::string ext = io::extension_of(path);
    auto reader = ext == "msh" ? io::read_msh : ext == "vtu" ? io::read_vtu : ext == "vtk" ? io::read_vtk
                : ext == "inp" ? io::read_abaqus : ext == "mesh" ? io::read_medit : io::read_tetgen;
    double best_load[2] = {1e9, 1e9}, best_parse[2] = {1e9, 1e9};
    std::size_t bytes = 0, cells = 0;
    for (int r = 0; r < repeats; ++r) {
        Stopwatch wall;
        const double c0 = cpu_now();
        const io::FileBytes loaded = io::load_file(path);
        const std::string_view data = loaded.view();
        const double load_wall = wall.lap(), c1 = cpu_now();
        MeshInput in = reader(path, data, {});
        const double parse_wall = wall.lap(), c2 = cpu_now();
        bytes = data.size();
        if (reader == io::read_tetgen)  // the siblings are loaded and parsed too
            for (const char* sib : {".ele", ".face"}) {
                std::string p = path.substr(0, path.rfind('.')) + sib;
                std::error_code ec;
                if (p != path && std::filesystem::exists(p, ec)) bytes += std::filesystem::file_size(p, ec);
            }
        cells = std::get<VolumeMesh>(in.mesh).num_cells();
        best_load[0] = std::min(best_load[0], load_wall), best_load[1] = std::min(best_load[1], c1 - c0);
        best_parse[0] = std::min(best_parse[0], parse_wall), best_parse[1] = std::min(best_parse[1], c2 - c1);
    }
    double mb = static_cast<double>(bytes) / 1e6;
    std::printf("%s: %.1f MB, %zu cells\n  load: wall %.3f s, cpu %.3f s\n  parse: wall %.3f s (%.0f MB/s), cpu %.3f s (%.0f MB/s)\n",
                path.c_str(), mb, cells, best_load[0], best_load[1], best_parse[0], mb / best_parse[0], best_parse[1],
                mb / best_parse[1]);
}
