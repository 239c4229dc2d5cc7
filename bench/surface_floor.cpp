// Floor of the surface front end: the project's reader, a weld of exactly coincident
// corners (open-addressing hash of the coordinate bits) and one sort of the (edge key, triangle)
// pairs: the least any extractor does before it knows an edge's triangles. O(n) + O(n log n).
// With --naive, the naive program the front end is compared with instead ("read it, weld it with a
// hash table and std::sort its edge keys"): glibc's default heap, the weld a std::unordered_map
// from the point to its welded id, and std::sort of the bare edge keys, three per triangle side
// (the project's reader still: a naive one would only make the program slower).
// Usage: meshbrep_bench_surface MESH [--default-heap | --naive] (bench/floor_input.hpp). Prints
// `time read|weld|adjacency|total S s` and the counts.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "floor_input.hpp"
#include "meshbrep/read.hpp"
#include "util/stopwatch.hpp"

using namespace meshbrep;


// Welded index of every soup point (first occurrence wins); returns the welded count.
static std::uint32_t weld(const PolygonSoup& soup, std::vector<std::uint32_t>& index) {
    constexpr std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();
    const std::size_t n = soup.points.size();
    const std::size_t mask = std::bit_ceil(std::max<std::size_t>(2 * n, 16)) - 1;
    std::vector<std::uint32_t> slot(mask + 1, empty);  // welded id, or empty
    std::vector<std::uint32_t> first;                   // soup index of each welded vertex
    first.reserve(n);
    index.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const Point& p = soup.points[MeshVertexId(i)];
        std::uint64_t h = 0;
        for (double c : p) h = (h ^ std::bit_cast<std::uint64_t>(c + 0.0)) * 0x100000001b3ULL + (h >> 29);
        std::size_t s = (h ^ (h >> 31)) & mask;
        while (slot[s] != empty && soup.points[MeshVertexId(first[slot[s]])] != p) s = (s + 1) & mask;
        if (slot[s] == empty) {
            slot[s] = static_cast<std::uint32_t>(first.size());
            first.push_back(i);
        }
        index[i] = slot[s];
    }
    const auto welded = static_cast<std::uint32_t>(first.size());
    return welded;
}

// The naive weld: a std::unordered_map from the point (its coordinates' bits, -0 as +0) to its
// welded id.
static std::uint32_t weld_naive(const PolygonSoup& soup, std::vector<std::uint32_t>& index) {
    struct Hash {
        std::size_t operator()(const Point& p) const {
            std::size_t h = 0;
            for (double c : p) h = h * 1000003u ^ std::hash<double>{}(c + 0.0);
            return h;
        }
    };
    struct Equal {
        bool operator()(const Point& a, const Point& b) const { return a == b; }  // == holds for -0 and +0
    };
    std::unordered_map<Point, std::uint32_t, Hash, Equal> ids;
    ids.reserve(soup.points.size());
    index.resize(soup.points.size());
    for (std::uint32_t i = 0; i < soup.points.size(); ++i)
        index[i] = ids.try_emplace(soup.points[MeshVertexId(i)], static_cast<std::uint32_t>(ids.size())).first->second;
    return static_cast<std::uint32_t>(ids.size());
}

// The key (low vertex << 32) | high vertex of side K of a polygon with CORNERS, by welded ids.
template <class Corners>
static std::uint64_t side_key(const std::vector<std::uint32_t>& index, const Corners& corners, std::size_t k) {
    const std::uint64_t a = index[corners[k].value], b = index[corners[(k + 1) % corners.size()].value];
    return std::min(a, b) << 32 | std::max(a, b);
}

static void print_times(double read, double weld, double adjacency) {
    std::printf("time read      %10.6f s\ntime weld      %10.6f s\ntime adjacency %10.6f s\ntime total     %10.6f s\n",
                read, weld, adjacency, read + weld + adjacency);
}

// The naive adjacency: every polygon side's key, std::sort, distinct keys counted.
static std::size_t sort_edge_keys_naive(const PolygonSoup& soup, const std::vector<std::uint32_t>& index) {
    std::vector<std::uint64_t> keys;
    keys.reserve(soup.polygons.items().size());
    for (std::uint32_t f = 0; f < soup.polygons.size(); ++f) {
        auto corners = soup.polygons[PolygonId(f)];
        for (std::size_t k = 0; k < corners.size(); ++k) keys.push_back(side_key(index, corners, k));
    }
    std::sort(keys.begin(), keys.end());
    return static_cast<std::size_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

int main(int argc, char** argv) {
    const bool naive = argc == 3 && std::string_view(argv[2]) == "--naive";
    if (naive) --argc;
    const bool default_heap = naive || bench::take_default_heap(argc, argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s SURFACE_MESH [--default-heap | --naive]\n", argv[0]);
        return 2;
    }
    try {
        const Stopwatch start;
        MeshInput in = bench::floor_read(argv[1], default_heap);
        const double read = start.seconds();
        if (in.is_volume()) {
            std::fprintf(stderr, "%s: a volume mesh (use meshbrep_bench_volume)\n", argv[1]);
            return 2;
        }
        const PolygonSoup& soup = std::get<PolygonSoup>(in.mesh);

        Stopwatch t0;
        std::vector<std::uint32_t> index;
        const std::uint32_t vertices = naive ? weld_naive(soup, index) : weld(soup, index);
        const double weld_s = t0.seconds();
        if (naive) {
            t0.restart();
            const std::size_t edges = sort_edge_keys_naive(soup, index);
            const double adjacency = t0.seconds();
            std::printf("%s: %zu points, %zu polygons; %u welded vertices, %zu edges (naive)\n", argv[1],
                        soup.points.size(), soup.polygons.size(), vertices, edges);
            print_times(read, weld_s, adjacency);
            return 0;
        }

        t0.restart();
        struct EdgeUse {
            std::uint64_t key;  // (low vertex << 32) | high vertex
            std::uint32_t face;
        };
        std::vector<EdgeUse> uses;
        uses.reserve(soup.polygons.items().size());
        std::uint32_t triangles = 0;
        for (std::uint32_t f = 0; f < soup.polygons.size(); ++f) {
            auto corners = soup.polygons[PolygonId(f)];  // a polygon's outline: the edges of its fan
            triangles += static_cast<std::uint32_t>(corners.size() - 2);
            for (std::size_t k = 0; k < corners.size(); ++k) uses.push_back({side_key(index, corners, k), f});
        }
        std::sort(uses.begin(), uses.end(),
                  [](const EdgeUse& x, const EdgeUse& y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });
        std::size_t edges = 0, open = 0, nonmanifold = 0;
        for (std::size_t i = 0; i < uses.size();) {
            std::size_t j = i + 1;
            while (j < uses.size() && uses[j].key == uses[i].key) ++j;
            ++edges;
            open += j - i == 1;
            nonmanifold += j - i > 2;
            i = j;
        }
        const double adjacency = t0.seconds();

        std::printf("%s: %zu points, %zu polygons (%u triangles); %u welded vertices, %zu edges (%zu open, %zu "
                    "non-manifold)\n",
                    argv[1], soup.points.size(), soup.polygons.size(), triangles, vertices, edges, open, nonmanifold);
        print_times(read, weld_s, adjacency);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "meshbrep_bench_surface: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
