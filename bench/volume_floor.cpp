// Speed of the volume front end against its floor: read a volume mesh, then (a) the bare
// floor: key every cell face by its sorted corners and sort the keys; (b) extract_boundary.
// Usage: meshbrep_bench_volume MESH [repeats] [--floor-only | --threads N] [--default-heap]. Prints seconds and the
// counts; --floor-only skips extract_boundary (scripts/bench: the floor's own time and peak memory);
// --threads N runs extract_boundary on N threads (default 1; the floor is always one thread).
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "meshbrep/boundary.hpp"
#include "floor_input.hpp"
#include "meshbrep/read.hpp"
#include "util/stopwatch.hpp"

using namespace meshbrep;


// The floor: the faces of the tets (and the other kinds, as 4-id keys) sorted once.
static std::size_t sort_face_keys(const VolumeMesh& m) {
    struct Key {
        std::uint32_t k[4];
        std::uint32_t owner;
    };
    static const int tet[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    std::vector<Key> keys;
    keys.reserve(4 * m.num_cells());
    for (std::uint32_t c = 0; c < m.num_cells(); ++c) {
        auto ns = m.cell_nodes[CellId(c)];
        if (m.cell_type[CellId(c)] != CellType::tet) continue;
        for (int f = 0; f < 4; ++f) {
            Key key{{ns[tet[f][0]].value, ns[tet[f][1]].value, ns[tet[f][2]].value, 0xffffffffu}, c * 8 + f};
            std::sort(key.k, key.k + 3);
            keys.push_back(key);
        }
    }
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
        if (a.k[0] != b.k[0]) return a.k[0] < b.k[0];
        if (a.k[1] != b.k[1]) return a.k[1] < b.k[1];
        if (a.k[2] != b.k[2]) return a.k[2] < b.k[2];
        if (a.k[3] != b.k[3]) return a.k[3] < b.k[3];
        return a.owner < b.owner;
    });
    std::size_t single = 0;
    for (std::size_t i = 0; i < keys.size();) {
        std::size_t j = i + 1;
        while (j < keys.size() && std::equal(keys[j].k, keys[j].k + 4, keys[i].k)) ++j;
        single += j - i == 1;
        i = j;
    }
    return single;
}

int main(int argc, char** argv) {
    const bool default_heap = bench::take_default_heap(argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s MESH [repeats] [--floor-only | --threads N] [--default-heap]\n", argv[0]);
        return 2;
    }
    int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
    const bool floor_only = argc > 3 && std::string_view(argv[3]) == "--floor-only";
    const unsigned threads = argc > 4 && std::string_view(argv[3]) == "--threads" ? unsigned(std::atoi(argv[4])) : 1;
    Stopwatch t0;
    MeshInput in = bench::floor_read(argv[1], default_heap);
    double read = t0.seconds();
    if (!in.is_volume()) {
        std::fprintf(stderr, "%s: not a volume mesh\n", argv[1]);
        return 2;
    }
    const auto& m = std::get<VolumeMesh>(in.mesh);
    double floor = 1e30, extract = 1e30;
    std::size_t single = 0;
    VolumeBoundary vb;
    for (int r = 0; r < repeats; ++r) {
        t0.restart();
        single = sort_face_keys(m);
        floor = std::min(floor, t0.seconds());
        if (floor_only) continue;
        t0.restart();
        vb = extract_boundary(m, threads);
        extract = std::min(extract, t0.seconds());
    }
    std::printf("%s: %zu nodes, %zu cells, %zu facets\n", argv[1], m.points.size(), m.num_cells(), m.num_facets());
    if (floor_only) {
        std::printf("time read      %10.6f s\ntime sort      %10.6f s (%zu unshared tet faces)\ntime total     %10.6f s\n",
                    read, floor, single, read + floor);
        return 0;
    }
    std::printf("read %.3f s; sort face keys %.3f s (%zu unshared tet faces); extract_boundary %.3f s (%u threads)\n",
                read, floor, single, extract, threads);
    std::printf("floor (read + sort) %.3f s, read + extract_boundary %.3f s: ratio %.2f\n", read + floor,
                read + extract, (read + extract) / (read + floor));
    const auto& rep = vb.report;
    std::printf("MFs %zu: boundary %llu, interface %llu, sheet %llu; regions %zu; inverted %llu degenerate %llu "
                "duplicate %llu unused nodes %llu unmatched facets %llu hanging %llu\n",
                vb.surface.num_triangles(), (unsigned long long)rep.boundary_faces,
                (unsigned long long)rep.interface_faces, (unsigned long long)rep.sheet_faces, vb.region_tag.size(),
                (unsigned long long)rep.inverted_cells, (unsigned long long)rep.degenerate_cells,
                (unsigned long long)rep.duplicate_cells, (unsigned long long)rep.unused_nodes,
                (unsigned long long)rep.unmatched_facets, (unsigned long long)rep.hanging_nodes);
    for (std::uint32_t r = 0; r < vb.region_tag.size(); ++r)
        std::printf("  region %u: tag %d, volume %.17g\n", r, vb.region_tag[RegionId(r)], vb.region_volume[RegionId(r)]);
    for (const auto& n : rep.notes) std::printf("note: %s\n", n.c_str());
    return 0;
}
