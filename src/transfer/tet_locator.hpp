// Point location in the old mesh for the field transfer: its cells split into tets, one bounding
// volume hierarchy (BVH) per region tag, and the tets' face neighbours within the region. Built in
// O(n log n); a query is O(log n) in practice, or a walk through the neighbours from a tet near
// the point (a few steps for the next point of a spatially coherent sequence). Queries are
// read-only, so any number of threads may run them at once.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "meshbrep/mesh.hpp"

namespace meshbrep::detail {

// One region's cells as tets: the four old nodes of each, and the old cell it came from.
struct RegionTets {
    std::vector<std::array<MeshVertexId, 4>> tets;
    std::vector<CellId> cell;
};

// Cell C as tets into OUT (hex: 6 around its 0-6 diagonal, wedge: 3, pyramid: 2); returns how many.
int cell_tets(const VolumeMesh& mesh, CellId c, std::array<std::array<MeshVertexId, 4>, 6>& out);

// The cells of each region tag as tets (cell_tets).
std::map<Tag, RegionTets> tets_by_region(const VolumeMesh& mesh);

// Per tet, the tet across the face opposite each corner; UINT32_MAX: none (a boundary face, one
// shared with another region's tet, or not matched: a hex's split face against a neighbour's other
// diagonal). By region tag, indexed like tets_by_region's tets. O(#tets), sharing no state with
// tets_by_region (the two can run at once).
using FaceLinks = std::vector<std::array<std::uint32_t, 4>>;
std::map<Tag, FaceLinks> face_links(const VolumeMesh& mesh);

// The corners of tet T of MESH.
inline std::array<Point, 4> tet_points(const VolumeMesh& mesh, const std::array<MeshVertexId, 4>& t) {
    return {mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]};
}

// The indices of POINTS along a Morton curve of their bounding box (ties by index): queries in
// this order walk the same paths of a tree one after another.
std::vector<std::uint32_t> spatial_order(const std::vector<Point>& points);
// The Morton codes of POINTS on a 1024^3 grid over their bounding box, and their indices sorted by
// them (ties by index).
std::vector<std::uint64_t> morton_keys(const std::vector<Point>& points);
std::vector<std::uint32_t> key_order(const std::vector<std::uint64_t>& keys);

// Barycentric coordinates of P in tet X (they sum to 1; all >= 0 inside); false for a flat tet.
bool barycentric(const std::array<Point, 4>& x, const Point& p, std::array<double, 4>& bary);

// |volume| of tet X.
double tet_volume(const std::array<Point, 4>& x);

struct Box {
    Point lo{}, hi{};
};

struct Located {
    std::uint32_t tet = UINT32_MAX;  // index in the region's tets; UINT32_MAX: the region is empty
    std::array<double, 4> bary{};    // of the point in that tet (outside it: some < 0)
    double distance = 0;             // from the tet; 0 inside
};

class TetLocator {
public:
    TetLocator(const VolumeMesh& mesh, RegionTets tets);  // keeps the corners, not MESH
    // Takes the face neighbours of the tets (face_links' of this region, in RegionTets' order).
    void link(const FaceLinks& links);

    // The tet holding P (the one it lies deepest in, when on a face), else the nearest tet.
    Located locate(const Point& p) const;
    // The same result, walking from tet START (a locator index; UINT32_MAX: none) towards P across
    // the face of the most negative barycentric coordinate; it stops in a tet P lies deep inside
    // (all coordinates > kDeep: no other tet of a valid mesh holds P, so the tree would give the
    // same one) and otherwise (P near a face, outside the region, a flat tet, no links, more than
    // kWalkSteps steps) asks the tree.
    Located locate(const Point& p, std::uint32_t start) const;
    static constexpr double kDeep = 1e-6;
    static constexpr int kWalkSteps = 32;
    // Calls VISIT(tet index) for every tet whose bounding box overlaps BOX.
    template <class Visit>
    void for_overlapping(const Box& box, Visit&& visit) const;

    // The region's tets, in the locator's own order (tet indices are positions in it).
    const RegionTets& tets() const { return tets_; }
    const std::array<Point, 4>& corners(std::uint32_t tet) const { return corners_[tet]; }

private:
    static constexpr int kMaxDepth = 96;  // 30 octree levels, then halves of equal codes: < 64
    struct Node {
        Box box;
        std::uint32_t first = 0, count = 0;  // leaf: tets [first, first + count); inner: count 0
        std::uint32_t left = 0, right = 0;   // children (inner nodes)
    };
    double distance(std::uint32_t tet, const Point& p, std::array<double, 4>& bary) const;

    RegionTets tets_;
    std::vector<Box> tet_box_;
    std::vector<std::array<Point, 4>> corners_;
    std::vector<Node> nodes_;
    std::vector<std::uint32_t> order_;                 // per locator index, its index in RegionTets
    std::vector<std::array<std::uint32_t, 4>> next_;  // link(): face neighbours, locator indices
};

inline bool overlaps(const Box& a, const Box& b) {
    for (int k = 0; k < 3; ++k)
        if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
    return true;
}

template <class Visit>
void TetLocator::for_overlapping(const Box& box, Visit&& visit) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[kMaxDepth + 1] = {0};  // depth-first: at most one pending sibling per level
    int top = 1;
    while (top) {
        const Node& n = nodes_[stack[--top]];
        if (!overlaps(n.box, box)) continue;
        if (n.count == 0) {
            stack[top++] = n.left;
            stack[top++] = n.right;
            continue;
        }
        for (std::uint32_t t = n.first; t < n.first + n.count; ++t)
            if (overlaps(tet_box_[t], box)) visit(t);
    }
}

}  // namespace meshbrep::detail
