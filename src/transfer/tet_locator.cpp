// The old mesh's cells as tets per region, and the BVH that finds the tet holding a point (or the
// nearest one). The tets in Morton order, split at octree cells' halves, leaves of at most 4 tets;
// explicit stacks.
#include "transfer/tet_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "meshbrep/spatial_order.hpp"
#include "util/huge_pages.hpp"
#include "util/parallel.hpp"
#include "util/point_triangle.hpp"
#include "util/radix_order.hpp"
#include "util/small_sort.hpp"
#include "util/vec3.hpp"

namespace meshbrep::detail {
namespace {

constexpr std::uint32_t kLeafSize = 4;

// The split of each cell kind into tets, by corner position (mesh.hpp's corner order).
constexpr std::array<std::array<int, 4>, 6> kHexTets{{{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}}};
constexpr std::array<std::array<int, 4>, 3> kWedgeTets{{{0, 1, 2, 5}, {0, 1, 5, 4}, {0, 4, 5, 3}}};
constexpr std::array<std::array<int, 4>, 2> kPyramidTets{{{0, 1, 2, 4}, {0, 2, 3, 4}}};

double box_distance2(const Box& b, const Point& p) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
        const double d = std::max({b.lo[k] - p[k], 0.0, p[k] - b.hi[k]});
        d2 += d * d;
    }
    return d2;
}

}  // namespace


int split_cell(const VolumeMesh& mesh, CellId c, std::array<std::array<MeshVertexId, 4>, 6>& out) {
    const auto nodes = mesh.cell_nodes[c];
    int count = 0;
    auto add = [&](const auto& split) {
        for (const auto& t : split) out[count++] = {nodes[t[0]], nodes[t[1]], nodes[t[2]], nodes[t[3]]};
    };
    switch (mesh.cell_type[c]) {
        case CellType::tet: add(std::array<std::array<int, 4>, 1>{{{0, 1, 2, 3}}}); break;
        case CellType::hex: add(kHexTets); break;
        case CellType::wedge: add(kWedgeTets); break;
        case CellType::pyramid: add(kPyramidTets); break;
    }
    return count;
}

std::map<Tag, RegionTets> tets_by_region(const VolumeMesh& mesh, io::Scratch& scratch) {
    std::map<Tag, std::size_t> count;
    for (CellId c : mesh.cell_ids()) count[mesh.cell_tag[c]] += std::size_t(tet_count(mesh.cell_type[c]));
    std::map<Tag, RegionTets> out;
    for (const auto& [tag, n] : count) {
        RegionTets& r = out[tag];
        r.tets = scratch.take<std::array<MeshVertexId, 4>>(n);
        r.cell = scratch.take<CellId>(n);
    }
    std::array<std::array<MeshVertexId, 4>, 6> split;
    RegionTets* last = nullptr;
    Tag last_tag = kNoTag;
    for (CellId c : mesh.cell_ids()) {
        if (!last || mesh.cell_tag[c] != last_tag) last_tag = mesh.cell_tag[c], last = &out[last_tag];
        RegionTets& r = *last;
        for (int i = 0, n = cell_tets(mesh, c, split); i < n; ++i) {
            r.tets[r.size] = split[i];
            r.cell[r.size++] = c;
        }
    }
    return out;
}

FaceLinks face_links(const std::vector<std::array<std::uint32_t, 4>>& tets, std::size_t nodes, io::Scratch& scratch) {
    FaceLinks out;
    io::resize_whole_huge(out, tets.size());
    std::fill(out.begin(), out.end(), std::array<std::uint32_t, 4>{UINT32_MAX, UINT32_MAX, UINT32_MAX, UINT32_MAX});
    // Each face under its least node, with its other two nodes and its tet and the corner opposite
    // it (4 tet + corner): 12 bytes.
    if (tets.size() >= (std::size_t{1} << 30)) throw std::length_error("face_links: 2^30 tets or more in one region");
    struct Face {
        std::uint32_t b, c, side;
    };
    auto face_of = [&](const std::array<std::uint32_t, 4>& t, int i) {
        return sorted3(t[(i + 1) % 4], t[(i + 2) % 4], t[(i + 3) % 4]);
    };
    const io::Scratch::Frame frame(scratch);
    std::uint32_t* const start = scratch.take<std::uint32_t>(nodes + 2);
    std::fill(start, start + nodes + 2, 0);
    for (const auto& t : tets)
        for (int i = 0; i < 4; ++i) ++start[face_of(t, i)[0] + 2];
    for (std::size_t i = 0; i < nodes; ++i) start[i + 2] += start[i + 1];
    Face* const faces = scratch.take<Face>(4 * tets.size());
    for (std::size_t t = 0; t < tets.size(); ++t)
        for (int i = 0; i < 4; ++i) {
            const auto f = face_of(tets[t], i);
            faces[start[f[0] + 1]++] = {f[1], f[2], std::uint32_t(4 * t + i)};
        }
    // Matched within each bucket: exactly two faces with the same other nodes, of two tets; a face
    // with a repeated node matches nothing.
    for (std::size_t a = 0; a < nodes; ++a) {
        Face* begin = faces + start[a];
        Face* end = faces + start[a + 1];
        small_stable_sort(begin, end, [](const Face& x, const Face& y) {
            return x.b != y.b ? x.b < y.b : x.c != y.c ? x.c < y.c : x.side < y.side;
        });
        for (Face* i = begin; i != end;) {
            Face* j = i + 1;
            while (j != end && j->b == i->b && j->c == i->c) ++j;
            if (j == i + 2 && i->b != a && i->b != i->c) {  // (i + 1) read only when it is in the bucket
                const std::uint32_t x = i->side, y = (i + 1)->side;
                if (x / 4 != y / 4) out[x / 4][x % 4] = y / 4, out[y / 4][y % 4] = x / 4;
            }
            i = j;
        }
    }
    return out;
}

bool barycentric(const std::array<Point, 4>& x, const Point& p, std::array<double, 4>& bary) {
    const Point b = sub(x[1], x[0]), c = sub(x[2], x[0]), d = sub(x[3], x[0]), q = sub(p, x[0]);
    const double vol = det(b, c, d);
    if (vol == 0 || !std::isfinite(vol)) return false;
    bary[1] = det(q, c, d) / vol;
    bary[2] = det(b, q, d) / vol;
    bary[3] = det(b, c, q) / vol;
    bary[0] = 1 - bary[1] - bary[2] - bary[3];
    return true;
}

double tet_volume(const std::array<Point, 4>& x) {
    return std::abs(det(sub(x[1], x[0]), sub(x[2], x[0]), sub(x[3], x[0]))) / 6;
}

TetLocator::TetLocator(const VolumeMesh& mesh, const RegionTets& tets, std::vector<std::uint32_t>& local_of,
                       unsigned threads, io::Scratch& scratch) {
    const std::size_t n = tets.size;
    if (n == 0) return;
    // The tets in Morton order of their box centres (ties by index), their nodes numbered as the
    // tets first use them, the points beside them: a query reads memory near the last one's.
    const std::vector<std::uint32_t> order = morton_order(
        n,
        [&](std::size_t i) {
            const Box b = tet_box(tet_points(mesh, tets.tets[i]));
            return mul(add(b.lo, b.hi), 0.5);
        },
        threads, scratch, &codes_);
    io::resize_whole_huge(cell_, n), io::resize_whole_huge(local_, n);
    local_of.resize(mesh.points.size(), UINT32_MAX);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& t = tets.tets[order[i]];
        cell_[i] = tets.cell[order[i]];
        for (int k = 0; k < 4; ++k) {
            std::uint32_t& l = local_of[t[k].value];
            if (l == UINT32_MAX) l = std::uint32_t(mesh_node_.size()), mesh_node_.push_back(t[k]);
            local_[i][k] = l;
        }
    }
    io::resize_whole_huge(points_, mesh_node_.size());
    for (std::size_t v = 0; v < mesh_node_.size(); ++v) points_[v] = mesh.points[mesh_node_[v]], local_of[mesh_node_[v].value] = UINT32_MAX;
}

void TetLocator::build_tree() {
    const std::size_t n = local_.size();
    if (n == 0 || !nodes_.empty()) return;
    // A node splits its range where the highest bit its first and last codes differ in changes
    // (an octree cell's halves), or in the middle when they are equal; nodes in depth-first order.
    io::reserve_whole_huge(nodes_, 2 * n);  // a binary tree of n leaves at most: never moved
    nodes_.push_back({});
    struct Todo {
        std::uint32_t node, first, count;
    };
    std::vector<Todo> todo{{0, 0, std::uint32_t(n)}};
    while (!todo.empty()) {
        const Todo t = todo.back();
        todo.pop_back();
        if (t.count <= kLeafSize) {
            nodes_[t.node].first = t.first;
            nodes_[t.node].count = t.count;
            continue;
        }
        const std::uint32_t a = codes_[t.first], z = codes_[t.first + t.count - 1];
        std::uint32_t half = t.count / 2;
        if (a != z) {
            const std::uint32_t bit = std::uint32_t(1) << (31 - __builtin_clz(a ^ z));
            const auto begin = codes_.begin() + t.first, end = begin + t.count;
            half = std::uint32_t(std::partition_point(begin, end, [&](std::uint32_t k) { return !(k & bit); }) - begin);
        }
        const std::uint32_t left = std::uint32_t(nodes_.size());
        nodes_.push_back({});
        nodes_.push_back({});
        nodes_[t.node].first = left;
        todo.push_back({left + 1, t.first + half, t.count - half});
        todo.push_back({left, t.first, half});
    }
    std::vector<std::uint32_t>().swap(codes_);
    // Boxes bottom-up: children come after their parent.
    auto grow = [](Box& b, const Box& c) {
        for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], c.lo[k]), b.hi[k] = std::max(b.hi[k], c.hi[k]);
    };
    for (std::size_t i = nodes_.size(); i-- > 0;) {
        Node& node = nodes_[i];
        Box b;
        if (node.count) {
            b = tet_box(corners(node.first));
            for (std::uint32_t t = node.first + 1; t < node.first + node.count; ++t) grow(b, tet_box(corners(t)));
        } else {
            b = nodes_[node.first].box();
            grow(b, nodes_[node.first + 1].box());
        }
        node.set_box(b);
    }
}

void TetLocator::Node::set_box(const Box& b) {
    for (int k = 0; k < 3; ++k) {
        lo[k] = float(b.lo[k]), hi[k] = float(b.hi[k]);
        if (double(lo[k]) > b.lo[k]) lo[k] = std::nextafter(lo[k], -std::numeric_limits<float>::infinity());
        if (double(hi[k]) < b.hi[k]) hi[k] = std::nextafter(hi[k], std::numeric_limits<float>::infinity());
    }
}

void TetLocator::link(io::Scratch& scratch) {
    if (next_.empty()) next_ = face_links(local_, points_.size(), scratch);
}

Located TetLocator::locate(const Point& p, std::uint32_t start) const {
    if (next_.empty() || start >= next_.size()) return locate(p);
    std::uint32_t t = start;
    for (int step = 0; step <= kWalkSteps; ++step) {
        std::array<double, 4> bary;
        if (!barycentric(corners(t), p, bary)) break;
        int worst = 0;
        for (int i = 1; i < 4; ++i)
            if (bary[i] < bary[worst]) worst = i;
        if (bary[worst] > kDeep) return {t, bary, 0};
        if (bary[worst] >= 0 || next_[t][worst] == UINT32_MAX) break;  // near a face, or leaving the region
        t = next_[t][worst];
    }
    return locate(p);
}

// Distance from P to tet T (0 inside), with P's barycentric coordinates in it.
double TetLocator::distance(std::uint32_t tet, const Point& p, std::array<double, 4>& bary) const {
    const auto x = corners(tet);
    if (!barycentric(x, p, bary)) {
        bary = {0.25, 0.25, 0.25, 0.25};  // a flat tet: its centroid's values, at its distance
        double d2 = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 4; ++i) d2 = std::min(d2, point_triangle_dist2(p, x[(i + 1) % 4], x[(i + 2) % 4], x[(i + 3) % 4]));
        return std::sqrt(d2);
    }
    if (*std::min_element(bary.begin(), bary.end()) >= 0) return 0;
    // The nearest point lies on a face whose opposite corner has a negative coordinate.
    double d2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i)
        if (bary[i] < 0) d2 = std::min(d2, point_triangle_dist2(p, x[(i + 1) % 4], x[(i + 2) % 4], x[(i + 3) % 4]));
    return std::sqrt(d2);
}

Located TetLocator::locate(const Point& p) const {
    Located best;
    if (nodes_.empty()) return best;
    // Tets whose box holds P: the one P lies deepest in (largest smallest coordinate).
    double deepest = -std::numeric_limits<double>::infinity();
    std::uint32_t stack[kMaxDepth + 1] = {0};
    int top = 1;
    while (top) {
        const Node& n = nodes_[stack[--top]];
        if (box_distance2(n.box(), p) > 0) continue;
        if (n.count == 0) {
            stack[top++] = n.first;
            stack[top++] = n.first + 1;
            continue;
        }
        for (std::uint32_t t = n.first; t < n.first + n.count; ++t) {
            std::array<double, 4> bary;
            if (!barycentric(corners(t), p, bary)) continue;
            const double depth = *std::min_element(bary.begin(), bary.end());
            if (depth > deepest) deepest = depth, best = {t, bary, 0};
        }
        if (deepest > kDeep) return best;  // well inside: no other tet of a valid mesh holds it
    }
    if (deepest >= -1e-12) return best;
    // Outside every tet: the nearest, nearer boxes first.
    best.distance = std::numeric_limits<double>::infinity();
    top = 1, stack[0] = 0;
    while (top) {
        const Node& n = nodes_[stack[--top]];
        if (box_distance2(n.box(), p) >= best.distance * best.distance) continue;
        if (n.count == 0) {
            const std::uint32_t left = n.first, right = n.first + 1;
            const double dl = box_distance2(nodes_[left].box(), p), dr = box_distance2(nodes_[right].box(), p);
            stack[top++] = dl < dr ? right : left;  // the nearer one on top
            stack[top++] = dl < dr ? left : right;
            continue;
        }
        for (std::uint32_t t = n.first; t < n.first + n.count; ++t) {
            if (box_distance2(tet_box(corners(t)), p) >= best.distance * best.distance) continue;
            std::array<double, 4> bary;
            const double d = distance(t, p, bary);
            if (d < best.distance || (d == best.distance && t < best.tet)) best = {t, bary, d};
        }
    }
    return best;
}

}  // namespace meshbrep::detail
