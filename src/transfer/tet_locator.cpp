// The old mesh's cells as tets per region, and the BVH that finds the tet holding a point (or the
// nearest one). The tets in Morton order, split at octree cells' halves, leaves of at most 4 tets;
// explicit stacks.
#include "transfer/tet_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meshbrep/spatial_order.hpp"
#include "util/huge_pages.hpp"
#include "util/point_triangle.hpp"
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

int cell_tets(const VolumeMesh& mesh, CellId c, std::array<std::array<MeshVertexId, 4>, 6>& out) {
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

std::map<Tag, RegionTets> tets_by_region(const VolumeMesh& mesh) {
    std::map<Tag, RegionTets> out;
    std::array<std::array<MeshVertexId, 4>, 6> split;
    for (CellId c : mesh.cell_ids()) {
        RegionTets& r = out[mesh.cell_tag[c]];
        for (int i = 0, n = cell_tets(mesh, c, split); i < n; ++i) {
            r.tets.push_back(split[i]);
            r.cell.push_back(c);
        }
    }
    return out;
}

std::map<Tag, FaceLinks> face_links(const VolumeMesh& mesh) {
    // Every tet of the mesh, as tets_by_region splits the cells, with its region and its index there.
    struct Tet {
        std::array<MeshVertexId, 4> v;
        Tag region;
        std::uint32_t index;
    };
    std::vector<Tet> all;
    io::reserve_whole_huge(all, mesh.num_cells());
    std::map<Tag, FaceLinks> out;
    std::array<std::array<MeshVertexId, 4>, 6> split;
    for (CellId c : mesh.cell_ids()) {
        FaceLinks& links = out[mesh.cell_tag[c]];
        for (int i = 0, n = cell_tets(mesh, c, split); i < n; ++i) {
            all.push_back({split[i], mesh.cell_tag[c], std::uint32_t(links.size())});
            links.push_back({UINT32_MAX, UINT32_MAX, UINT32_MAX, UINT32_MAX});
        }
    }
    // Each tet face under its smallest node (CSR by that node, a counting sort), then matched
    // among the faces there: two with the same other nodes, of one region.
    struct Face {
        std::uint32_t b, c, tet;
        int corner;  // the tet's corner opposite the face
    };
    const std::size_t nodes = mesh.points.size();
    std::vector<std::uint32_t> start(nodes + 2, 0);
    auto face_of = [&](const Tet& t, int i) {
        std::array<std::uint32_t, 3> f{t.v[(i + 1) % 4].value, t.v[(i + 2) % 4].value, t.v[(i + 3) % 4].value};
        if (f[0] > f[1]) std::swap(f[0], f[1]);
        if (f[1] > f[2]) std::swap(f[1], f[2]);
        if (f[0] > f[1]) std::swap(f[0], f[1]);
        return f;
    };
    for (const Tet& t : all)
        for (int i = 0; i < 4; ++i) ++start[face_of(t, i)[0] + 2];
    for (std::size_t i = 0; i < nodes; ++i) start[i + 2] += start[i + 1];
    std::vector<Face> faces;
    io::resize_whole_huge(faces, 4 * all.size());
    for (std::size_t t = 0; t < all.size(); ++t)
        for (int i = 0; i < 4; ++i) {
            const auto f = face_of(all[t], i);
            faces[start[f[0] + 1]++] = {f[1], f[2], std::uint32_t(t), i};
        }
    for (std::size_t a = 0; a < nodes; ++a) {
        const auto begin = faces.begin() + start[a], end = faces.begin() + start[a + 1];
        std::sort(begin, end, [](const Face& x, const Face& y) {
            return x.b != y.b ? x.b < y.b : x.c != y.c ? x.c < y.c : x.tet < y.tet;
        });
        for (auto i = begin; i != end;) {
            auto j = i + 1;
            while (j != end && j->b == i->b && j->c == i->c) ++j;
            if (j == i + 2 && i->tet != (i + 1)->tet && i->b != a && all[i->tet].region == all[(i + 1)->tet].region) {
                const Tet &x = all[i->tet], &y = all[(i + 1)->tet];
                FaceLinks& links = out[x.region];
                links[x.index][i->corner] = y.index;
                links[y.index][(i + 1)->corner] = x.index;
            }
            i = j;
        }
    }
    return out;
}

std::vector<std::uint64_t> morton_keys(const std::vector<Point>& points) {
    Box b{};
    if (!points.empty()) b = {points[0], points[0]};
    for (const Point& p : points)
        for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), b.hi[k] = std::max(b.hi[k], p[k]);
    std::vector<std::uint64_t> keys;
    io::resize_whole_huge(keys, points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::array<std::uint32_t, 3> q{};
        for (int k = 0; k < 3; ++k) {
            const double extent = b.hi[k] - b.lo[k];
            const double t = extent > 0 ? (points[i][k] - b.lo[k]) / extent : 0;
            q[k] = std::uint32_t(std::clamp(t, 0.0, 1.0) * 1023);
        }
        keys[i] = morton_code(q[0], q[1], q[2]);
    }
    return keys;
}

std::vector<std::uint32_t> key_order(const std::vector<std::uint64_t>& keys) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
    io::resize_whole_huge(keyed, keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) keyed[i] = {keys[i], std::uint32_t(i)};
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::uint32_t> out;
    io::resize_whole_huge(out, keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) out[i] = keyed[i].second;
    return out;
}

std::vector<std::uint32_t> spatial_order(const std::vector<Point>& points) { return key_order(morton_keys(points)); }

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

TetLocator::TetLocator(const VolumeMesh& mesh, RegionTets tets) : tets_(std::move(tets)) {
    const std::size_t n = tets_.tets.size();
    if (n == 0) return;
    std::vector<Point> centre;
    io::resize_whole_huge(centre, n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto x = tet_points(mesh, tets_.tets[i]);
        Point lo = x[0], hi = x[0];
        for (const Point& p : x)
            for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
        centre[i] = mul(add(lo, hi), 0.5);
    }
    // The tets in Morton order of their box centres (ties by index), with their corners and boxes
    // beside them: a query reads contiguous memory.
    std::vector<std::uint64_t> keys = morton_keys(centre);
    order_ = key_order(keys);
    RegionTets sorted;
    io::resize_whole_huge(sorted.tets, n), io::resize_whole_huge(sorted.cell, n);
    io::resize_whole_huge(tet_box_, n), io::resize_whole_huge(corners_, n);
    std::vector<std::uint64_t> sorted_keys;
    io::resize_whole_huge(sorted_keys, n);
    for (std::size_t i = 0; i < n; ++i) {
        sorted.tets[i] = tets_.tets[order_[i]];
        sorted.cell[i] = tets_.cell[order_[i]];
        corners_[i] = tet_points(mesh, sorted.tets[i]);
        Box& b = tet_box_[i];
        b = {corners_[i][0], corners_[i][0]};
        for (const Point& p : corners_[i])
            for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), b.hi[k] = std::max(b.hi[k], p[k]);
        sorted_keys[i] = keys[order_[i]];
    }
    tets_ = std::move(sorted);
    // A node splits its range where the highest bit its first and last codes differ in changes
    // (an octree cell's halves), or in the middle when they are equal; nodes in depth-first order.
    nodes_.reserve(2 * (n / kLeafSize + 1));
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
        const std::uint64_t a = sorted_keys[t.first], z = sorted_keys[t.first + t.count - 1];
        std::uint32_t half = t.count / 2;
        if (a != z) {
            const std::uint64_t bit = std::uint64_t(1) << (63 - __builtin_clzll(a ^ z));
            const auto begin = sorted_keys.begin() + t.first, end = begin + t.count;
            half = std::uint32_t(std::partition_point(begin, end, [&](std::uint64_t k) { return !(k & bit); }) - begin);
        }
        const std::uint32_t left = std::uint32_t(nodes_.size());
        nodes_.push_back({});
        nodes_.push_back({});
        nodes_[t.node].left = left;
        nodes_[t.node].right = left + 1;
        todo.push_back({left + 1, t.first + half, t.count - half});
        todo.push_back({left, t.first, half});
    }
    // Boxes bottom-up: children come after their parent.
    auto grow = [](Box& b, const Box& c) {
        for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], c.lo[k]), b.hi[k] = std::max(b.hi[k], c.hi[k]);
    };
    for (std::size_t i = nodes_.size(); i-- > 0;) {
        Node& node = nodes_[i];
        if (node.count) {
            node.box = tet_box_[node.first];
            for (std::uint32_t t = node.first + 1; t < node.first + node.count; ++t) grow(node.box, tet_box_[t]);
        } else {
            node.box = nodes_[node.left].box;
            grow(node.box, nodes_[node.right].box);
        }
    }
}

void TetLocator::link(const FaceLinks& links) {
    const std::size_t n = order_.size();
    if (links.size() != n) return;  // not this region's: no walks
    std::vector<std::uint32_t> position;
    io::resize_whole_huge(position, n);
    for (std::size_t i = 0; i < n; ++i) position[order_[i]] = std::uint32_t(i);
    io::resize_whole_huge(next_, n);
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 4; ++k) {
            const std::uint32_t t = links[order_[i]][k];
            next_[i][k] = t == UINT32_MAX ? UINT32_MAX : position[t];
        }
}

Located TetLocator::locate(const Point& p, std::uint32_t start) const {
    if (next_.empty() || start >= next_.size()) return locate(p);
    std::uint32_t t = start;
    for (int step = 0; step <= kWalkSteps; ++step) {
        std::array<double, 4> bary;
        if (!barycentric(corners_[t], p, bary)) break;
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
    const auto& x = corners_[tet];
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
        if (box_distance2(n.box, p) > 0) continue;
        if (n.count == 0) {
            stack[top++] = n.left;
            stack[top++] = n.right;
            continue;
        }
        for (std::uint32_t t = n.first; t < n.first + n.count; ++t) {
            std::array<double, 4> bary;
            if (box_distance2(tet_box_[t], p) > 0 || !barycentric(corners_[t], p, bary)) continue;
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
        if (box_distance2(n.box, p) >= best.distance * best.distance) continue;
        if (n.count == 0) {
            const double dl = box_distance2(nodes_[n.left].box, p), dr = box_distance2(nodes_[n.right].box, p);
            stack[top++] = dl < dr ? n.right : n.left;  // the nearer one on top
            stack[top++] = dl < dr ? n.left : n.right;
            continue;
        }
        for (std::uint32_t t = n.first; t < n.first + n.count; ++t) {
            if (box_distance2(tet_box_[t], p) >= best.distance * best.distance) continue;
            std::array<double, 4> bary;
            const double d = distance(t, p, bary);
            if (d < best.distance || (d == best.distance && t < best.tet)) best = {t, bary, d};
        }
    }
    return best;
}

}  // namespace meshbrep::detail
