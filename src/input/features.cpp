// Features by node ids onto a volume mesh's boundary, and the features a reference's BRep lends
// (features.hpp). Lookups in sorted tables: O((#MF + #curve MEs + #TVs) log).
#include "meshbrep/features.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "meshbrep/errors.hpp"

namespace meshbrep {

namespace {

std::string nodes_text(std::initializer_list<MeshVertexId> nodes) {
    std::string s;
    for (MeshVertexId v : nodes) (s += s.empty() ? "" : ", ") += std::to_string(v.value + 1);
    return s;
}

std::array<MeshVertexId, 3> sorted3(MeshVertexId a, MeshVertexId b, MeshVertexId c) {
    std::array<MeshVertexId, 3> t{a, b, c};
    std::sort(t.begin(), t.end());
    return t;
}

std::array<MeshVertexId, 2> sorted2(MeshVertexId a, MeshVertexId b) {
    return a < b ? std::array<MeshVertexId, 2>{a, b} : std::array<MeshVertexId, 2>{b, a};
}

}  // namespace

SurfaceFeatures classify_surface(const NodeFeatures& given, const SurfaceMesh& surface,
                                 const IdVector<MeshVertexId, MeshVertexId>& surface_node, const std::string& input_name,
                                 std::string& note) {
    const std::string input = input_name;
    const std::string in = input.empty() ? std::string("the input") : input;
    SurfaceFeatures out;
    note.clear();
    const std::string from = " of " + given.source;
    auto fail = [&](const std::string& what) -> SurfaceFeatures {
        if (given.strict) throw InvalidInput(input.empty() ? what : input + ": " + what);
        note = what + ": the features come from the angles";
        return {};
    };
    // Triangles: ascending node triples with their face, sorted for lookup.
    std::vector<std::uint32_t> order(given.triangles.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return given.triangles[a] < given.triangles[b]; });
    for (std::size_t i = 1; i < order.size(); ++i)
        if (given.triangles[order[i]] == given.triangles[order[i - 1]] &&
            given.triangle_face[order[i]] != given.triangle_face[order[i - 1]]) {
            const auto& t = given.triangles[order[i]];
            return fail("the triangle on nodes " + nodes_text({t[0], t[1], t[2]}) + from + " is on two faces");
        }
    auto node = [&](MeshVertexId v) { return surface_node[v]; };
    std::vector<std::uint8_t> used(given.triangles.size(), 0);
    out.face.resize(surface.num_triangles());
    for (MeshFaceId f : surface.triangle_ids()) {
        const auto& t = surface.triangles[f];
        const auto key = sorted3(node(t[0]), node(t[1]), node(t[2]));
        auto it = std::lower_bound(order.begin(), order.end(), key,
                                   [&](std::uint32_t i, const std::array<MeshVertexId, 3>& k) { return given.triangles[i] < k; });
        if (it == order.end() || given.triangles[*it] != key)
            return fail("boundary triangle on nodes " + nodes_text({key[0], key[1], key[2]}) + " is on no face" + from);
        out.face[f] = given.triangle_face[*it];
        used[*it] = 1;
    }
    if (given.strict)
        for (std::uint32_t i = 0; i < used.size(); ++i)
            if (!used[i]) {
                const auto& t = given.triangles[i];
                return fail("the boundary triangle on nodes " + nodes_text({t[0], t[1], t[2]}) + from +
                            " is not on the boundary of " + in);
            }

    // Nodes to surface MVs, for the curve edges and the corners.
    std::vector<std::pair<MeshVertexId, MeshVertexId>> mv_of;  // (node, MV), sorted by node
    mv_of.reserve(surface_node.size());
    for (MeshVertexId v : surface.vertex_ids()) mv_of.push_back({surface_node[v], v});
    std::sort(mv_of.begin(), mv_of.end());
    auto mv = [&](MeshVertexId n) {
        auto it = std::lower_bound(mv_of.begin(), mv_of.end(), std::pair<MeshVertexId, MeshVertexId>{n, MeshVertexId(0)});
        return it != mv_of.end() && it->first == n ? it->second : MeshVertexId();
    };
    for (const auto& e : given.curve_edges) {
        const MeshVertexId a = mv(e[0]), b = mv(e[1]);
        if (!a.valid() || !b.valid())
            return fail("the curve edge on nodes " + nodes_text({e[0], e[1]}) + from + " is not on the boundary of " + in);
        out.curve_edges.push_back(sorted2(a, b));
    }
    std::sort(out.curve_edges.begin(), out.curve_edges.end());
    out.curve_edges.erase(std::unique(out.curve_edges.begin(), out.curve_edges.end()), out.curve_edges.end());
    for (MeshVertexId n : given.corners) {
        const MeshVertexId v = mv(n);
        if (!v.valid()) return fail("the vertex node " + nodes_text({n}) + from + " is not on the boundary of " + in);
        out.corners.push_back(v);
    }
    std::sort(out.corners.begin(), out.corners.end());
    out.corners.erase(std::unique(out.corners.begin(), out.corners.end()), out.corners.end());
    out.source = given.source;
    return out;
}

NodeFeatures features_of(const ExtractResult& reference, const std::string& source) {
    const Brep& b = reference.brep;
    const auto& node = reference.mesh_vertex_node;
    if (node.size() != b.mesh.num_vertices())
        throw InvalidInput(source + ": features can be lent by a volume mesh only (its nodes give the ids)");
    NodeFeatures f;
    f.source = source;
    f.strict = true;
    f.triangles.reserve(b.mesh.num_triangles());
    f.triangle_face.reserve(b.mesh.num_triangles());
    for (MeshFaceId t : b.mesh.triangle_ids()) {
        const auto& c = b.mesh.triangles[t];
        f.triangles.push_back(sorted3(node[c[0]], node[c[1]], node[c[2]]));
        f.triangle_face.push_back(b.mesh_face_face[t].value);
    }
    for (EdgeId e : b.edge_ids()) {
        const auto chain = b.edge_chain[e];
        for (std::size_t i = 0; i + 1 < chain.size(); ++i) f.curve_edges.push_back(sorted2(node[chain[i]], node[chain[i + 1]]));
    }
    for (VertexId v : b.vertex_ids()) f.corners.push_back(node[b.vertex_mesh_vertex[v]]);
    return f;
}

}  // namespace meshbrep
