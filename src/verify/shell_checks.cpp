// Shell verification (paper §9, DESIGN.md formulas) on each TS's mesh subcomplex: components,
// orientability, closedness, Euler characteristic, boundary cycles, genus; and the volume a shell
// encloses (divergence theorem). O(size of the shell): the shell's edges are the mesh edges
// (MeshEdges) its triangles use, counted in arrays stamped with the shell, so nothing is sorted.
#include "meshbrep/shell_checks.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "meshbrep/mesh_edges.hpp"
#include "util/union_find.hpp"

namespace meshbrep {
namespace {

// The TFs of the shell, each once, in TF order, with the orientation of its first use (a reversed
// use flips its MFs); CLOSED is false when a TF is used twice (a sheet). The shell's MFs are those
// of these TFs, read from face_mesh_faces as they are visited (no per-MF copy).
std::vector<FaceUse> shell_faces(const Brep& brep, ShellId shell, bool& closed) {
    auto uses = brep.shell_uses[shell];
    std::vector<FaceUse> sorted(uses.begin(), uses.end());
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const FaceUse& a, const FaceUse& b) { return a.face < b.face; });
    closed = true;
    std::size_t n = 0;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        if (i > 0 && sorted[i].face == sorted[i - 1].face) {
            closed = false;
            continue;
        }
        sorted[n++] = sorted[i];
    }
    sorted.resize(n);
    return sorted;
}

std::size_t mesh_face_count(const Brep& brep, const std::vector<FaceUse>& faces) {
    std::size_t n = 0;
    for (const FaceUse& u : faces) n += brep.face_mesh_faces.row_size(u.face);
    return n;
}

// Per mesh edge and mesh vertex, what the shell being checked has seen of it; a stamp tells whether
// an entry belongs to the current shell, so the arrays are cleared once for all (and again only if
// the stamps run out). One record per edge and per vertex: each visit is one cache line (the
// arrays are large and visited in MF order, not edge order), and an edge's record is 8 bytes.
struct Scratch {
    struct Edge {
        std::uint32_t key = 0;  // stamp << 4 | min(uses, 3) << 2 | forward (bit u: use u runs lo -> hi, u < 2)
        std::uint32_t first;    // local triangle of the first use
    };
    struct Vertex {
        std::uint32_t stamp = 0;
        std::uint32_t local;
    };
    static constexpr std::uint32_t kStamps = 1u << 28;  // stamps 1 .. kStamps - 1 fit the key
    std::vector<Edge> edge;
    std::vector<Vertex> vertex;
    std::vector<MeshEdgeId> touched;  // the shell's edges
    std::uint32_t stamp = 0;
    Scratch(std::size_t edges, std::size_t vertices) : edge(edges), vertex(vertices) {}
    // The stamp of the next shell checked.
    std::uint32_t next_stamp() {
        if (++stamp == kStamps) {
            std::fill(edge.begin(), edge.end(), Edge{});
            std::fill(vertex.begin(), vertex.end(), Vertex{});
            stamp = 1;
        }
        return stamp;
    }
};

ShellCheck check_one(const Brep& brep, const MeshEdges& edges, ShellId shell, Scratch& s) {
    ShellCheck check;
    const auto faces = shell_faces(brep, shell, check.closed);
    const auto nt = static_cast<std::uint32_t>(mesh_face_count(brep, faces));
    check.mesh_faces = nt;
    if (nt == 0) return check;
    const std::uint32_t stamp = s.next_stamp();

    UnionFind triangles(nt);
    std::uint32_t nverts = 0;
    s.touched.clear();
    std::uint32_t t = 0;  // the MF's local index in the shell
    for (const FaceUse& use : faces) {
        for (const MeshFaceId mf : brep.face_mesh_faces[use.face]) {
            const auto& corners = brep.mesh.triangles[mf];
            const auto& sides = edges.face_edges[mf];
            for (int k = 0; k < 3; ++k) {
                Scratch::Vertex& v = s.vertex[corners[k].value];
                if (v.stamp != stamp) v = {stamp, nverts++};
                // side k runs corner k -> k+1; a reversed use runs it the other way
                const bool forward = (corners[k] < corners[(k + 1) % 3]) != use.reversed;
                Scratch::Edge& e = s.edge[sides[k].value];
                if (e.key >> 4 != stamp) {
                    e = {stamp << 4 | 1u << 2 | std::uint32_t(forward), t};
                    s.touched.push_back(sides[k]);
                } else {
                    const std::uint32_t uses = (e.key >> 2) & 3u;
                    if (uses == 1) e.key |= std::uint32_t(forward) << 1;
                    if (uses < 3) e.key += 1u << 2;
                    triangles.unite(e.first, t);
                }
            }
            ++t;
        }
    }
    check.mesh_vertices = nverts;
    check.mesh_edges = static_cast<long long>(s.touched.size());

    // Boundary edges (one incident triangle) join their end vertices; the boundary cycles are the
    // connected groups of that graph, over the shell's local vertex indices.
    UnionFind boundary(nverts);
    std::vector<char> on_boundary(nverts, 0);
    bool orientable = true;
    for (MeshEdgeId id : s.touched) {
        const Scratch::Edge& e = s.edge[id.value];
        const std::uint32_t uses = (e.key >> 2) & 3u, forward = e.key & 3u;
        if (uses == 1) {
            const auto& ends = edges.ends[id];
            const std::uint32_t a = s.vertex[ends[0].value].local, b = s.vertex[ends[1].value].local;
            boundary.unite(a, b);
            on_boundary[a] = on_boundary[b] = 1;
        } else if (uses == 2 && (forward == 0 || forward == 3)) {
            orientable = false;  // both triangles run the edge the same way
        }
    }
    check.euler = check.mesh_vertices - check.mesh_edges + check.mesh_faces;
    int components = 0;
    for (std::uint32_t t = 0; t < nt; ++t) components += triangles.find(t) == t;
    check.components = components;
    int cycles = 0;
    for (std::uint32_t v = 0; v < nverts; ++v) cycles += on_boundary[v] && boundary.find(v) == v;
    check.boundary_loops = cycles;
    check.orientable = orientable;
    if (orientable && components == 1) {
        long long twice = 2 - check.euler - cycles;
        if (twice >= 0 && twice % 2 == 0) check.genus = twice / 2;
    }
    return check;
}

// The BRep's mesh edges, or (a BRep filled by hand, without them) EDGES built here.
const MeshEdges& mesh_edges_of(const Brep& brep, MeshEdges& local) {
    if (brep.mesh_edges.face_edges.size() == brep.mesh.num_triangles()) return brep.mesh_edges;
    local = build_mesh_edges(brep.mesh);
    return local;
}

}  // namespace

ShellCheck check_shell(const Brep& brep, ShellId shell) {
    MeshEdges local;
    const MeshEdges& edges = mesh_edges_of(brep, local);
    Scratch scratch(edges.size(), brep.mesh.num_vertices());
    return check_one(brep, edges, shell, scratch);
}

void check_shells(Brep& brep) {
    MeshEdges local;
    const MeshEdges& edges = mesh_edges_of(brep, local);
    Scratch scratch(edges.size(), brep.mesh.num_vertices());
    brep.shell_checks.clear();
    brep.shell_checks.reserve(brep.num_shells());
    for (ShellId s : brep.shell_ids()) brep.shell_checks.push_back(check_one(brep, edges, s, scratch));
}

double shell_volume(const Brep& brep, ShellId shell) {
    bool closed = true;
    auto faces = shell_faces(brep, shell, closed);
    // A sheet used twice encloses nothing: its two uses cancel, so it is left out (the others are
    // summed in the order of the uses).
    if (!closed) {
        auto uses = brep.shell_uses[shell];
        std::vector<FaceId> used(uses.size());
        for (std::size_t i = 0; i < uses.size(); ++i) used[i] = uses[i].face;
        std::sort(used.begin(), used.end());
        faces.clear();
        for (const FaceUse& u : uses) {
            const auto range = std::equal_range(used.begin(), used.end(), u.face);
            if (range.second - range.first == 1) faces.push_back(u);
        }
    }
    const auto first = std::find_if(faces.begin(), faces.end(), [&](const FaceUse& u) { return brep.face_mesh_faces.row_size(u.face) > 0; });
    if (first == faces.end()) return 0.0;
    // Tets from a point of the shell (not the origin) keep the terms small: less cancellation.
    const Point o = brep.mesh.points[brep.mesh.triangles[brep.face_mesh_faces[first->face][0]][0]];
    double six = 0.0;
    for (const FaceUse& use : faces) {
        for (const MeshFaceId mf : brep.face_mesh_faces[use.face]) {
            auto t = brep.mesh.triangles[mf];
            if (use.reversed) std::swap(t[1], t[2]);
            const Point& a = brep.mesh.points[t[0]];
            const Point& b = brep.mesh.points[t[1]];
            const Point& c = brep.mesh.points[t[2]];
            double ax = a[0] - o[0], ay = a[1] - o[1], az = a[2] - o[2];
            double bx = b[0] - o[0], by = b[1] - o[1], bz = b[2] - o[2];
            double cx = c[0] - o[0], cy = c[1] - o[1], cz = c[2] - o[2];
            six += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
        }
    }
    return six / 6.0;
}

double region_volume_from_shells(const Brep& brep, RegionId region) {
    double v = 0.0;
    for (ShellId s : brep.region_shells[region]) v += shell_volume(brep, s);
    return v;
}

}  // namespace meshbrep
