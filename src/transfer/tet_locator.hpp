// Point location in the old mesh for the field transfer: its cells split into tets, one bounding
// volume hierarchy (BVH) per region tag, and the tets' face neighbours within the region. Built in
// O(n) (radix sorts); a query is O(log n) in practice, or a walk through the neighbours from a tet
// near the point (a few steps for the next point of a spatially coherent sequence). Queries are
// read-only, so any number of threads may run them at once.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "meshbrep/mesh.hpp"
#include "meshbrep/spatial_order.hpp"
#include "util/huge_pages.hpp"
#include "util/parallel.hpp"
#include "util/radix_order.hpp"
#include "util/scratch.hpp"

namespace meshbrep::detail {

// One region's cells as tets: the four old nodes of each, and the old cell it came from (tables
// in a Scratch).
struct RegionTets {
    std::array<MeshVertexId, 4>* tets = nullptr;
    CellId* cell = nullptr;
    std::size_t size = 0;
};

// The tets cell_tets splits a cell of type T into.
constexpr int tet_count(CellType t) {
    return t == CellType::tet ? 1 : t == CellType::hex ? 6 : t == CellType::wedge ? 3 : 2;
}

// Cell C as tets into OUT (hex: 6 around its 0-6 diagonal, wedge: 3, pyramid: 2); returns how many.
// A tet in line; the other kinds by split_cell.
int split_cell(const VolumeMesh& mesh, CellId c, std::array<std::array<MeshVertexId, 4>, 6>& out);
inline int cell_tets(const VolumeMesh& mesh, CellId c, std::array<std::array<MeshVertexId, 4>, 6>& out) {
    if (mesh.cell_type[c] != CellType::tet) return split_cell(mesh, c, out);
    const auto nodes = mesh.cell_nodes[c];
    out[0] = {nodes[0], nodes[1], nodes[2], nodes[3]};
    return 1;
}

// The cells of each region tag as tets (cell_tets), in SCRATCH.
std::map<Tag, RegionTets> tets_by_region(const VolumeMesh& mesh, io::Scratch& scratch);

// The corners of tet T of MESH.
inline std::array<Point, 4> tet_points(const VolumeMesh& mesh, const std::array<MeshVertexId, 4>& t) {
    return {mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]};
}

struct Box {
    Point lo{}, hi{};
};

// The bounding box of tet X.
inline Box tet_box(const std::array<Point, 4>& x) {
    Box b{x[0], x[0]};
    for (int i = 1; i < 4; ++i)
        for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], x[i][k]), b.hi[k] = std::max(b.hi[k], x[i][k]);
    return b;
}

// The order of N items along a Morton curve of their points POINT_OF(i) (a 1024^3 grid over the
// points' bounding box; ties by index): queries in this order walk the same paths of a tree one
// after another. Their codes in that order too when SORTED_CODES is given. Two passes over the
// points (the box, then the codes), each split over THREADS, and an LSD radix sort: O(n). The
// sort's keys in SCRATCH.
template <class PointOf>
std::vector<std::uint32_t> morton_order(std::size_t n, PointOf&& point_of, unsigned threads, io::Scratch& scratch,
                                        std::vector<std::uint32_t>* sorted_codes = nullptr) {
    const unsigned chunks = unsigned(std::max<std::size_t>(1, std::min<std::size_t>(thread_count(threads), n / 65536)));
    std::vector<Box> part(chunks, Box{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}});
    for_chunks(chunks, n, 1, [&](unsigned chunk, std::size_t begin, std::size_t end) {
        Box& b = part[chunk];
        for (std::size_t i = begin; i < end; ++i) {
            const Point p = point_of(i);
            for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), b.hi[k] = std::max(b.hi[k], p[k]);
        }
    });
    Box b = part[0];
    for (const Box& x : part)
        for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], x.lo[k]), b.hi[k] = std::max(b.hi[k], x.hi[k]);
    constexpr int kDigits = 3;  // 30-bit codes
    std::vector<std::vector<std::uint32_t>> count(chunks, std::vector<std::uint32_t>(kDigits * kRadixBuckets, 0));
    const io::Scratch::Frame frame(scratch);
    std::uint64_t* const keys = scratch.take<std::uint64_t>(n);
    std::uint64_t* const tmp = scratch.take<std::uint64_t>(n);
    std::uint32_t* const codes = sorted_codes ? scratch.take<std::uint32_t>(n) : nullptr;
    for_chunks(chunks, n, 1, [&](unsigned chunk, std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Point p = point_of(i);
            std::array<std::uint32_t, 3> q{};
            for (int k = 0; k < 3; ++k) {
                const double extent = b.hi[k] - b.lo[k];
                const double t = extent > 0 ? (p[k] - b.lo[k]) / extent : 0;
                q[k] = std::uint32_t(std::clamp(t, 0.0, 1.0) * 1023);  // NaN: 0
            }
            const std::uint64_t code = morton_code(q[0], q[1], q[2]);
            keys[i] = code << 32 | i;
            if (sorted_codes) codes[i] = std::uint32_t(code);
            count_digits(code, kDigits, count[chunk].data());
        }
    });
    for (unsigned c = 1; c < chunks; ++c)
        for (std::size_t i = 0; i < count[0].size(); ++i) count[0][i] += count[c][i];
    std::vector<std::uint32_t> order = radix_order<std::uint32_t>(keys, tmp, n, kDigits, count[0]);
    if (sorted_codes) {
        io::resize_whole_huge(*sorted_codes, n);
        for (std::size_t i = 0; i < n; ++i) (*sorted_codes)[i] = codes[order[i]];
    }
    return order;
}

// Per tet of TETS (corners numbered 0 .. NODES - 1), the tet across the face opposite each corner;
// UINT32_MAX: none (a boundary face, or not matched: a hex's split face against a neighbour's
// other diagonal). The faces are bucketed under their least node: with nodes numbered through
// space, the buckets are visited through space and the links written near each other. O(#tets);
// the buckets in SCRATCH.
using FaceLinks = std::vector<std::array<std::uint32_t, 4>>;
FaceLinks face_links(const std::vector<std::array<std::uint32_t, 4>>& tets, std::size_t nodes, io::Scratch& scratch);

// Barycentric coordinates of P in tet X (they sum to 1; all >= 0 inside); false for a flat tet.
bool barycentric(const std::array<Point, 4>& x, const Point& p, std::array<double, 4>& bary);

// |volume| of tet X.
double tet_volume(const std::array<Point, 4>& x);

struct Located {
    std::uint32_t tet = UINT32_MAX;  // index in the region's tets; UINT32_MAX: the region is empty
    std::array<double, 4> bary{};    // of the point in that tet (outside it: some < 0)
    double distance = 0;             // from the tet; 0 inside
};

class TetLocator {
public:
    // TETS in Morton order of their boxes' centres, their nodes numbered 0, 1, ... in the order the
    // tets first use them (so near each other in memory too), with copies of those nodes' points;
    // keeps them, not MESH. No tree and no links yet. LOCAL_OF: scratch, UINT32_MAX for each of
    // MESH's nodes (or empty) before and after. The sort on THREADS threads, its keys in SCRATCH.
    TetLocator(const VolumeMesh& mesh, const RegionTets& tets, std::vector<std::uint32_t>& local_of, unsigned threads,
               io::Scratch& scratch);
    // The tree over the tets; the tets' face neighbours (face_links, its buckets in SCRATCH). Once
    // each, before any query; the two may run at once.
    void build_tree();
    void link(io::Scratch& scratch);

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

    // The region's tets, in the locator's own order (tet indices are positions in it): how many,
    // the old cell of each, its corners, and the old mesh's node at corner I.
    std::size_t size() const { return cell_.size(); }
    const std::vector<CellId>& cells() const { return cell_; }
    std::array<Point, 4> corners(std::uint32_t tet) const {
        const auto& t = local_[tet];
        return {points_[t[0]], points_[t[1]], points_[t[2]], points_[t[3]]};
    }
    MeshVertexId node(std::uint32_t tet, int i) const { return mesh_node_[local_[tet][i]]; }

private:
    static constexpr int kMaxDepth = 96;  // 30 octree levels, then halves of equal codes: < 64
    // 32 bytes: the box in floats, rounded outwards (so it holds the tets' double box).
    struct Node {
        std::array<float, 3> lo{}, hi{};
        std::uint32_t first = 0, count = 0;  // leaf: tets [first, first + count); inner (count 0): children first, first + 1
        Box box() const { return {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}; }
        void set_box(const Box& b);
    };
    double distance(std::uint32_t tet, const Point& p, std::array<double, 4>& bary) const;

    std::vector<CellId> cell_;
    std::vector<std::array<std::uint32_t, 4>> local_;  // per tet, its corners' local node numbers
    std::vector<Point> points_;                        // per local node, its point
    std::vector<MeshVertexId> mesh_node_;              // per local node, the old mesh's node
    std::vector<std::uint32_t> codes_;                 // the tets' Morton codes, until build_tree
    std::vector<Node> nodes_;
    FaceLinks next_;  // link(): face neighbours, locator indices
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
        if (!overlaps(n.box(), box)) continue;
        if (n.count == 0) {
            stack[top++] = n.first;
            stack[top++] = n.first + 1;
            continue;
        }
        for (std::uint32_t t = n.first; t < n.first + n.count; ++t)
            if (overlaps(tet_box(corners(t)), box)) visit(t);
    }
}

}  // namespace meshbrep::detail
