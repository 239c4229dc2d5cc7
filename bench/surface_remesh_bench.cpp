// Surface-remeshing benchmark (not a ctest test; scripts/bench-loop runs it for its scaling table):
//   meshbrep_bench_surface_remesh MESH H[,H...] [RUNS] [REF]
// Extracts MESH's BRep (its features as `extract` finds them, or lent by the volume mesh REF as
// `remesh --features-from REF` does), then for each H times RUNS runs of
// surface_sizes + remesh_surface on one thread (the `surface:` stage of `remesh --size H` without
// the BRep rebuilt on it or the distance check) and prints one line per H with the medians: the
// output triangles, wall seconds and the thread's CPU seconds.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/features.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/surface_remesh.hpp"
#include "util/stopwatch.hpp"

using namespace meshbrep;

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: meshbrep_bench_surface_remesh MESH H[,H...] [RUNS] [REF]\n");
        return 2;
    }
    const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
    MeshInput in = read_mesh(argv[1]);
    if (argc > 4) {
        MeshInput ref = read_mesh(argv[4]);
        if (!in.is_volume() || !ref.is_volume()) {
            std::fprintf(stderr, "%s, %s: a reference needs two volume meshes\n", argv[1], argv[4]);
            return 2;
        }
        lend_features(std::get<VolumeMesh>(in.mesh), argv[1], std::get<VolumeMesh>(ref.mesh), argv[4], {});
    }
    const ExtractResult ex = in.is_volume() ? extract_volume(std::get<VolumeMesh>(in.mesh)) : extract_soup(std::get<PolygonSoup>(in.mesh));
    if (!ex.verify.ok()) {
        std::fprintf(stderr, "%s: the BRep fails verification\n", argv[1]);
        return 1;
    }
    std::printf("input %s: %zu TF, %zu triangles\n", argv[1], ex.brep.num_faces(), ex.brep.mesh.num_triangles());
    for (std::string list = argv[2]; !list.empty();) {
        const std::size_t comma = list.find(',');
        const double h = std::atof(list.substr(0, comma).c_str());
        list = comma == std::string::npos ? "" : list.substr(comma + 1);
        std::vector<double> wall, cpu;
        std::size_t triangles = 0;
        for (int r = 0; r < runs; ++r) {
            const Stopwatch watch;
            const double cpu0 = thread_cpu_now();
            SurfaceSizingOptions sizing;
            sizing.size = h;
            const SurfaceSizes sizes = surface_sizes(ex.brep, sizing);
            const RemeshedSurface s = remesh_surface(ex.brep, {.size = h, .sizes = sizes, .threads = 1});
            cpu.push_back(thread_cpu_now() - cpu0);
            wall.push_back(watch.seconds());
            triangles = s.mesh.num_triangles();
        }
        std::printf("h %.6g triangles %zu seconds %.4f cpu %.4f fastest %.4f\n", h, triangles, bench::median(wall), bench::median(cpu),
                    *std::min_element(wall.begin(), wall.end()));
        std::fflush(stdout);
    }
    return 0;
}
