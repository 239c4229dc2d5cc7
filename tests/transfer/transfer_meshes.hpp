// Cube meshes for the transfer tests, built in code: an n x n x n grid of the cube [0, 1]^3 as hexes,
// or as tets (5 per hex, the split mirrored in every other hex so that the faces match):
//
//      7-------6        5 tets of an even hex: the corners 0, 2, 5, 7 cut off, (1, 3, 4, 6) inside;
//     /|      /|        an odd hex cuts off 1, 3, 4, 6 and keeps (0, 2, 5, 7) inside.
//    4-------5 |
//    | 3-----|-2
//    |/      |/
//    0-------1
//
// Region tags by the cell's centroid (TAG(centroid)); MAP moves the nodes (a different mesh of
// nearly the same body).
#pragma once

#include <array>
#include <functional>

#include "meshbrep/mesh.hpp"

namespace meshbrep::test {

enum class GridCells { hex, tet5 };

inline VolumeMesh cube_grid(int n, GridCells cells, const std::function<Tag(const Point&)>& tag = {},
                            const std::function<Point(const Point&)>& map = {}) {
    VolumeMesh m;
    auto node = [n](int i, int j, int k) { return MeshVertexId(std::uint32_t((k * (n + 1) + j) * (n + 1) + i)); };
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const Point p{double(i) / n, double(j) / n, double(k) / n};
                m.points.push_back(map ? map(p) : p);
            }
    auto add = [&](CellType t, std::vector<MeshVertexId> nodes, const Point& centre) {
        m.cell_type.push_back(t);
        m.cell_nodes.push_row(nodes);
        m.cell_tag.push_back(tag ? tag(centre) : 1);
    };
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const std::array<MeshVertexId, 8> c{node(i, j, k),         node(i + 1, j, k),     node(i + 1, j + 1, k),
                                                    node(i, j + 1, k),     node(i, j, k + 1),     node(i + 1, j, k + 1),
                                                    node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)};
                const Point centre{(i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n};
                if (cells == GridCells::hex) {
                    add(CellType::hex, {c.begin(), c.end()}, centre);
                    continue;
                }
                const bool even = (i + j + k) % 2 == 0;
                const std::array<std::array<int, 4>, 5> even_tets{{{0, 1, 3, 4}, {2, 1, 3, 6}, {5, 1, 4, 6}, {7, 3, 4, 6}, {1, 3, 4, 6}}};
                const std::array<std::array<int, 4>, 5> odd_tets{{{1, 0, 2, 5}, {3, 0, 2, 7}, {4, 0, 5, 7}, {6, 2, 5, 7}, {0, 2, 5, 7}}};
                for (const auto& t : even ? even_tets : odd_tets) add(CellType::tet, {c[t[0]], c[t[1]], c[t[2]], c[t[3]]}, centre);
            }
    return m;
}

// The centroid of cell C.
inline Point centroid(const VolumeMesh& m, CellId c) {
    Point s{0, 0, 0};
    for (MeshVertexId v : m.cell_nodes[c])
        for (int k = 0; k < 3; ++k) s[k] += m.points[v][k];
    for (double& x : s) x /= double(m.cell_nodes[c].size());
    return s;
}

}  // namespace meshbrep::test
