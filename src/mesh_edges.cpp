// Mesh edges (paper §1): every triangle side keyed by its sorted MV pair (lo, hi), bucketed by lo
// with a counting sort (one count, one scatter), each bucket sorted by hi (stable, so each ME's MFs
// come out ascending), collapsed into a CSR table. O(#MF) (buckets are a vertex's few sides).
#include "meshbrep/mesh_edges.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

#include "meshbrep/errors.hpp"
#include "small_sort.hpp"

namespace meshbrep {

namespace {

struct Side {
    std::uint32_t hi;      // the larger MV of the side
    std::uint32_t corner;  // 3 * MF + k: side k joins corners k and k+1
};

}  // namespace

MeshEdges build_mesh_edges(const SurfaceMesh& mesh) {
    const std::size_t nf = mesh.num_triangles();
    const std::size_t nv = mesh.num_vertices();
    if (nf * 3 >= std::size_t{std::numeric_limits<std::uint32_t>::max()})
        throw InvalidInput("too many triangles: " + std::to_string(nf));

    // bucket starts: start[v] = first slot of the sides whose smaller MV is v
    std::vector<std::uint32_t> start(nv + 1, 0);
    for (std::uint32_t f = 0; f < nf; ++f) {
        const auto& t = mesh.triangles[MeshFaceId(f)];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k].value, b = t[(k + 1) % 3].value;
            if (a >= nv || b >= nv)
                throw InvalidInput("triangle " + std::to_string(f) + " refers to vertex " +
                                   std::to_string(std::max(a, b)) + " of " + std::to_string(nv));
            if (a == b)
                throw InvalidInput("triangle " + std::to_string(f) + " repeats vertex " + std::to_string(a));
            ++start[std::min(a, b) + 1];
        }
    }
    for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<Side> sides(nf * 3);
    {
        std::vector<std::uint32_t> pos(start.begin(), start.end() - 1);
        for (std::uint32_t f = 0; f < nf; ++f) {
            const auto& t = mesh.triangles[MeshFaceId(f)];
            for (std::uint32_t k = 0; k < 3; ++k) {
                const std::uint32_t a = t[k].value, b = t[(k + 1) % 3].value;
                sides[pos[std::min(a, b)]++] = {std::max(a, b), 3 * f + k};
            }
        }
    }

    MeshEdges edges;
    edges.face_edges.resize(nf);
    auto& offsets = edges.faces.offsets();
    auto& items = edges.faces.items();
    items.reserve(sides.size());
    offsets.reserve(sides.size() / 2 + 2);
    edges.ends.reserve(sides.size() / 2 + 1);
    for (std::uint32_t lo = 0; lo < nv; ++lo) {
        Side* const b = sides.data() + start[lo];
        Side* const e = sides.data() + start[lo + 1];
        detail::small_stable_sort(b, e, [](const Side& x, const Side& y) { return x.hi < y.hi; });  // stable: by hi, then input order
        for (Side* s = b; s < e; ++s) {
            if (s == b || s->hi != s[-1].hi) {
                if (!edges.ends.empty()) edges.faces.close_row();
                edges.ends.push_back({MeshVertexId(lo), MeshVertexId(s->hi)});
            }
            const std::uint32_t f = s->corner / 3, k = s->corner % 3;
            items.push_back(MeshFaceId(f));
            edges.face_edges[MeshFaceId(f)][k] = MeshEdgeId(static_cast<std::uint32_t>(edges.ends.size() - 1));
        }
    }
    if (!sides.empty()) edges.faces.close_row();
    return edges;
}

}  // namespace meshbrep
