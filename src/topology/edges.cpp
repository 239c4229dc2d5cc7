// MAKE_TE and TVs (paper §5): bounding MEs chained through MVs where exactly two of them meet and
// that are not corners; every other MV of a bounding ME is a TV; a cycle gets one TV at its
// smallest MV and runs from it towards its smaller neighbour (DESIGN.md). O(#bounding MEs + #MV).
#include "meshbrep/edges.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "topology/surface_brep_util.hpp"

namespace meshbrep {

namespace {

MeshVertexId other_end(const MeshEdges& edges, MeshEdgeId e, MeshVertexId v) {
    const auto& ends = edges.ends[e];
    return ends[0] == v ? ends[1] : ends[0];
}

}  // namespace

void make_edges(Brep& brep, const EdgeOptions& options) {
    const SurfaceMesh& mesh = brep.mesh;
    const MeshEdges& edges = brep.mesh_edges;
    const std::size_t nv = mesh.num_vertices(), ne = edges.size();

    // Bounding MEs (over all TFs) and, per MV, the bounding MEs at it (CSR).
    std::vector<std::uint8_t> bounding(ne, 0);
    for (MeshEdgeId e : brep.face_bounding_edges.items()) bounding[e.value] = 1;
    std::vector<std::uint32_t> at_off(nv + 1, 0);
    for (MeshEdgeId e : edges.ends.ids())
        if (bounding[e.value])
            for (MeshVertexId v : edges.ends[e]) ++at_off[v.value + 1];
    for (std::size_t v = 0; v < nv; ++v) at_off[v + 1] += at_off[v];
    std::vector<MeshEdgeId> at(at_off[nv]);
    {
        std::vector<std::uint32_t> pos(at_off.begin(), at_off.end() - 1);
        for (MeshEdgeId e : edges.ends.ids())
            if (bounding[e.value])
                for (MeshVertexId v : edges.ends[e]) at[pos[v.value]++] = e;
    }

    // TVs: 1 or 3+ bounding MEs, or 2 meeting at a corner (a given TV, or without given features a
    // turning angle > corner_deg), or 2 that do not bound the same TFs the same number of times
    // (the boundary of some TF turns back there, e.g. the tips of two slits meeting at a pinched
    // MV), so that every TEU runs along a whole TE.
    const double cos_corner = std::cos(options.corner_deg * std::numbers::pi / 180.0);
    const bool given = !mesh.features.empty();
    std::vector<std::uint8_t> corner(nv, 0);
    for (MeshVertexId v : mesh.features.corners) corner[v.value] = 1;
    std::vector<std::uint8_t> is_tv(nv, 0);
    std::vector<FaceId> tf1, tf2;
    auto same_faces = [&](MeshEdgeId a, MeshEdgeId b) {
        if (edges.face_count(a) != edges.face_count(b)) return false;
        tf1.clear();
        tf2.clear();
        for (MeshFaceId f : edges.faces[a]) tf1.push_back(brep.mesh_face_face[f]);
        for (MeshFaceId f : edges.faces[b]) tf2.push_back(brep.mesh_face_face[f]);
        std::sort(tf1.begin(), tf1.end());
        std::sort(tf2.begin(), tf2.end());
        return tf1 == tf2;
    };
    for (std::uint32_t i = 0; i < nv; ++i) {
        const std::uint32_t degree = at_off[i + 1] - at_off[i];
        if (degree == 0) continue;
        if (degree != 2 || corner[i] || !same_faces(at[at_off[i]], at[at_off[i] + 1])) {
            is_tv[i] = 1;
            continue;
        }
        if (given || options.corner_deg >= 180.0) continue;  // given features: their TVs only
        const MeshVertexId v(i);
        const Point& pv = mesh.points[v];
        const Point d1 = sub(pv, mesh.points[other_end(edges, at[at_off[i]], v)]);
        const Point d2 = sub(mesh.points[other_end(edges, at[at_off[i] + 1], v)], pv);
        const double l = norm(d1) * norm(d2);
        if (l > 0 && dot(d1, d2) < cos_corner * l) is_tv[i] = 1;
    }
    auto next_at = [&](MeshVertexId v, MeshEdgeId prev) {  // the other bounding ME at a degree-2 MV
        const MeshEdgeId a = at[at_off[v.value]], b = at[at_off[v.value] + 1];
        return a == prev ? b : a;
    };

    brep.edge_chain.clear();
    brep.edge_mesh_edges.clear();
    brep.mesh_edge_edge.clear();
    brep.mesh_edge_edge.resize(ne);
    std::vector<MeshVertexId> mv, back_mv;  // chain MVs; mv[i] and mv[i+1] are joined by me[i]
    std::vector<MeshEdgeId> me, back_me;
    std::uint32_t num_edges = 0;
    for (MeshEdgeId seed : edges.ends.ids()) {
        if (!bounding[seed.value] || brep.mesh_edge_edge[seed].valid()) continue;
        const EdgeId te(num_edges++);  // TE ids follow their smallest ME id
        mv.assign({edges.ends[seed][0], edges.ends[seed][1]});
        me.assign({seed});
        bool cycle = false;
        // Forward from ends[1].
        MeshVertexId v = mv.back();
        MeshEdgeId prev = seed;
        while (!is_tv[v.value]) {
            const MeshEdgeId n = next_at(v, prev);
            if (n == seed) {  // back at the start: a cycle through non-TV MVs only
                cycle = true;
                mv.pop_back();
                break;
            }
            v = other_end(edges, n, v);
            me.push_back(n);
            mv.push_back(v);
            prev = n;
        }
        if (!cycle) {  // backward from ends[0]
            back_mv.clear();
            back_me.clear();
            v = mv.front();
            prev = seed;
            while (!is_tv[v.value]) {
                const MeshEdgeId n = next_at(v, prev);
                v = other_end(edges, n, v);
                back_me.push_back(n);
                back_mv.push_back(v);
                prev = n;
            }
            if (!back_me.empty()) {
                std::reverse(back_mv.begin(), back_mv.end());
                std::reverse(back_me.begin(), back_me.end());
                back_mv.insert(back_mv.end(), mv.begin(), mv.end());
                back_me.insert(back_me.end(), me.begin(), me.end());
                mv.swap(back_mv);
                me.swap(back_me);
            }
            // Direction: from the smaller end MV; with both ends at one TV, towards the smaller
            // of its two chain neighbours.
            const bool flip = mv.front() != mv.back() ? mv.back() < mv.front() : mv[mv.size() - 2] < mv[1];
            if (flip) {
                std::reverse(mv.begin(), mv.end());
                std::reverse(me.begin(), me.end());
            }
        } else {
            // mv[j] -- me[j] -- mv[j+1 mod n]. Start at the smallest MV, towards its smaller neighbour.
            const std::size_t n = mv.size();
            const std::size_t s = std::min_element(mv.begin(), mv.end()) - mv.begin();
            std::rotate(mv.begin(), mv.begin() + s, mv.end());
            std::rotate(me.begin(), me.begin() + s, me.end());
            mv.push_back(mv.front());
            if (mv[n - 1] < mv[1]) {
                std::reverse(mv.begin(), mv.end());
                std::reverse(me.begin(), me.end());
            }
            is_tv[mv.front().value] = 1;
        }
        for (MeshEdgeId e : me) brep.mesh_edge_edge[e] = te;
        brep.edge_chain.push_row(mv);
        brep.edge_mesh_edges.push_row(me);
    }

    // TV ids in MV id order.
    brep.vertex_mesh_vertex.clear();
    brep.mesh_vertex_vertex.clear();
    brep.mesh_vertex_vertex.resize(nv);
    for (MeshVertexId v : mesh.vertex_ids()) {
        if (!is_tv[v.value]) continue;
        brep.mesh_vertex_vertex[v] = brep.vertex_mesh_vertex.next_id();
        brep.vertex_mesh_vertex.push_back(v);
    }
    brep.edge_ends.clear();
    brep.edge_ends.resize(num_edges);
    for (EdgeId t : IdRange<EdgeId>(num_edges)) {
        const auto chain = brep.edge_chain[t];
        brep.edge_ends[t] = {brep.mesh_vertex_vertex[chain.front()], brep.mesh_vertex_vertex[chain.back()]};
    }
}

}  // namespace meshbrep
