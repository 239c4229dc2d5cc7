// Field-transfer benchmark (not a ctest test; scripts/bench-transfer runs it):
//   meshbrep_bench_transfer OLD NEW [RUNS] [THREADS]
// OLD gets a node field T linear in space and a cell field sig = 100 x centroid x; prints one line
// per measurement with the median of RUNS: building the per-region BVHs, locating NEW's nodes in
// them, the whole transfer_fields in average and in conservative mode.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "meshbrep/read.hpp"
#include "meshbrep/transfer.hpp"
#include "transfer/transfer_stages.hpp"
#include "util/stopwatch.hpp"

using namespace meshbrep;

namespace {

VolumeMesh read_volume(const char* path) {
    MeshInput in = read_mesh(path);
    if (!in.is_volume()) {
        std::fprintf(stderr, "%s: not a volume mesh\n", path);
        std::exit(2);
    }
    return std::get<VolumeMesh>(std::move(in.mesh));
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: meshbrep_bench_transfer OLD NEW [RUNS] [THREADS]\n");
        return 2;
    }
    const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
    const unsigned threads = argc > 4 ? unsigned(std::atoi(argv[4])) : 0;
    VolumeMesh old_mesh = read_volume(argv[1]);
    const VolumeMesh new_mesh = read_volume(argv[2]);
    MeshField T, sig;
    for (const Point& p : old_mesh.points) T.values.push_back(300 + 50 * p[0] - 20 * p[1] + 5 * p[2]);
    for (CellId c : old_mesh.cell_ids()) {
        double x = 0;
        for (MeshVertexId v : old_mesh.cell_nodes[c]) x += old_mesh.points[v][0];
        sig.values.push_back(100 * x / double(old_mesh.cell_nodes[c].size()));
    }
    old_mesh.node_fields["T"] = T;
    old_mesh.cell_fields["sig"] = sig;

    std::vector<double> build, locate, average, conservative;
    for (int r = 0; r < runs; ++r) {
        Stopwatch watch;
        detail::Locators loc;
        for (auto& [tag, tets] : detail::tets_by_region(old_mesh)) loc.emplace(tag, detail::TetLocator(old_mesh, std::move(tets)));
        build.push_back(watch.lap());
        const auto sites = detail::locate_nodes(loc, new_mesh, threads);
        locate.push_back(watch.lap());
        for (auto [mode, out] : {std::pair{CellTransfer::average, &average}, std::pair{CellTransfer::conservative, &conservative}}) {
            VolumeMesh target = new_mesh;
            TransferOptions o;
            o.cell_mode = mode;
            o.threads = threads;
            watch.lap();
            transfer_fields(old_mesh, target, o);
            out->push_back(watch.lap());
        }
    }
    std::printf("old_cells %zu new_cells %zu new_nodes %zu threads %u runs %d\n", old_mesh.num_cells(),
                new_mesh.num_cells(), new_mesh.points.size(), threads, runs);
    std::printf("build %.4f locate %.4f average %.4f conservative %.4f\n", median(build), median(locate),
                median(average), median(conservative));
    return 0;
}
