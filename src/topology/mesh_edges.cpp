// Mesh edges (paper §1): every triangle side keyed by its sorted MV pair (lo, hi), bucketed by lo
// with a counting sort (one count, one scatter), each bucket sorted by hi (stable, so each ME's MFs
// come out ascending), collapsed into a CSR table. O(#MF) (buckets are a vertex's few sides).
// On several threads: each chunk of MFs counts its sides per bucket and scatters them behind the
// earlier chunks' (so every bucket holds its sides in MF order, as on one thread); then each
// range of buckets is sorted and its MEs counted, and, once the ranges' first ME ids are known,
// written. The result is the same for any thread count.
#include "meshbrep/mesh_edges.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

#include "meshbrep/errors.hpp"
#include "util/parallel.hpp"
#include "util/small_sort.hpp"

namespace meshbrep {

namespace {

struct Side {
    std::uint32_t hi;      // the larger MV of the side
    std::uint32_t corner;  // 3 * MF + k: side k joins corners k and k+1; with directions, times 2 plus
                           // 1 when the side runs from the smaller MV to the larger
};

constexpr std::size_t kMinChunk = 1 << 16;  // MFs (or MVs) per thread at least: below, one thread

}  // namespace

MeshEdges build_mesh_edges(const SurfaceMesh& mesh, unsigned threads, EdgeDirections* directions) {
    const std::size_t nf = mesh.num_triangles();
    const std::size_t nv = mesh.num_vertices();
    if (nf * 3 >= std::size_t{std::numeric_limits<std::uint32_t>::max()})
        throw InvalidInput("too many triangles: " + std::to_string(nf));
    threads = std::max(1u, threads);
    // the directions ride in the corners' low bit while 6 * nf fits them
    const unsigned shift = directions && nf * 6 < std::size_t{std::numeric_limits<std::uint32_t>::max()} ? 1 : 0;
    if (directions) directions->clear();

    // count[c][v + 1]: the sides of chunk c of the MFs whose smaller MV is v. A bad triangle throws
    // in its chunk; the first chunk's error is rethrown, so the message names the first bad MF.
    std::vector<std::vector<std::uint32_t>> count(threads);
    const unsigned chunks = detail::for_chunks(threads, nf, kMinChunk, [&](unsigned c, std::size_t b, std::size_t e) {
        std::vector<std::uint32_t>& n = count[c];
        n.assign(nv + 1, 0);
        for (auto f = static_cast<std::uint32_t>(b); f < e; ++f) {
            const auto& t = mesh.triangles[MeshFaceId(f)];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = t[k].value, z = t[(k + 1) % 3].value;
                if (a >= nv || z >= nv)
                    throw InvalidInput("triangle " + std::to_string(f) + " refers to vertex " +
                                       std::to_string(std::max(a, z)) + " of " + std::to_string(nv));
                if (a == z) throw InvalidInput("triangle " + std::to_string(f) + " repeats vertex " + std::to_string(a));
                ++n[std::min(a, z) + 1];
            }
        }
    });
    count.resize(chunks);
    // start[v]: the first slot of bucket v; count[c][v] becomes chunk c's first slot in it
    std::vector<std::uint32_t> start(nv + 1, 0);
    {
        std::uint32_t slot = 0;
        for (std::size_t v = 0; v < nv; ++v) {
            start[v] = slot;
            for (unsigned c = 0; c < chunks; ++c) {
                const std::uint32_t n = count[c][v + 1];
                count[c][v] = slot;
                slot += n;
            }
        }
        start[nv] = slot;
    }
    std::vector<Side> sides(nf * 3);
    detail::for_chunks(threads, nf, kMinChunk, [&](unsigned c, std::size_t b, std::size_t e) {
        std::vector<std::uint32_t>& pos = count[c];
        for (auto f = static_cast<std::uint32_t>(b); f < e; ++f) {
            const auto& t = mesh.triangles[MeshFaceId(f)];
            for (std::uint32_t k = 0; k < 3; ++k) {
                const std::uint32_t a = t[k].value, z = t[(k + 1) % 3].value;
                sides[pos[std::min(a, z)]++] = {std::max(a, z), (3 * f + k) << shift | (a < z ? shift : 0u)};
            }
        }
    });
    std::vector<std::vector<std::uint32_t>>().swap(count);

    // Each range of buckets: sorted, its MEs counted; then written from its first ME id on. An ME
    // starts wherever a side's hi differs from the one before it in the bucket.
    auto starts_edge = [&](const Side* s, const Side* bucket) { return s == bucket || s->hi != s[-1].hi; };
    std::vector<std::uint32_t> first_edge(threads + 1, 0);
    const unsigned ranges = detail::for_chunks(threads, nv, kMinChunk, [&](unsigned r, std::size_t b, std::size_t e) {
        std::uint32_t n = 0;
        for (std::size_t lo = b; lo < e; ++lo) {
            Side* const bucket = sides.data() + start[lo];
            Side* const end = sides.data() + start[lo + 1];
            detail::small_stable_sort(bucket, end, [](const Side& x, const Side& y) { return x.hi < y.hi; });  // stable: by hi, then MF order
            for (const Side* s = bucket; s < end; ++s) n += starts_edge(s, bucket);
        }
        first_edge[r + 1] = n;
    });
    for (unsigned r = 0; r < ranges; ++r) first_edge[r + 1] += first_edge[r];
    const std::uint32_t ne = first_edge[ranges];

    MeshEdges edges;
    edges.face_edges.resize(nf);
    edges.ends.resize(ne);
    auto& offsets = edges.faces.offsets();
    auto& items = edges.faces.items();
    offsets.resize(std::size_t(ne) + 1);
    items.resize(sides.size());
    offsets[ne] = static_cast<std::uint32_t>(sides.size());
    if (shift) directions->resize(sides.size());
    detail::for_chunks(threads, nv, kMinChunk, [&](unsigned r, std::size_t b, std::size_t e) {
        std::uint32_t id = first_edge[r];  // the ME of the side at hand, after the first
        for (std::size_t lo = b; lo < e; ++lo) {
            const Side* const bucket = sides.data() + start[lo];
            const Side* const end = sides.data() + start[lo + 1];
            for (const Side* s = bucket; s < end; ++s) {
                const auto slot = static_cast<std::uint32_t>(s - sides.data());
                if (starts_edge(s, bucket)) {
                    edges.ends[MeshEdgeId(id)] = {MeshVertexId(static_cast<std::uint32_t>(lo)), MeshVertexId(s->hi)};
                    offsets[id++] = slot;
                }
                const std::uint32_t corner = s->corner >> shift, f = corner / 3, k = corner % 3;
                if (shift) (*directions)[slot] = static_cast<std::uint8_t>(s->corner & 1u);
                items[slot] = MeshFaceId(f);
                edges.face_edges[MeshFaceId(f)][k] = MeshEdgeId(id - 1);
            }
        }
    });
    return edges;
}

}  // namespace meshbrep
