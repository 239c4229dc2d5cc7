// ORIENT_TRIANGULATION (paper §3): per flood-connected piece, seeded at its smallest MF id, an
// explicit-stack flood over manifold MEs flips neighbours to agree. O(#MF + #ME).
#include "meshbrep/orient.hpp"

#include <type_traits>
#include <utility>
#include <vector>

#include "surface_brep_util.hpp"

namespace meshbrep {

namespace {

// Flood over manifold MEs; on a mutable mesh unvisited neighbours are flipped to be compatible, on a
// const one the orientation is only checked (volume-path input, already oriented by region).
template <class Mesh, class Edges>
OrientResult flood(Mesh& mesh, Edges& edges) {
    constexpr bool flip = !std::is_const_v<Mesh>;
    OrientResult result;
    const std::size_t nf = mesh.num_triangles();
    std::vector<std::uint8_t> visited(nf, 0);
    std::vector<MeshFaceId> stack;
    for (std::uint32_t seed = 0; seed < nf; ++seed) {
        if (visited[seed]) continue;
        ++result.pieces;
        bool incompatible = false;
        visited[seed] = 1;
        stack.push_back(MeshFaceId(seed));
        while (!stack.empty()) {
            const MeshFaceId f = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                const MeshEdgeId e = edges.face_edges[f][k];
                if (edges.face_count(e) != 2) continue;  // sheet or non-manifold: stop
                const MeshFaceId o = detail::across(edges, e, f);
                // compatible: O runs along the side the other way round
                const bool compatible = detail::traverses(mesh, o, detail::side_tail(mesh, f, k), detail::side_head(mesh, f, k)) == -1;
                if (!visited[o.value]) {
                    if (!compatible) {
                        if constexpr (flip) {
                            auto& t = mesh.triangles[o];
                            std::swap(t[1], t[2]);
                            auto& fe = edges.face_edges[o];
                            std::swap(fe[0], fe[2]);
                            ++result.flipped;
                        } else {
                            incompatible = true;
                        }
                    }
                    visited[o.value] = 1;
                    stack.push_back(o);
                } else if (!compatible) {
                    incompatible = true;
                }
            }
        }
        if (incompatible) ++result.non_orientable_pieces;
    }
    return result;
}

}  // namespace

bool compatibly_oriented(const SurfaceMesh& mesh, const MeshEdges& edges, MeshEdgeId e, MeshFaceId a, MeshFaceId b) {
    const auto& ends = edges.ends[e];
    return detail::traverses(mesh, a, ends[0], ends[1]) * detail::traverses(mesh, b, ends[0], ends[1]) == -1;
}

OrientResult orient_triangulation(SurfaceMesh& mesh, MeshEdges& edges) { return flood(mesh, edges); }

OrientResult check_orientation(const SurfaceMesh& mesh, const MeshEdges& edges) { return flood(mesh, edges); }

}  // namespace meshbrep
