// MAKE_TS_G (paper §7.2.1): the shells of a surface without known sides, as groups of TF sides
// joined across every ME to their radial neighbours. Union-find over 2 #TF sides;
// O(#ME + sum k log k) with k the MFs of each non-manifold ME.
#include <algorithm>
#include <cstdint>

#include "meshbrep/radial_order.hpp"
#include "meshbrep/surface_shells.hpp"
#include "util/union_find.hpp"

namespace meshbrep {

// The rule, around one ME with axis d = b - a (a = ends[0]), looking against d (d points at the
// eye), MFs drawn as half-planes leaving the axis, sorted counterclockwise (increasing angle):
//
//                 f2
//                 |   wedge (f1 -> f2)
//                 |      ^ normal of f1 when f1 runs a -> b
//        f3 ----- d ----- f1
//
// An MF (a, b, c) running a -> b has normal (b - a) x (c - a) = d x u (u: its half-plane direction),
// the counterclockwise tangent: its front (normal side) faces its successor, its back its
// predecessor. Running b -> a, it is the other way round. So the wedge between consecutive MFs
// f_i -> f_{i+1} is bounded by
//     side of f_i facing forward  = front if f_i runs a -> b, else back,
//     side of f_{i+1} facing back = back  if f_{i+1} runs a -> b, else front,
// and those two TF sides belong to one shell. One MF (a sheet ME): its front and back meet, the walk
// turns round to the other side. Two compatible MFs: front with front, back with back.
SurfaceShells make_shells_from_surface(const Brep& brep) {
    SurfaceShells out;
    const auto& mesh = brep.mesh;
    const auto& edges = brep.mesh_edges;
    const std::size_t nf = brep.num_faces();
    UnionFind sides(2 * nf);
    auto side = [&](MeshFaceId f, bool front) {
        return 2 * brep.mesh_face_face[f].value + (front ? 1u : 0u);
    };
    std::vector<MeshFaceId> order;
    std::vector<char> forward;
    // An ME inside a TF (no TE classifies it: MAKE_TF joined its two compatible MFs) joins each side
    // of the TF to itself, so it is skipped without reading its MFs: most MEs are such, and reading
    // their two triangles at random would be a large part of this stage's time.
    // A BRep without TEs yet (mesh_edge_edge not filled) has every ME looked at.
    const bool classified = brep.mesh_edge_edge.size() == edges.size();
    for (MeshEdgeId e : edges.ends.ids()) {
        if (classified && !brep.mesh_edge_edge[e].valid()) continue;
        auto faces = edges.faces[e];
        if (faces.empty()) continue;
        if (faces.size() == 2) {
            bool f0 = runs_forward(mesh, edges, e, faces[0]);
            bool f1 = runs_forward(mesh, edges, e, faces[1]);
            if (f0 == f1) out.incompatible_edges.push_back(e);
            FaceId t0 = brep.mesh_face_face[faces[0]], t1 = brep.mesh_face_face[faces[1]];
            if (t0 == t1 && f0 != f1) continue;  // inside a TF: joins a side to itself
        }
        if (faces.size() > 2) {
            if (!radial_order(mesh, edges, e, order)) out.coplanar_edges.push_back(e);
        } else {
            order.assign(faces.begin(), faces.end());
        }
        const std::size_t k = order.size();
        forward.resize(k);
        for (std::size_t i = 0; i < k; ++i) forward[i] = runs_forward(mesh, edges, e, order[i]);
        for (std::size_t i = 0; i < k; ++i) {
            std::size_t j = (i + 1) % k;
            sides.unite(side(order[i], forward[i] != 0), side(order[j], forward[j] == 0));
        }
    }
    // Shells in the order of their smallest side (the union-find root is the smallest member).
    std::vector<std::uint32_t> shell_of(2 * nf, UINT32_MAX);
    std::uint32_t nshells = 0;
    for (std::uint32_t s = 0; s < 2 * nf; ++s)
        if (sides.find(s) == s) shell_of[s] = nshells++;
    std::vector<std::uint32_t> count(nshells + 1, 0);
    for (std::uint32_t s = 0; s < 2 * nf; ++s) ++count[shell_of[sides.find(s)] + 1];
    for (std::uint32_t i = 0; i < nshells; ++i) count[i + 1] += count[i];
    auto& offsets = out.uses.offsets();
    offsets.assign(count.begin(), count.end());
    auto& items = out.uses.items();
    items.resize(2 * nf);
    for (std::uint32_t s = 0; s < 2 * nf; ++s) {  // ascending s: uses sorted by (TF, reversed)
        std::uint32_t sh = shell_of[sides.find(s)];
        items[count[sh]++] = FaceUse{FaceId(s / 2), (s & 1u) != 0};
    }
    return out;
}

}  // namespace meshbrep
