// Shell verification (paper §9, DESIGN.md formulas) on each TS's mesh subcomplex: components,
// orientability, closedness, Euler characteristic, boundary cycles, genus; and the volume a shell
// encloses (divergence theorem). O(n log n) in the size of the shell (its edge keys are sorted).
#include "meshbrep/shell_checks.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "union_find.hpp"

namespace meshbrep {
namespace {

// One edge side of one shell triangle: the undirected key and whether the triangle runs lo -> hi.
struct EdgeSide {
    std::uint32_t lo, hi;
    std::uint32_t triangle;  // local index in the shell's triangle list
    bool forward;
};

// The MFs of the shell, each once, with the orientation its use gives it (a reversed use flips it).
// A TF used twice (a sheet) contributes its MFs once, in the orientation of its first use.
std::vector<std::array<MeshVertexId, 3>> shell_triangles(const Brep& brep, ShellId shell, bool& closed) {
    auto uses = brep.shell_uses[shell];
    std::vector<FaceUse> sorted(uses.begin(), uses.end());
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const FaceUse& a, const FaceUse& b) { return a.face < b.face; });
    closed = true;
    std::vector<std::array<MeshVertexId, 3>> tris;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        if (i > 0 && sorted[i].face == sorted[i - 1].face) {
            closed = false;
            continue;
        }
        for (MeshFaceId mf : brep.face_mesh_faces[sorted[i].face]) {
            auto t = brep.mesh.triangles[mf];
            if (sorted[i].reversed) std::swap(t[1], t[2]);
            tris.push_back(t);
        }
    }
    return tris;
}

}  // namespace

ShellCheck check_shell(const Brep& brep, ShellId shell) {
    ShellCheck check;
    auto tris = shell_triangles(brep, shell, check.closed);
    const auto nt = static_cast<std::uint32_t>(tris.size());
    check.mesh_faces = nt;
    if (nt == 0) return check;

    std::vector<EdgeSide> sides;
    sides.reserve(3 * std::size_t(nt));
    std::vector<std::uint32_t> verts;
    verts.reserve(3 * std::size_t(nt));
    for (std::uint32_t t = 0; t < nt; ++t) {
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = tris[t][k].value, b = tris[t][(k + 1) % 3].value;
            sides.push_back({std::min(a, b), std::max(a, b), t, a < b});
            verts.push_back(a);
        }
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    check.mesh_vertices = static_cast<long long>(verts.size());
    std::sort(sides.begin(), sides.end(), [](const EdgeSide& x, const EdgeSide& y) {
        return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.triangle < y.triangle;
    });

    UnionFind triangles(nt);
    // Boundary edges (one incident triangle) join their end vertices; the boundary cycles are the
    // connected groups of that graph. Vertices are indexed by their position in `verts`.
    UnionFind boundary(verts.size());
    std::vector<char> on_boundary(verts.size(), 0);
    auto vertex_index = [&](std::uint32_t v) {
        return static_cast<std::uint32_t>(std::lower_bound(verts.begin(), verts.end(), v) - verts.begin());
    };
    bool orientable = true;
    long long edges = 0;
    for (std::size_t i = 0; i < sides.size();) {
        std::size_t j = i + 1;
        while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi) ++j;
        ++edges;
        const std::size_t n = j - i;
        for (std::size_t k = i + 1; k < j; ++k) triangles.unite(sides[i].triangle, sides[k].triangle);
        if (n == 1) {
            auto a = vertex_index(sides[i].lo), b = vertex_index(sides[i].hi);
            boundary.unite(a, b);
            on_boundary[a] = on_boundary[b] = 1;
        } else if (n == 2 && sides[i].forward == sides[i + 1].forward) {
            orientable = false;  // both triangles run the edge the same way
        }
        i = j;
    }
    check.mesh_edges = edges;
    check.euler = check.mesh_vertices - check.mesh_edges + check.mesh_faces;
    int components = 0;
    for (std::uint32_t t = 0; t < nt; ++t) components += triangles.find(t) == t;
    check.components = components;
    int cycles = 0;
    for (std::uint32_t v = 0; v < verts.size(); ++v) cycles += on_boundary[v] && boundary.find(v) == v;
    check.boundary_loops = cycles;
    check.orientable = orientable;
    if (orientable && components == 1) {
        long long twice = 2 - check.euler - cycles;
        if (twice >= 0 && twice % 2 == 0) check.genus = twice / 2;
    }
    return check;
}

void check_shells(Brep& brep) {
    brep.shell_checks.clear();
    brep.shell_checks.reserve(brep.num_shells());
    for (std::uint32_t s = 0; s < brep.num_shells(); ++s) brep.shell_checks.push_back(check_shell(brep, ShellId(s)));
}

double shell_volume(const Brep& brep, ShellId shell) {
    bool closed = true;
    auto tris = shell_triangles(brep, shell, closed);
    if (tris.empty()) return 0.0;
    // A sheet used twice encloses nothing: its two uses cancel, so it is left out.
    if (!closed) {
        auto uses = brep.shell_uses[shell];
        std::vector<FaceId> faces;
        for (const auto& u : uses) faces.push_back(u.face);
        std::sort(faces.begin(), faces.end());
        tris.clear();
        for (const auto& u : uses) {
            auto range = std::equal_range(faces.begin(), faces.end(), u.face);
            if (range.second - range.first > 1) continue;
            for (MeshFaceId mf : brep.face_mesh_faces[u.face]) {
                auto t = brep.mesh.triangles[mf];
                if (u.reversed) std::swap(t[1], t[2]);
                tris.push_back(t);
            }
        }
        if (tris.empty()) return 0.0;
    }
    // Tets from a point of the shell (not the origin) keep the terms small: less cancellation.
    const Point& o = brep.mesh.points[tris[0][0]];
    double six = 0.0;
    for (const auto& t : tris) {
        const Point& a = brep.mesh.points[t[0]];
        const Point& b = brep.mesh.points[t[1]];
        const Point& c = brep.mesh.points[t[2]];
        double ax = a[0] - o[0], ay = a[1] - o[1], az = a[2] - o[2];
        double bx = b[0] - o[0], by = b[1] - o[1], bz = b[2] - o[2];
        double cx = c[0] - o[0], cy = c[1] - o[1], cz = c[2] - o[2];
        six += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
    }
    return six / 6.0;
}

double region_volume_from_shells(const Brep& brep, RegionId region) {
    double v = 0.0;
    for (ShellId s : brep.region_shells[region]) v += shell_volume(brep, s);
    return v;
}

}  // namespace meshbrep
