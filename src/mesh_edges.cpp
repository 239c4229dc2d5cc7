// Mesh edges (paper §1): every triangle side keyed by its sorted MV pair, the keys radix-sorted
// (stable, so each ME's MFs come out ascending) and collapsed into a CSR table. O(#MF).
#include "meshbrep/mesh_edges.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <string>
#include <utility>

#include "meshbrep/errors.hpp"

namespace meshbrep {

namespace {

struct Slot {
    std::uint64_t key;     // (min MV << shift) | max MV
    std::uint32_t corner;  // 3 * MF + k: side k joins corners k and k+1
};

// Stable LSD radix sort on the low BITS bits of the keys, 11 bits per pass; passes whose digit is
// the same for every key are skipped.
void radix_sort(std::vector<Slot>& a, int bits) {
    constexpr int kDigit = 11;
    constexpr std::size_t kBuckets = std::size_t{1} << kDigit;
    std::vector<Slot> tmp(a.size());
    std::vector<std::uint32_t> count(kBuckets);
    for (int shift = 0; shift < bits; shift += kDigit) {
        std::fill(count.begin(), count.end(), 0u);
        for (const Slot& s : a) ++count[(s.key >> shift) & (kBuckets - 1)];
        bool trivial = false;
        for (std::uint32_t c : count) {
            if (c == a.size()) trivial = true;
            if (c) break;
        }
        if (trivial) continue;
        std::uint32_t sum = 0;
        for (auto& c : count) {
            const std::uint32_t n = c;
            c = sum;
            sum += n;
        }
        for (const Slot& s : a) tmp[count[(s.key >> shift) & (kBuckets - 1)]++] = s;
        a.swap(tmp);
    }
}

}  // namespace

MeshEdges build_mesh_edges(const SurfaceMesh& mesh) {
    const std::size_t nf = mesh.num_triangles();
    const std::size_t nv = mesh.num_vertices();
    if (nf * 3 >= std::size_t{std::numeric_limits<std::uint32_t>::max()})
        throw InvalidInput("too many triangles: " + std::to_string(nf));
    const int shift = std::max(1, static_cast<int>(std::bit_width(nv)));

    std::vector<Slot> slots(nf * 3);
    for (std::uint32_t f = 0; f < nf; ++f) {
        const auto& t = mesh.triangles[MeshFaceId(f)];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k].value, b = t[(k + 1) % 3].value;
            if (a >= nv || b >= nv)
                throw InvalidInput("triangle " + std::to_string(f) + " refers to vertex " +
                                   std::to_string(std::max(a, b)) + " of " + std::to_string(nv));
            if (a == b)
                throw InvalidInput("triangle " + std::to_string(f) + " repeats vertex " + std::to_string(a));
            const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
            slots[3 * f + k] = {(lo << shift) | hi, 3 * f + k};
        }
    }
    radix_sort(slots, 2 * shift);

    MeshEdges edges;
    edges.face_edges.resize(nf);
    auto& offsets = edges.faces.offsets();
    auto& items = edges.faces.items();
    items.reserve(slots.size());
    offsets.reserve(slots.size() / 2 + 2);
    edges.ends.reserve(slots.size() / 2 + 1);
    const std::uint64_t mask = (std::uint64_t{1} << shift) - 1;
    for (std::size_t i = 0; i < slots.size(); ++i) {
        if (i == 0 || slots[i].key != slots[i - 1].key) {
            if (i != 0) edges.faces.close_row();
            edges.ends.push_back({MeshVertexId(static_cast<std::uint32_t>(slots[i].key >> shift)),
                                  MeshVertexId(static_cast<std::uint32_t>(slots[i].key & mask))});
        }
        const std::uint32_t f = slots[i].corner / 3, k = slots[i].corner % 3;
        items.push_back(MeshFaceId(f));
        edges.face_edges[MeshFaceId(f)][k] = MeshEdgeId(static_cast<std::uint32_t>(edges.ends.size() - 1));
    }
    if (!slots.empty()) edges.faces.close_row();
    return edges;
}

}  // namespace meshbrep
