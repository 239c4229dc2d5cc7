// The old mesh's cells as tets per region, and the BVH that finds the tet holding a point (or the
// nearest one). Median splits on the longest axis, leaves of at most 4 tets; explicit stacks.
#include "transfer/tet_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meshbrep/spatial_order.hpp"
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
    all.reserve(mesh.num_cells());
    std::map<Tag, FaceLinks> out;
    std::array<std::array<MeshVertexId, 4>, 6> split;
    for (CellId c : mesh.cell_ids()) {
        FaceLinks& links = out[mesh.cell_tag[c]];
        for (int i = 0, n = cell_tets(mesh, c, split); i < n; ++i) {
            all.push_back({split[i], mesh.cell_tag[c], std::uint32_t(links.size())});
            links.push_back({UINT32_MAX, UINT32_MAX, UINT32_MAX, UINT32_MAX});
        }
    }
    // The tets around each node (CSR). Each face is matched at its smallest node, among the faces
    // of the tets there that have it as their smallest: two with the same other nodes, one region.
    const std::size_t nodes = mesh.points.size();
    std::vector<std::uint32_t> start(nodes + 1, 0), around(4 * all.size());
    for (const Tet& t : all)
        for (MeshVertexId v : t.v) ++start[v.value + 1];
    for (std::size_t i = 0; i < nodes; ++i) start[i + 1] += start[i];
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t t = 0; t < all.size(); ++t)
            for (MeshVertexId v : all[t].v) around[fill[v.value]++] = std::uint32_t(t);
    }
    struct Face {
        std::uint32_t b, c, tet;
        int corner;  // the tet's corner opposite the face
    };
    std::vector<Face> faces;
    for (std::uint32_t a = 0; a < nodes; ++a) {
        faces.clear();
        for (std::uint32_t k = start[a]; k < start[a + 1]; ++k) {
            const Tet& t = all[around[k]];
            for (int i = 0; i < 4; ++i) {
                std::array<std::uint32_t, 3> f{t.v[(i + 1) % 4].value, t.v[(i + 2) % 4].value, t.v[(i + 3) % 4].value};
                std::sort(f.begin(), f.end());
                if (f[0] == a && f[1] != a) faces.push_back({f[1], f[2], around[k], i});
            }
        }
        std::sort(faces.begin(), faces.end(), [](const Face& x, const Face& y) {
            return x.b != y.b ? x.b < y.b : x.c != y.c ? x.c < y.c : x.tet < y.tet;
        });
        for (std::size_t i = 0; i < faces.size();) {
            std::size_t j = i + 1;
            while (j < faces.size() && faces[j].b == faces[i].b && faces[j].c == faces[i].c) ++j;
            const Tet &x = all[faces[i].tet], &y = all[faces[i + 1 < j ? i + 1 : i].tet];
            if (j == i + 2 && faces[i].tet != faces[i + 1].tet && x.region == y.region) {
                FaceLinks& links = out[x.region];
                links[x.index][faces[i].corner] = y.index;
                links[y.index][faces[i + 1].corner] = x.index;
            }
            i = j;
        }
    }
    return out;
}

std::vector<std::uint32_t> spatial_order(const std::vector<Point>& points) {
    Box b{};
    if (!points.empty()) b = {points[0], points[0]};
    for (const Point& p : points)
        for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), b.hi[k] = std::max(b.hi[k], p[k]);
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::array<std::uint32_t, 3> q{};
        for (int k = 0; k < 3; ++k) {
            const double extent = b.hi[k] - b.lo[k];
            const double t = extent > 0 ? (points[i][k] - b.lo[k]) / extent : 0;
            q[k] = std::uint32_t(std::clamp(t, 0.0, 1.0) * 1023);
        }
        keyed[i] = {morton_code(q[0], q[1], q[2]), std::uint32_t(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::uint32_t> out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = keyed[i].second;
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

TetLocator::TetLocator(const VolumeMesh& mesh, RegionTets tets) : tets_(std::move(tets)) {
    const std::size_t n = tets_.tets.size();
    tet_box_.resize(n);
    std::vector<Point> centre(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto x = tet_points(mesh, tets_.tets[i]);
        Box b{x[0], x[0]};
        for (const Point& p : x)
            for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), b.hi[k] = std::max(b.hi[k], p[k]);
        tet_box_[i] = b;
        centre[i] = mul(add(b.lo, b.hi), 0.5);
    }
    std::vector<std::uint32_t> order(n);  // the tets' leaf order, built with the tree
    for (std::size_t i = 0; i < n; ++i) order[i] = std::uint32_t(i);
    if (n == 0) return;
    nodes_.reserve(2 * (n / kLeafSize + 1));
    nodes_.push_back({});
    struct Todo {
        std::uint32_t node, first, count;
    };
    std::vector<Todo> todo{{0, 0, std::uint32_t(n)}};
    while (!todo.empty()) {
        const Todo t = todo.back();
        todo.pop_back();
        Box b = tet_box_[order[t.first]];
        for (std::uint32_t i = t.first; i < t.first + t.count; ++i)
            for (int k = 0; k < 3; ++k)
                b.lo[k] = std::min(b.lo[k], tet_box_[order[i]].lo[k]), b.hi[k] = std::max(b.hi[k], tet_box_[order[i]].hi[k]);
        nodes_[t.node].box = b;
        if (t.count <= kLeafSize) {
            nodes_[t.node].first = t.first;
            nodes_[t.node].count = t.count;
            continue;
        }
        int axis = 0;
        for (int k = 1; k < 3; ++k)
            if (b.hi[k] - b.lo[k] > b.hi[axis] - b.lo[axis]) axis = k;
        const std::uint32_t half = t.count / 2;
        std::nth_element(order.begin() + t.first, order.begin() + t.first + half, order.begin() + t.first + t.count,
                         [&](std::uint32_t a, std::uint32_t c) { return centre[a][axis] < centre[c][axis]; });
        const std::uint32_t left = std::uint32_t(nodes_.size());
        nodes_.push_back({});
        nodes_.push_back({});
        nodes_[t.node].left = left;
        nodes_[t.node].right = left + 1;
        todo.push_back({left, t.first, half});
        todo.push_back({left + 1, t.first + half, t.count - half});
    }
    // The tets in leaf order with their corners beside them: a query reads contiguous memory.
    RegionTets sorted;
    std::vector<Box> boxes(n);
    corners_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        sorted.tets.push_back(tets_.tets[order[i]]);
        sorted.cell.push_back(tets_.cell[order[i]]);
        boxes[i] = tet_box_[order[i]];
        corners_[i] = tet_points(mesh, sorted.tets[i]);
    }
    tets_ = std::move(sorted);
    tet_box_ = std::move(boxes);
    order_ = std::move(order);
}

void TetLocator::link(const FaceLinks& links) {
    const std::size_t n = order_.size();
    if (links.size() != n) return;  // not this region's: no walks
    std::vector<std::uint32_t> position(n);
    for (std::size_t i = 0; i < n; ++i) position[order_[i]] = std::uint32_t(i);
    next_.resize(n);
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
