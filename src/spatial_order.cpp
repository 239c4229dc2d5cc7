// Morton order of a polygon soup (spatial_order.hpp): codes of the centroids, an LSD radix sort of
// (code, index); reorder_polygons gathers the polygons and points in that order. O(n); every pass
// reads or writes in order except the gathers' one side.
#include "meshbrep/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "io/huge_pages.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/surface_from_soup.hpp"

namespace meshbrep {

namespace {

constexpr std::uint32_t kGrid = (1u << 21) - 1;  // largest grid coordinate per axis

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

struct Keyed {
    std::uint64_t code;
    std::uint32_t index;
};

// KEYS sorted by code, stably (the input is in index order, so that is (code, index)): an LSD
// radix sort on BITS-bit digits of the codes (< 2^63), each counted in its own pass (one table of
// counts for all digits was a quarter slower at 3.3M keys: 1 MB of counters against 256 KB), a digit
// that every key shares skipped. TMP is scratch of the same size.
template <int Bits>
void radix_sort(std::vector<Keyed>& keys, std::vector<Keyed>& tmp) {
    constexpr int kDigits = (63 + Bits - 1) / Bits;
    constexpr std::size_t kBuckets = std::size_t{1} << Bits;
    const std::size_t n = keys.size();
    std::vector<std::uint32_t> count(kBuckets);
    for (int d = 0; d < kDigits; ++d) {
        std::uint32_t* c = count.data();
        std::fill(c, c + kBuckets, 0u);
        for (const Keyed& k : keys) ++c[(k.code >> (d * Bits)) & (kBuckets - 1)];
        if (std::find(c, c + kBuckets, static_cast<std::uint32_t>(n)) != c + kBuckets) continue;  // no move
        std::uint32_t sum = 0;
        for (std::size_t b = 0; b < kBuckets; ++b) {
            const std::uint32_t x = c[b];
            c[b] = sum;
            sum += x;
        }
        for (const Keyed& k : keys) tmp[c[(k.code >> (d * Bits)) & (kBuckets - 1)]++] = k;
        keys.swap(tmp);
    }
}

// 16-bit digits (4 passes) when the counts (256 KB) are small beside the keys, 8-bit ones (8
// passes over a few cache-resident keys) below: a comparison sort cost twice as much at 10k keys.
void sort_keys(std::vector<Keyed>& keys, std::vector<Keyed>& tmp) {
    if (keys.size() < (1u << 16)) radix_sort<8>(keys, tmp);
    else radix_sort<16>(keys, tmp);
}

}  // namespace

const char* order_name(TriangleOrder order) { return order == TriangleOrder::morton ? "morton" : "input"; }

TriangleOrder triangle_order(std::string_view name) {
    if (name == "input") return TriangleOrder::input;
    if (name == "morton") return TriangleOrder::morton;
    throw InvalidInput("order must be 'input' or 'morton', got '" + std::string(name) + "'");
}

std::uint64_t morton_code(std::uint32_t qx, std::uint32_t qy, std::uint32_t qz) {
    return spread3(qx) | spread3(qy) << 1 | spread3(qz) << 2;
}

std::vector<PolygonId> morton_polygon_order(const PolygonSoup& soup) {
    validate_soup(soup);
    const std::size_t n = soup.polygons.size();
    const auto& offsets = soup.polygons.offsets();
    const auto& items = soup.polygons.items();
    const auto& pts = soup.points.raw();
    // Centroids, kept as the keys' doubles for a second pass (the grid needs their box first).
    std::vector<Point> centroid;
    io::reserve_huge(centroid, n);
    centroid.resize(n);
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t p = 0; p < n; ++p) {
        const std::uint32_t b = offsets[p], e = offsets[p + 1];
        Point c{0, 0, 0};
        for (std::uint32_t i = b; i < e; ++i)
            for (int a = 0; a < 3; ++a) c[a] += pts[items[i].value][a];
        if (e > b)
            for (int a = 0; a < 3; ++a) c[a] /= static_cast<double>(e - b);
        centroid[p] = c;
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
    }
    double side = 0;
    for (int a = 0; a < 3; ++a) side = std::max(side, hi[a] - lo[a]);
    const double scale = side > 0 && std::isfinite(side) ? kGrid / side : 0.0;
    std::vector<Keyed> keys, tmp;
    io::reserve_huge(keys, n);
    keys.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
        std::uint32_t q[3];
        for (int a = 0; a < 3; ++a) {
            const double x = (centroid[p][a] - lo[a]) * scale;
            q[a] = x >= 0 ? static_cast<std::uint32_t>(std::min(x, double(kGrid))) : 0;  // NaN: 0
        }
        keys[p] = {morton_code(q[0], q[1], q[2]), static_cast<std::uint32_t>(p)};
    }
    std::vector<Point>().swap(centroid);
    io::reserve_huge(tmp, n);
    tmp.resize(n);
    sort_keys(keys, tmp);
    std::vector<PolygonId> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = PolygonId(keys[i].index);
    return order;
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
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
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
