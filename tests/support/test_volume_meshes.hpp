// Tiny tagged volume meshes built in code for the volume-path tests, and a BRep with one TF per MF
// (so that shells and regions can be checked without the surface stages).
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "meshbrep/boundary.hpp"
#include "meshbrep/brep.hpp"
#include "meshbrep/mesh.hpp"

namespace test {

using namespace meshbrep;

inline void add_cell(VolumeMesh& m, CellType t, std::vector<std::uint32_t> nodes, Tag tag) {
    m.cell_type.push_back(t);
    for (auto n : nodes) m.cell_nodes.push_item(MeshVertexId(n));
    m.cell_nodes.close_row();
    m.cell_tag.push_back(tag);
}

inline void add_facet(VolumeMesh& m, std::vector<std::uint32_t> nodes, Tag tag) {
    for (auto n : nodes) m.facet_nodes.push_item(MeshVertexId(n));
    m.facet_nodes.close_row();
    m.facet_tag.push_back(tag);
}

// Node (i, j, k) of an (nx+1) x (ny+1) x (nz+1) lattice of unit spacing.
struct Grid {
    int nx, ny, nz;
    std::uint32_t node(int i, int j, int k) const { return std::uint32_t((k * (ny + 1) + j) * (nx + 1) + i); }
};

inline void add_grid_points(VolumeMesh& m, const Grid& g) {
    for (int k = 0; k <= g.nz; ++k)
        for (int j = 0; j <= g.ny; ++j)
            for (int i = 0; i <= g.nx; ++i) m.points.push_back({double(i), double(j), double(k)});
}

// Hexes of a unit lattice; tag(i, j, k) gives the tag of cell (i, j, k), kNoTag - 1 leaves it out.
inline constexpr Tag kHole = kNoTag + 1;
inline VolumeMesh hex_block(const Grid& g, const std::function<Tag(int, int, int)>& tag) {
    VolumeMesh m;
    add_grid_points(m, g);
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                Tag t = tag(i, j, k);
                if (t == kHole) continue;
                add_cell(m, CellType::hex,
                         {g.node(i, j, k), g.node(i + 1, j, k), g.node(i + 1, j + 1, k), g.node(i, j + 1, k),
                          g.node(i, j, k + 1), g.node(i + 1, j, k + 1), g.node(i + 1, j + 1, k + 1),
                          g.node(i, j + 1, k + 1)},
                         t);
            }
    return m;
}

// The same lattice, each cube split into 6 tets around its diagonal (0,0,0)-(1,1,1) (Kuhn
// triangulation: conforming between neighbouring cubes). All tets positive, or when INVERT_SOME,
// those of odd permutations inverted (negative volume).
inline VolumeMesh tet_block(const Grid& g, const std::function<Tag(int, int, int)>& tag, bool invert_some = false) {
    VolumeMesh m;
    add_grid_points(m, g);
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    const bool odd[6] = {false, true, true, false, false, true};
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                Tag t = tag(i, j, k);
                if (t == kHole) continue;
                for (int q = 0; q < 6; ++q) {
                    const auto& p = perms[q];
                    int c[3] = {i, j, k};
                    std::vector<std::uint32_t> nodes{g.node(c[0], c[1], c[2])};
                    for (int s = 0; s < 3; ++s) {
                        c[p[s]] += 1;
                        nodes.push_back(g.node(c[0], c[1], c[2]));
                    }
                    if (odd[q] && !invert_some) std::swap(nodes[2], nodes[3]);
                    add_cell(m, CellType::tet, nodes, t);
                }
            }
    return m;
}

// A BRep on the extracted surface with every MF its own TF (sides and tags from the MF).
inline Brep brep_one_face_per_triangle(const VolumeBoundary& vb) {
    Brep b;
    b.mesh = vb.surface;
    for (std::uint32_t t = 0; t < b.mesh.num_triangles(); ++t) {
        b.face_mesh_faces.push_row(std::array<MeshFaceId, 1>{MeshFaceId(t)});
        b.face_loops.close_row();
        b.face_bounding_edges.close_row();
        b.face_regions.push_back(b.mesh.triangle_regions[MeshFaceId(t)]);
        b.face_surface_tag.push_back(b.mesh.has_surface_tags() ? b.mesh.surface_tag[MeshFaceId(t)] : kNoTag);
        b.mesh_face_face.push_back(FaceId(t));
    }
    return b;
}

}  // namespace test
