// Hand-built BReps of boxes for the writer tests: every box side is one TF (a quad cut into an
// n x n grid of squares, two triangles each), every box edge one TE, every corner one TV.
//
// Boxes from the catalogue (catalogue.hpp): its corner numbering and its outward sides, each
// listed counter-clockwise seen from outside, so that a loop has the face to its left looking
// against the normal.
//
// cube(n):       [0,1]^3, one region (tag 7): 8 TV, 12 TE, 6 TL, 6 TF, 1 TS, 1 TR.
// two_blocks(n): [0,1]x[0,1]^2 (region 0, tag 100) and [1,2]x[0,1]^2 (region 1, tag 107) sharing the
//                side x = 1, whose normal points +x (out of region 0, the smaller id):
//                12 TV, 20 TE, 11 TL, 11 TF, 2 TS, 2 TR.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "catalogue.hpp"
#include "meshbrep/brep.hpp"
#include "meshbrep/write_brep.hpp"

namespace fixture {

using namespace meshbrep;

struct Quad {
    std::array<Point, 4> corners;  // counter-clockwise about the normal
    int front = -1, back = -1;     // region index on the normal side / behind (-1: outside)
    Tag surface_tag = kNoTag;
};

struct Model {
    Brep brep;
    int n = 1;
    std::map<std::array<long long, 3>, MeshVertexId> index;  // grid point -> MV

    static std::array<long long, 3> key(const Point& p) {
        return {std::llround(p[0] * 1e6), std::llround(p[1] * 1e6), std::llround(p[2] * 1e6)};
    }
    MeshVertexId find(const Point& p) const {
        auto it = index.find(key(p));
        return it == index.end() ? MeshVertexId() : it->second;
    }
    MeshVertexId vertex(const Point& p) {
        auto [it, fresh] = index.try_emplace(key(p), brep.mesh.points.next_id());
        if (fresh) brep.mesh.points.push_back(p);
        return it->second;
    }
};

inline Point lerp(const Point& a, const Point& b, double t) {
    return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

using meshbrep::test::box_sides;  // the six sides, outward: -z, +z, -y, +y, -x, +x

inline Model build(const std::vector<Quad>& quads, int n, const std::vector<Tag>& region_tags) {
    Model m;
    m.n = n;
    Brep& b = m.brep;
    std::map<std::pair<MeshVertexId, MeshVertexId>, EdgeId> edge_of;  // sorted corner pair -> TE
    std::map<MeshVertexId, VertexId> tv_of;
    auto tv = [&](MeshVertexId mv) {
        auto [it, fresh] = tv_of.try_emplace(mv, b.vertex_mesh_vertex.next_id());
        if (fresh) b.vertex_mesh_vertex.push_back(mv);
        return it->second;
    };
    for (std::size_t q = 0; q < quads.size(); ++q) {
        const auto& c = quads[q].corners;
        const FaceId f(static_cast<std::uint32_t>(q));
        auto grid = [&](int i, int j) {
            return m.vertex(lerp(lerp(c[0], c[1], double(i) / n), lerp(c[3], c[2], double(i) / n), double(j) / n));
        };
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const MeshVertexId a = grid(i, j), bb = grid(i + 1, j), cc = grid(i + 1, j + 1), d = grid(i, j + 1);
                for (auto tri : {std::array{a, bb, cc}, std::array{a, cc, d}}) {
                    b.face_mesh_faces.push_item(b.mesh.triangles.next_id());
                    b.mesh.triangles.push_back(tri);
                    b.mesh.surface_tag.push_back(quads[q].surface_tag);
                    b.mesh_face_face.push_back(f);
                }
            }
        b.face_mesh_faces.close_row();
        // Loop: sides 0->1, 1->2, 2->3, 3->0 of the quad.
        for (int s = 0; s < 4; ++s) {
            const Point &p = c[s], &r = c[(s + 1) % 4];
            const MeshVertexId mp = m.vertex(p), mr = m.vertex(r);
            auto k = std::minmax(mp, mr);
            auto it = edge_of.find(k);
            if (it == edge_of.end()) {  // a new TE, directed as this loop walks it
                it = edge_of.emplace(k, b.edge_ends.next_id()).first;
                b.edge_ends.push_back({tv(mp), tv(mr)});
                for (int t = 0; t <= n; ++t) b.edge_chain.push_item(m.vertex(lerp(p, r, double(t) / n)));
                b.edge_chain.close_row();
                b.edge_mesh_edges.close_row();  // MEs are not needed by the writers
                b.loop_uses.push_item({it->second, false});
            } else {
                b.loop_uses.push_item({it->second, b.vertex_mesh_vertex[b.edge_ends[it->second][0]] != mp});
            }
        }
        b.loop_face.push_back(f);
        b.loop_uses.close_row();
        b.face_loops.push_row(std::array{LoopId(static_cast<std::uint32_t>(q))});
        b.face_bounding_edges.close_row();
        auto rid = [](int r) { return r < 0 ? RegionId() : RegionId(static_cast<std::uint32_t>(r)); };
        b.face_regions.push_back({rid(quads[q].front), rid(quads[q].back)});
        b.face_surface_tag.push_back(quads[q].surface_tag);
    }
    for (std::size_t t = 0; t < b.mesh.num_triangles(); ++t)
        b.mesh.triangle_regions.push_back(b.face_regions[b.mesh_face_face[MeshFaceId(static_cast<std::uint32_t>(t))]]);
    b.mesh_vertex_vertex.resize(b.mesh.num_vertices());
    for (std::size_t v = 0; v < b.num_vertices(); ++v)
        b.mesh_vertex_vertex[b.vertex_mesh_vertex[VertexId(static_cast<std::uint32_t>(v))]] =
            VertexId(static_cast<std::uint32_t>(v));
    // One shell per region: same where the normal points out of it (it is behind), else reversed.
    for (std::size_t r = 0; r < region_tags.size(); ++r) {
        for (std::size_t q = 0; q < quads.size(); ++q) {
            if (quads[q].back == int(r)) b.shell_uses.push_item({FaceId(static_cast<std::uint32_t>(q)), false});
            if (quads[q].front == int(r)) b.shell_uses.push_item({FaceId(static_cast<std::uint32_t>(q)), true});
        }
        const ShellId s = b.shell_uses.close_row();
        b.shell_region.push_back(RegionId(static_cast<std::uint32_t>(r)));
        b.shell_checks.push_back({});
        b.region_shells.push_row(std::array{s});
        b.region_tag.push_back(region_tags[r]);
        b.region_volume.push_back(1.0);
    }
    return m;
}

inline Model cube(int n) {
    std::vector<Quad> quads;
    for (const auto& s : box_sides(meshbrep::test::unit_cube.lo, meshbrep::test::unit_cube.hi)) quads.push_back({s, -1, 0, kNoTag});
    return build(quads, n, {7});
}

// Sides 0..4 of the left block are TFs 0..4, the shared side x = 1 is TF 5, the right block's
// other sides are TFs 6..10. Surface tags: 1 on the outer sides, 2 on the shared side.
inline Model two_blocks(int n) {
    std::vector<Quad> quads;
    auto left = box_sides(meshbrep::test::unit_cube.lo, meshbrep::test::unit_cube.hi), right = box_sides(meshbrep::test::right_cube.lo, meshbrep::test::right_cube.hi);
    for (int s = 0; s < 5; ++s) quads.push_back({left[s], -1, 0, 1});
    quads.push_back({left[5], 1, 0, 2});
    for (int s : {0, 1, 2, 3, 5}) quads.push_back({right[s], -1, 1, 1});
    Model m = build(quads, n, {100, 107});
    m.brep.mesh.tag_names = {{1, "outer"}, {2, "interface"}};
    return m;
}

// Hexes of the grid of a Model of boxes whose sides are unit squares: one hex per grid cube of
// side 1/n inside box [lo, hi] (region r). Surface MVs keep their ids; inner nodes follow them.
inline void add_hexes(VolumeMesh& vol, IdVector<CellId, RegionId>& cell_region, Model& m, Point lo, Point hi,
                      int r, Tag tag) {
    if (vol.points.empty()) vol.points = m.brep.mesh.points;
    const int n = m.n;
    const int nx = int(std::lround((hi[0] - lo[0]) * n)), ny = int(std::lround((hi[1] - lo[1]) * n)),
              nz = int(std::lround((hi[2] - lo[2]) * n));
    auto node = [&](int i, int j, int k) {
        const Point p{lo[0] + double(i) / n, lo[1] + double(j) / n, lo[2] + double(k) / n};
        MeshVertexId id = m.find(p);
        if (!id.valid()) {
            id = vol.points.next_id();
            vol.points.push_back(p);
            m.index.emplace(Model::key(p), id);
        }
        return id;
    };
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                vol.cell_nodes.push_row(std::array{node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                                                   node(i, j + 1, k), node(i, j, k + 1), node(i + 1, j, k + 1),
                                                   node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)});
                vol.cell_type.push_back(CellType::hex);
                vol.cell_tag.push_back(tag);
                cell_region.push_back(RegionId(static_cast<std::uint32_t>(r)));
            }
}

}  // namespace fixture
