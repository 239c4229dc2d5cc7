// Test helpers of the shells area: a Brep with mesh, mesh_edges and TF tables filled from a list of
// triangles, without the surface-BRep stages (edges by sorting, a simple orientation flood over
// manifold MEs, TFs = pieces joined across manifold compatible MEs). Plus small solids drawn below.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "catalogue.hpp"
#include "meshbrep/brep.hpp"

namespace shells_test {

using namespace meshbrep;
using Tri = std::array<std::uint32_t, 3>;

struct Soup {
    std::vector<Point> points;
    std::vector<Tri> tris;
    void add(const Soup& o) {
        auto base = static_cast<std::uint32_t>(points.size());
        points.insert(points.end(), o.points.begin(), o.points.end());
        for (auto t : o.tris) tris.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
};

inline MeshEdges edges_of(const SurfaceMesh& m) {
    MeshEdges e;
    struct Key { std::uint32_t lo, hi, f; int k; };
    std::vector<Key> keys;
    for (std::uint32_t f = 0; f < m.num_triangles(); ++f)
        for (int k = 0; k < 3; ++k) {
            auto a = m.triangles[MeshFaceId(f)][k].value, b = m.triangles[MeshFaceId(f)][(k + 1) % 3].value;
            keys.push_back({std::min(a, b), std::max(a, b), f, k});
        }
    std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
        return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.f < y.f;
    });
    e.face_edges.resize(m.num_triangles());
    for (std::size_t i = 0; i < keys.size();) {
        std::size_t j = i;
        MeshEdgeId id(static_cast<std::uint32_t>(e.ends.size()));
        e.ends.push_back({MeshVertexId(keys[i].lo), MeshVertexId(keys[i].hi)});
        for (; j < keys.size() && keys[j].lo == keys[i].lo && keys[j].hi == keys[i].hi; ++j) {
            e.faces.push_item(MeshFaceId(keys[j].f));
            e.face_edges[MeshFaceId(keys[j].f)][keys[j].k] = id;
        }
        e.faces.close_row();
        i = j;
    }
    return e;
}

inline bool forward(const SurfaceMesh& m, const MeshEdges& e, MeshEdgeId id, MeshFaceId f) {
    for (int k = 0; k < 3; ++k)
        if (e.face_edges[f][k] == id) return m.triangles[f][k] == e.ends[id][0];
    return false;
}

// Brep with mesh, mesh_edges, face_mesh_faces, mesh_face_face, face_regions (empty pairs).
inline Brep brep_of(const Soup& s, bool orient = true) {
    Brep b;
    for (auto p : s.points) b.mesh.points.push_back(p);
    for (auto t : s.tris) b.mesh.triangles.push_back({MeshVertexId(t[0]), MeshVertexId(t[1]), MeshVertexId(t[2])});
    b.mesh_edges = edges_of(b.mesh);
    const std::size_t n = b.mesh.num_triangles();
    if (orient) {  // flood over manifold MEs, flipping neighbours to agree
        std::vector<char> done(n, 0);
        for (std::uint32_t seed = 0; seed < n; ++seed) {
            if (done[seed]) continue;
            std::vector<std::uint32_t> stack{seed};
            done[seed] = 1;
            while (!stack.empty()) {
                auto f = stack.back();
                stack.pop_back();
                for (int k = 0; k < 3; ++k) {
                    auto e = b.mesh_edges.face_edges[MeshFaceId(f)][k];
                    auto fs = b.mesh_edges.faces[e];
                    if (fs.size() != 2) continue;
                    auto g = fs[0].value == f ? fs[1] : fs[0];
                    if (done[g.value]) continue;
                    if (forward(b.mesh, b.mesh_edges, e, MeshFaceId(f)) == forward(b.mesh, b.mesh_edges, e, g)) {
                        auto& t = b.mesh.triangles[g];
                        std::swap(t[1], t[2]);
                        auto& fe = b.mesh_edges.face_edges[g];  // edge k joins corners k, k+1
                        fe = {fe[2], fe[1], fe[0]};
                    }
                    done[g.value] = 1;
                    stack.push_back(g.value);
                }
            }
        }
    }
    b.mesh_face_face.resize(n);
    std::uint32_t nf = 0;
    for (std::uint32_t seed = 0; seed < n; ++seed) {
        if (b.mesh_face_face[MeshFaceId(seed)].valid()) continue;
        FaceId id(nf++);
        std::vector<std::uint32_t> stack{seed}, members;
        b.mesh_face_face[MeshFaceId(seed)] = id;
        while (!stack.empty()) {
            auto f = stack.back();
            stack.pop_back();
            members.push_back(f);
            for (int k = 0; k < 3; ++k) {
                auto e = b.mesh_edges.face_edges[MeshFaceId(f)][k];
                auto fs = b.mesh_edges.faces[e];
                if (fs.size() != 2) continue;
                auto g = fs[0].value == f ? fs[1] : fs[0];
                if (b.mesh_face_face[g].valid()) continue;
                if (forward(b.mesh, b.mesh_edges, e, MeshFaceId(f)) == forward(b.mesh, b.mesh_edges, e, g)) continue;
                b.mesh_face_face[g] = id;
                stack.push_back(g.value);
            }
        }
        std::sort(members.begin(), members.end());
        for (auto m : members) b.face_mesh_faces.push_item(MeshFaceId(m));
        b.face_mesh_faces.close_row();
    }
    b.face_regions.resize(nf);
    return b;
}

// Box [x0,x1] x [y0,y1] x [z0,z1] (catalogue.hpp): 8 corners, 12 triangles, normals outward.
inline Soup box(double x0, double y0, double z0, double x1, double y1, double z1) {
    Soup s;
    const Point lo{x0, y0, z0}, hi{x1, y1, z1};
    for (int i = 0; i < 8; ++i) s.points.push_back(meshbrep::test::box_corner(lo, hi, i));
    for (const auto& f : meshbrep::test::kBoxSides) {
        const auto c = [&](int k) { return std::uint32_t(f[k]); };
        s.tris.push_back({c(0), c(1), c(2)});
        s.tris.push_back({c(0), c(2), c(3)});
    }
    return s;
}
inline Soup box(const meshbrep::test::Box& b) { return box(b.lo[0], b.lo[1], b.lo[2], b.hi[0], b.hi[1], b.hi[2]); }

// A quad sheet split in two triangles: corners a, b, c, d in order.
inline Soup quad(Point a, Point b, Point c, Point d) {
    Soup s;
    s.points = {a, b, c, d};
    s.tris = {{0, 1, 2}, {0, 2, 3}};
    return s;
}

// Merges points with identical coordinates (the fixtures are built from exact coordinates).
inline Soup welded(const Soup& s) {
    Soup out;
    std::vector<std::uint32_t> idx(s.points.size());
    std::vector<std::uint32_t> order(s.points.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return s.points[a] < s.points[b]; });
    for (std::size_t i = 0; i < order.size(); ++i) {
        if (i == 0 || s.points[order[i]] != s.points[order[i - 1]]) out.points.push_back(s.points[order[i]]);
        idx[order[i]] = static_cast<std::uint32_t>(out.points.size() - 1);
    }
    // Triangles on the same three points (a face shared by two solids) are kept once; degenerate
    // ones (a repeated point) are dropped.
    std::vector<std::pair<Tri, std::uint32_t>> keyed;
    for (std::uint32_t i = 0; i < s.tris.size(); ++i) {
        Tri key{idx[s.tris[i][0]], idx[s.tris[i][1]], idx[s.tris[i][2]]};
        std::sort(key.begin(), key.end());
        if (key[0] == key[1] || key[1] == key[2]) continue;
        keyed.push_back({key, i});
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<char> keep(s.tris.size(), 0);
    for (std::size_t i = 0; i < keyed.size(); ++i)
        if (i == 0 || keyed[i].first != keyed[i - 1].first) keep[keyed[i].second] = 1;
    for (std::uint32_t i = 0; i < s.tris.size(); ++i)
        if (keep[i]) out.tris.push_back({idx[s.tris[i][0]], idx[s.tris[i][1]], idx[s.tris[i][2]]});
    return out;
}

// Triangles shuffled and each flipped at random (a raw triangulation of the same surface).
// PERM[i] = position in the input of output triangle i; FLIP[i] whether it was flipped.
inline Soup scrambled(const Soup& s, unsigned seed, std::vector<std::uint32_t>& perm, std::vector<char>& flip) {
    std::mt19937 rng(seed);
    perm.resize(s.tris.size());
    for (std::uint32_t i = 0; i < perm.size(); ++i) perm[i] = i;
    std::shuffle(perm.begin(), perm.end(), rng);
    flip.assign(perm.size(), 0);
    Soup out;
    out.points = s.points;
    for (std::size_t i = 0; i < perm.size(); ++i) {
        auto t = s.tris[perm[i]];
        flip[i] = rng() & 1;
        if (flip[i]) std::swap(t[1], t[2]);
        out.tris.push_back(t);
    }
    return out;
}

}  // namespace shells_test
