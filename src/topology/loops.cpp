// MAKE_TL (paper §6). Every side of a bounding ME in an MF of the TF is one directed use, in the MF's
// corner order (face to the left, looking against the normal). Uses are chained head to tail by
// walking the fan of the TF's MFs around the head MV (rotation order), which pairs each incoming use
// with the outgoing use of the same fan sector; runs between TVs become TEUs. As in the paper's
// MAKE_TL, cycles of one TF that pass through a common TV form one TL: they are spliced there into
// one head-to-tail circuit (the twisted ring of §10.2 has one TL with two TEUs). O(#MF).
#include "meshbrep/loops.hpp"

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "meshbrep/errors.hpp"
#include "topology/surface_brep_util.hpp"

namespace meshbrep {

namespace {

struct Use {
    std::uint32_t start;  // half-edge 3 * MF + side: the first ME of the TEU, leaving its TV
    EdgeUse use;
    VertexId head;        // the TV the TEU ends at
    std::uint32_t next = 0, cycle = 0;
};

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

}  // namespace

void make_loops(Brep& brep) {
    const SurfaceMesh& mesh = brep.mesh;
    const MeshEdges& edges = brep.mesh_edges;
    const std::size_t nf = mesh.num_triangles();
    const auto& tri = mesh.triangles;

    auto tail = [&](std::uint32_t h) { return tri[MeshFaceId(h / 3)][h % 3]; };
    auto head = [&](std::uint32_t h) { return tri[MeshFaceId(h / 3)][(h % 3 + 1) % 3]; };
    auto bounds = [&](std::uint32_t h) { return brep.mesh_edge_edge[edges.face_edges[MeshFaceId(h / 3)][h % 3]].valid(); };
    // The use leaving head(h) in the same fan sector of the TF: turn around head(h) through the
    // joining MEs (manifold and compatible, so the neighbour's side ends at head(h) too).
    auto sector_next = [&](std::uint32_t h) {
        for (std::size_t steps = 0; steps <= nf; ++steps) {
            const MeshFaceId f(h / 3);
            const int k = static_cast<int>((h % 3 + 1) % 3);
            const std::uint32_t out = 3 * f.value + k;
            if (bounds(out)) return out;
            const MeshEdgeId e = edges.face_edges[f][k];
            const MeshFaceId g = detail::across(edges, e, f);
            h = 3 * g.value + static_cast<std::uint32_t>(detail::side_of(edges, g, e));
        }
        throw InvalidInput("loops: fan around mesh vertex " + std::to_string(head(h).value) + " does not close");
    };

    brep.loop_uses.clear();
    brep.loop_face.clear();
    brep.face_loops.clear();
    std::vector<std::uint32_t> use_at(3 * nf, 0);  // half-edge -> index of the TEU starting there
    std::vector<Use> uses;
    std::vector<std::uint32_t> parent, order;
    std::vector<std::uint8_t> done;
    std::uint32_t num_loops = 0;
    for (FaceId tf : brep.face_ids()) {
        uses.clear();
        for (MeshEdgeId e : brep.face_bounding_edges[tf]) {
            for (MeshFaceId f : edges.faces[e]) {
                if (brep.mesh_face_face[f] != tf) continue;
                const std::uint32_t h = 3 * f.value + static_cast<std::uint32_t>(detail::side_of(edges, f, e));
                if (!brep.mesh_vertex_vertex[tail(h)].valid()) continue;  // not the first ME of a TEU
                const EdgeId te = brep.mesh_edge_edge[e];
                const auto chain = brep.edge_chain[te];
                const bool same = chain[0] == tail(h) && chain[1] == head(h);
                use_at[h] = static_cast<std::uint32_t>(uses.size());
                uses.push_back({h, {te, !same}, te.valid() ? brep.edge_ends[te][same ? 1 : 0] : VertexId()});
            }
        }
        // Chain: follow each TEU to its last ME, then turn around its head TV.
        for (Use& u : uses) {
            std::uint32_t h = u.start;
            for (std::size_t steps = 0; !brep.mesh_vertex_vertex[head(h)].valid(); ++steps) {
                if (steps > nf) throw InvalidInput("loops: TE " + std::to_string(u.use.edge.value) + " does not reach a TV");
                h = sector_next(h);
            }
            u.next = use_at[sector_next(h)];
        }
        // Cycles, then splice cycles of this TF that meet at a TV into one circuit.
        const std::uint32_t n = static_cast<std::uint32_t>(uses.size());
        done.assign(n, 0);
        std::uint32_t cycles = 0;
        for (std::uint32_t i = 0; i < n; ++i) {
            if (done[i]) continue;
            for (std::uint32_t j = i; !done[j]; j = uses[j].next) done[j] = 1, uses[j].cycle = cycles;
            ++cycles;
        }
        if (cycles > 1) {
            parent.resize(cycles);
            std::iota(parent.begin(), parent.end(), 0u);
            order.resize(n);
            std::iota(order.begin(), order.end(), 0u);
            std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
                return uses[a].head != uses[b].head ? uses[a].head < uses[b].head : a < b;
            });
            for (std::uint32_t i = 1; i < n; ++i) {
                Use& p = uses[order[i - 1]];
                Use& q = uses[order[i]];
                if (p.head != q.head) continue;
                const std::uint32_t a = find(parent, p.cycle), b = find(parent, q.cycle);
                if (a == b) continue;
                std::swap(p.next, q.next);  // both next uses leave the same TV
                parent[std::max(a, b)] = std::min(a, b);
            }
        }
        // Loops in order of their first TEU.
        done.assign(n, 0);
        for (std::uint32_t i = 0; i < n; ++i) {
            if (done[i]) continue;
            for (std::uint32_t j = i; !done[j]; j = uses[j].next) {
                done[j] = 1;
                brep.loop_uses.push_item(uses[j].use);
            }
            brep.loop_uses.close_row();
            brep.loop_face.push_back(tf);
            brep.face_loops.push_item(LoopId(num_loops++));
        }
        brep.face_loops.close_row();
    }
}

}  // namespace meshbrep
