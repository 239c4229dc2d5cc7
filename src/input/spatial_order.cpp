// Morton order of a polygon soup (spatial_order.hpp): codes of the centroids, an LSD radix sort of
// (code, index); reorder_polygons gathers the polygons and points in that order. O(n); every pass
// reads or writes in order except the gathers' one side.
#include "meshbrep/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "util/huge_pages.hpp"
#include "util/radix_order.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/surface_from_soup.hpp"

namespace meshbrep {

namespace {

// The 21 low bits of V spread to every third bit (bit i -> bit 3i).
std::uint64_t spread3(std::uint32_t v) {
    std::uint64_t x = v & 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
}

}  // namespace

const char* order_name(TriangleOrder order) {
    switch (order) {
        case TriangleOrder::input: return "input";
        case TriangleOrder::morton: return "morton";
        case TriangleOrder::automatic: break;
    }
    return "auto";
}

TriangleOrder triangle_order(std::string_view name) {
    if (name == "input") return TriangleOrder::input;
    if (name == "morton") return TriangleOrder::morton;
    if (name == "auto") return TriangleOrder::automatic;
    throw InvalidInput("order must be 'auto', 'input' or 'morton', got '" + std::string(name) + "'");
}

std::uint64_t morton_code(std::uint32_t qx, std::uint32_t qy, std::uint32_t qz) {
    return spread3(qx) | spread3(qy) << 1 | spread3(qz) << 2;
}

int morton_grid_bits(std::size_t polygons) {
    int log2 = 0;
    while (log2 < 63 && (std::size_t{1} << log2) < polygons) ++log2;
    return std::clamp((log2 + 1) / 2 + 1, 2, 10);
}

std::vector<PolygonId> morton_polygon_order(const PolygonSoup& soup) {
    validate_soup(soup);
    const std::size_t n = soup.polygons.size();
    const auto& offsets = soup.polygons.offsets();
    const auto& items = soup.polygons.items();
    const auto& pts = soup.points.raw();
    // The centroid of polygon P, computed twice (for the box, then for the code) instead of
    // stored: a stored copy would be 24 bytes per polygon of fresh memory, dearer than the reads.
    auto centroid = [&](std::size_t p) {
        const std::uint32_t b = offsets[p], e = offsets[p + 1];
        Point c{0, 0, 0};
        for (std::uint32_t i = b; i < e; ++i)
            for (int a = 0; a < 3; ++a) c[a] += pts[items[i].value][a];
        if (e > b)
            for (int a = 0; a < 3; ++a) c[a] /= static_cast<double>(e - b);
        return c;
    };
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t p = 0; p < n; ++p) {
        const Point c = centroid(p);
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
    }
    const int bits = morton_grid_bits(n);
    const std::uint32_t grid = (1u << bits) - 1;
    double side = 0;
    for (int a = 0; a < 3; ++a) side = std::max(side, hi[a] - lo[a]);
    const double scale = side > 0 && std::isfinite(side) ? grid / side : 0.0;
    const int digits = (3 * bits + detail::kRadixDigitBits - 1) / detail::kRadixDigitBits;
    std::vector<std::uint32_t> count(std::size_t(digits) * detail::kRadixBuckets, 0);
    // code << 32 | index: 8 bytes a key (the code has at most 30 bits), filled before it is read.
    // On the heap, not mapped afresh: the later stages' tables reuse its pages (mapped keys would
    // return them to the kernel when freed, and the shells and regions stage would fault in fresh
    // pages instead).
    const auto keys = io::uninitialized_huge<std::uint64_t>(n);
    for (std::size_t p = 0; p < n; ++p) {
        const Point c = centroid(p);
        std::uint32_t q[3];
        for (int a = 0; a < 3; ++a) {
            const double x = (c[a] - lo[a]) * scale;
            q[a] = x >= 0 ? static_cast<std::uint32_t>(std::min(x, double(grid))) : 0;  // NaN: 0
        }
        const std::uint64_t code = morton_code(q[0], q[1], q[2]);
        keys[p] = code << 32 | p;
        detail::count_digits(code, digits, count.data());
    }
    const auto tmp = io::uninitialized_huge<std::uint64_t>(digits > 1 ? n : 0);
    return detail::radix_order<PolygonId>(keys.get(), tmp.get(), n, digits, count);
}

bool has_stl_layout(const PolygonSoup& soup) {
    const std::size_t n = soup.polygons.size();
    const auto& off = soup.polygons.offsets();
    const auto& items = soup.polygons.items();
    bool stl = items.size() == 3 * n && soup.points.size() == 3 * n;
    for (std::size_t i = 0; stl && i <= n; ++i) stl = off[i] == 3 * i;
    for (std::size_t i = 0; stl && i < items.size(); ++i) stl = items[i].value == i;
    return stl;
}

void check_polygon_order(const std::vector<PolygonId>& order, std::size_t polygons) {
    if (order.size() != polygons)
        throw InvalidInput("polygon order of " + std::to_string(order.size()) + " for " + std::to_string(polygons) + " polygons");
    std::vector<std::uint8_t> seen(polygons, 0);
    for (std::size_t i = 0; i < polygons; ++i) {
        const std::uint32_t p = order[i].value;
        if (p >= polygons || seen[p]++)
            throw InvalidInput("polygon order: position " + std::to_string(i) + " names polygon " + std::to_string(p) +
                               (p >= polygons ? " of " + std::to_string(polygons) : ", named before"));
    }
}

PolygonSoup reorder_polygons(const PolygonSoup& soup, const std::vector<PolygonId>& order,
                             IdVector<MeshVertexId, Point>* free) {
    validate_soup(soup);
    check_polygon_order(order, soup.polygons.size());
    const std::size_t n = order.size(), np = soup.points.size();
    const auto& in_off = soup.polygons.offsets();
    const auto& in_items = soup.polygons.items();
    const auto& in_pts = soup.points.raw();
    PolygonSoup out;
    out.tag_names = soup.tag_names;
    auto& off = out.polygons.offsets();
    auto& items = out.polygons.items();
    auto& pts = out.points.raw();
    io::reserve_huge(off, n + 1);
    io::reserve_huge(items, in_items.size());
    io::reserve_huge(pts, np);
    // One pass in the new order copies each point at its first use, so every write is in order
    // (an STL's points too; surface_from_soup in an order welds those through it instead). The
    // reads are random: the rows, their corners and the points are prefetched 48, 32 and 16
    // polygons ahead, so that many misses are in flight.
    std::vector<std::uint32_t> renum = io::big_vector(np, kNone);
    for (std::size_t k = 0; k < n; ++k) {
        if (k + 48 < n) __builtin_prefetch(in_off.data() + order[k + 48].value);
        if (k + 32 < n) __builtin_prefetch(in_items.data() + in_off[order[k + 32].value]);
        if (k + 16 < n) {
            const std::uint32_t b = in_off[order[k + 16].value];
            if (b < in_items.size()) {
                __builtin_prefetch(in_pts.data() + in_items[b].value);
                __builtin_prefetch(renum.data() + in_items[b].value);
            }
        }
        const PolygonId p = order[k];
        for (std::uint32_t i = in_off[p.value], e = in_off[p.value + 1]; i < e; ++i) {
            const std::uint32_t c = in_items[i].value;
            if (renum[c] == kNone) renum[c] = static_cast<std::uint32_t>(pts.size()), pts.push_back(in_pts[c]);
            items.push_back(MeshVertexId(renum[c]));
        }
        off.push_back(static_cast<std::uint32_t>(items.size()));
    }
    for (std::size_t i = 0; i < np; ++i)
        if (renum[i] == kNone) pts.push_back(in_pts[i]);
    if (free) *free = {};
    if (!soup.polygon_tag.empty()) {
        out.polygon_tag.reserve(n);
        for (PolygonId p : order) out.polygon_tag.push_back(soup.polygon_tag[p]);
    }
    return out;
}

}  // namespace meshbrep
