// Field-transfer benchmark (not a ctest test; scripts/bench-transfer runs it):
//   meshbrep_bench_transfer OLD NEW [RUNS] [THREADS] [MODES]
// OLD gets what a solver carries: a node field u (3 components, a displacement linear in space)
// and two cell fields, p (a scalar) and s (a 6-component stress tensor), smooth and not integral.
// Prints one line with the median of RUNS of each stage: building the per-region BVHs (and the
// face adjacency the walks use), locating NEW's nodes in them, sampling NEW's cells (the 5-point
// rule), carrying the three fields there, their report, the whole transfer_fields in average and,
// with MODES both (default) or conservative, in conservative mode (MODES average: that one only).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include "bench_stats.hpp"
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

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: meshbrep_bench_transfer OLD NEW [RUNS] [THREADS] [average|conservative|both]\n");
        return 2;
    }
    const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
    const unsigned threads = argc > 4 ? unsigned(std::atoi(argv[4])) : 0;
    const char* modes = argc > 5 ? argv[5] : "both";
    const bool run_average = std::strcmp(modes, "conservative") != 0, run_conservative = std::strcmp(modes, "average") != 0;
    VolumeMesh old_mesh = read_volume(argv[1]);
    const VolumeMesh new_mesh = read_volume(argv[2]);
    MeshField u{3, {}}, p{1, {}}, s{6, {}};
    for (const Point& x : old_mesh.points)
        u.values.insert(u.values.end(), {1e-3 * x[0] - 2e-3 * x[1], 3e-3 * x[2], 1e-3 * (x[0] + x[1] + x[2])});
    for (CellId c : old_mesh.cell_ids()) {
        Point x{0, 0, 0};
        for (MeshVertexId v : old_mesh.cell_nodes[c])
            for (int k = 0; k < 3; ++k) x[k] += old_mesh.points[v][k] / double(old_mesh.cell_nodes[c].size());
        p.values.push_back(1e5 * (1 + x[0] * x[1]));
        s.values.insert(s.values.end(), {100 * x[0], -50 * x[1], 20 * x[2] * x[2], x[0] * x[1], x[1] * x[2], x[2] * x[0]});
    }
    old_mesh.node_fields["u"] = u;
    old_mesh.cell_fields["p"] = p;
    old_mesh.cell_fields["s"] = s;

    std::vector<double> build, locate, sample, carry, report, average, conservative;
    for (int r = 0; r < runs; ++r) {
        Stopwatch watch;
        io::Scratch scratch;  // as transfer_fields: one for every stage
        const detail::Locators loc = detail::build_locators(old_mesh, threads, scratch);
        build.push_back(watch.lap());
        const auto sites = detail::locate_nodes(loc, new_mesh, threads, scratch);
        locate.push_back(watch.lap());
        const auto samples = detail::sample_cells(loc, new_mesh, CellTransfer::average, threads, scratch);
        sample.push_back(watch.lap());
        const MeshField nu = detail::interpolate_nodes(loc, sites, u, false, threads);
        const MeshField np = detail::average_cells(samples, p, false, threads, scratch);
        const MeshField ns = detail::average_cells(samples, s, false, threads, scratch);
        carry.push_back(watch.lap());
        std::vector<FieldRegionReport> rows;
        const std::vector<double> vo = detail::tet_volumes(old_mesh), vn = detail::tet_volumes(new_mesh);
        detail::report_field("u", false, false, old_mesh, vo, u, new_mesh, vn, nu, threads, rows);
        detail::report_field("p", true, false, old_mesh, vo, p, new_mesh, vn, np, threads, rows);
        detail::report_field("s", true, false, old_mesh, vo, s, new_mesh, vn, ns, threads, rows);
        report.push_back(watch.lap());
        for (auto [mode, out, on] : {std::tuple{CellTransfer::average, &average, run_average},
                                     std::tuple{CellTransfer::conservative, &conservative, run_conservative}}) {
            if (!on) continue;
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
    auto median_or_0 = [](const std::vector<double>& v) { return v.empty() ? 0.0 : bench::median(v); };  // a mode not run: 0
    std::printf("build %.4f locate %.4f sample %.4f carry %.4f report %.4f average %.4f conservative %.4f\n",
                bench::median(build), bench::median(locate), bench::median(sample), bench::median(carry), bench::median(report),
                median_or_0(average), median_or_0(conservative));
    return 0;
}
