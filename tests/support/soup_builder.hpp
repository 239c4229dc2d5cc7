// A polygon soup from literal points, polygons (corner indices) and optional tags, for the soup tests.
#pragma once

#include <vector>

#include "meshbrep/mesh.hpp"

namespace meshbrep::test {

inline PolygonSoup make_soup(const std::vector<Point>& pts, const std::vector<std::vector<std::uint32_t>>& polys,
                             const std::vector<Tag>& tags = {}) {
    PolygonSoup s;
    for (const auto& p : pts) s.points.push_back(p);
    for (const auto& poly : polys) {
        for (auto v : poly) s.polygons.push_item(MeshVertexId(v));
        s.polygons.close_row();
    }
    for (auto t : tags) s.polygon_tag.push_back(t);
    return s;
}

}  // namespace meshbrep::test
