// ORIENT_TRIANGULATION (paper §3): per flood-connected piece, seeded at its smallest MF id, an
// explicit-stack flood over manifold MEs flips neighbours to agree. O(#MF + #ME). When every piece
// is orientable the flips are fixed by the pieces alone, and they are found by a union-find with
// parity over the manifold MEs in edge order (streaming memory access instead of the flood's
// random walk, whose reads miss the cache on a large part); the flood runs only for a
// non-orientable piece, whose flips depend on the order it visits its MFs.
#include "meshbrep/orient.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <utility>
#include <vector>

#include "topology/surface_brep_util.hpp"
#include "util/union_find.hpp"

namespace meshbrep {

namespace {

// Flood over manifold MEs; on a mutable mesh unvisited neighbours are flipped to be compatible, on a
// const one the orientation is only checked (volume-path input, already oriented by region).
// Surfaces glued through crossing sheets at even non-manifold MEs (see OrientResult): union-find
// over the pieces with the parity of their relative orientation; a contradiction makes the
// surface non-orientable. O(#MF + sum over those MEs of m log m).
std::size_t crossing_check(const SurfaceMesh& mesh, const MeshEdges& edges, const std::vector<std::uint32_t>& piece,
                           std::size_t pieces) {
    ParityUnionFind sets(pieces);  // pieces with known relative orientation
    std::vector<std::uint8_t> bad(pieces, 0);  // a relation of this piece contradicted its set
    std::vector<std::pair<double, MeshFaceId>> fan;
    for (MeshEdgeId e : edges.ends.ids()) {
        const std::size_t n = edges.face_count(e);
        if (n < 3 || (n % 2 && n != 3)) continue;
        const auto& ends = edges.ends[e];
        const Point& u = mesh.points[ends[0]];
        Point d = sub(mesh.points[ends[1]], u);
        const double len = norm(d);
        if (!(len > 0)) continue;
        d = {d[0] / len, d[1] / len, d[2] / len};
        const Point helper = std::abs(d[0]) < 0.6 ? Point{1, 0, 0} : Point{0, 1, 0};
        const Point e1 = cross(d, helper), e2 = cross(d, e1);
        fan.clear();
        for (MeshFaceId f : edges.faces[e]) {
            const auto& t = mesh.triangles[f];
            const MeshVertexId w = t[0] != ends[0] && t[0] != ends[1] ? t[0] : t[1] != ends[0] && t[1] != ends[1] ? t[1] : t[2];
            const Point r = sub(mesh.points[w], u);
            fan.push_back({std::atan2(dot(r, e2), dot(r, e1)), f});
        }
        std::sort(fan.begin(), fan.end());
        std::size_t first = 0, pairs = n / 2, step = n / 2;
        if (n == 3) {  // a sheet with a third MF attached: the two MFs closest to straight across continue
            double best = 10;
            for (std::size_t k = 0; k < 3; ++k) {
                double gap = fan[(k + 1) % 3].first - fan[k].first;
                if (gap < 0) gap += 2 * std::numbers::pi;
                if (std::abs(gap - std::numbers::pi) < best) best = std::abs(gap - std::numbers::pi), first = k;
            }
            pairs = 1, step = 1;
        }
        for (std::size_t k = first; k < first + pairs; ++k) {
            const MeshFaceId a = fan[k % n].second, b = fan[(k + step) % n].second;
            const std::uint32_t rel = compatibly_oriented(mesh, edges, e, a, b) ? 0 : 1;
            if (!sets.relate(piece[a.value], piece[b.value], rel)) bad[piece[a.value]] = 1;
        }
    }
    // a set is non-orientable when any of its pieces saw a contradiction
    std::vector<std::uint8_t> bad_set(pieces, 0);
    std::uint32_t p;
    for (std::uint32_t i = 0; i < pieces; ++i)
        if (bad[i]) bad_set[sets.find(i, p)] = 1;
    std::size_t count = 0;
    for (std::uint32_t i = 0; i < pieces; ++i) count += bad_set[i];
    return count;
}

template <class Mesh, class Edges>
OrientResult flood(Mesh& mesh, Edges& edges) {
    constexpr bool flip = !std::is_const_v<Mesh>;
    OrientResult result;
    const std::size_t nf = mesh.num_triangles();
    std::vector<std::uint8_t> visited(nf, 0);
    std::vector<std::uint32_t> piece(nf, 0);
    std::vector<MeshFaceId> stack;
    for (std::uint32_t seed = 0; seed < nf; ++seed) {
        if (visited[seed]) continue;
        ++result.pieces;
        bool incompatible = false;
        visited[seed] = 1;
        piece[seed] = static_cast<std::uint32_t>(result.pieces - 1);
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
                    piece[o.value] = static_cast<std::uint32_t>(result.pieces - 1);
                    stack.push_back(o);
                } else if (!compatible) {
                    incompatible = true;
                }
            }
        }
        if (incompatible) ++result.non_orientable_pieces;
    }
    if (result.non_orientable_pieces == 0) result.non_orientable_through_crossings = crossing_check(mesh, edges, piece, result.pieces);
    return result;
}

// The fast path of orient_triangulation: for each MF its parity relative to the smallest MF of its
// piece (1 = to be flipped), from a union-find over the manifold MEs whose roots are the smallest
// members. Returns false, changing nothing, when some piece is not orientable.
// DIRECTIONS (null, or build_mesh_edges' directions of MESH) is read instead of the triangles and updated.
bool orient_by_parity(SurfaceMesh& mesh, MeshEdges& edges, OrientResult& result, std::vector<std::uint32_t>& piece,
                      EdgeDirections* directions) {
    const std::size_t nf = mesh.num_triangles();
    ParityUnionFind sets(nf);
    for (MeshEdgeId e : edges.ends.ids()) {
        if (edges.face_count(e) != 2) continue;
        const MeshFaceId a = edges.faces[e][0], b = edges.faces[e][1];
        const bool compatible = directions ? detail::opposite_directions(edges, *directions, e) : compatibly_oriented(mesh, edges, e, a, b);
        if (!sets.relate(a.value, b.value, compatible ? 0 : 1)) return false;
    }
    std::vector<std::uint8_t> flipped(directions ? nf : 0, 0);
    for (std::uint32_t f = 0; f < nf; ++f) {
        std::uint32_t p;
        const std::uint32_t r = sets.find(f, p);
        piece[f] = r == f ? static_cast<std::uint32_t>(result.pieces++) : piece[r];  // r <= f: numbered already
        if (!p) continue;
        auto& t = mesh.triangles[MeshFaceId(f)];
        std::swap(t[1], t[2]);
        auto& fe = edges.face_edges[MeshFaceId(f)];
        std::swap(fe[0], fe[2]);
        ++result.flipped;
        if (directions) flipped[f] = 1;
    }
    // a flipped MF runs each of its MEs the other way (the rows in order, the flags at random:
    // a byte per MF, which the cache holds far better than the triangles)
    if (directions && result.flipped) {
        const auto& items = edges.faces.items();
        for (std::size_t i = 0; i < items.size(); ++i) (*directions)[i] ^= flipped[items[i].value];
    }
    return true;
}

}  // namespace

bool compatibly_oriented(const SurfaceMesh& mesh, const MeshEdges& edges, MeshEdgeId e, MeshFaceId a, MeshFaceId b) {
    const auto& ends = edges.ends[e];
    return detail::traverses(mesh, a, ends[0], ends[1]) * detail::traverses(mesh, b, ends[0], ends[1]) == -1;
}

OrientResult orient_triangulation(SurfaceMesh& mesh, MeshEdges& edges, EdgeDirections* directions) {
    OrientResult result;
    std::vector<std::uint32_t> piece(mesh.num_triangles());
    if (directions && !detail::directions_of(edges, directions)) {  // not for these MEs
        directions->clear();
        directions = nullptr;
    }
    if (!orient_by_parity(mesh, edges, result, piece, directions)) {  // nothing flipped yet
        if (directions) directions->clear();  // the flood flips one MF at a time
        return flood(mesh, edges);
    }
    result.non_orientable_through_crossings = crossing_check(mesh, edges, piece, result.pieces);
    return result;
}

OrientResult check_orientation(const SurfaceMesh& mesh, const MeshEdges& edges) { return flood(mesh, edges); }

}  // namespace meshbrep
