// Polygon model -> raw triangulation (paper §2): weld coincident corners (flat open-addressing hash of
// exact coordinate bits, or a tolerance grid), triangulate polygons (exact-predicate diagonal test
// for quads, CGAL constrained Delaunay in the Newell plane for n-gons), drop degenerate and
// duplicate triangles, remove unused points. O(n) expected, deterministic: output follows input,
// or a given polygon order (Morton order: an STL's points are welded through it, not copied).
#include "meshbrep/surface_from_soup.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "util/huge_pages.hpp"
#include "util/parallel.hpp"
#include "util/small_sort.hpp"
#include "util/tagged_hash_table.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/spatial_order.hpp"

namespace meshbrep {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

inline std::uint64_t mix(std::uint64_t h) {  // splitmix64 finaliser
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebULL;
    h ^= h >> 31;
    return h;
}

inline std::uint64_t bits_of(double x) { return std::bit_cast<std::uint64_t>(x + 0.0); }  // -0.0 -> +0.0

inline std::uint64_t hash_point(const Point& p) {
    return mix(bits_of(p[0]) * 0x9e3779b97f4a7c15ULL ^ mix(bits_of(p[1]) + 0x632be59bd9b4e019ULL) ^
               mix(bits_of(p[2]) ^ 0x2545f4914f6cdd1dULL) * 31);
}

inline bool same_point(const Point& a, const Point& b) {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];  // == treats -0.0 and 0.0 alike
}

using io::big_vector;  // a vector of N copies on huge pages where they help

constexpr std::size_t kWeldChunk = 1 << 16;  // points per thread at least (same chunks in every pass)

// The points of a soup with STL's layout (polygon p is points 3p, 3p + 1, 3p + 2) as the weld
// visits them in Morton order: the corners of polygon order[0], then of order[1], ... Reading
// them through the order costs less than copying them into that order (fresh memory).
struct PointsInOrder {
    const std::vector<Point>& pts;
    const std::vector<PolygonId>& order;
    std::size_t size() const { return pts.size(); }
    const Point& operator[](std::size_t i) const { return pts[3 * std::size_t{order[i / 3].value} + i % 3]; }
};

// Points BEGIN .. END of another sequence of points (a chunk of the parallel weld).
template <class Points>
struct PointRange {
    const Points& pts;
    std::size_t begin, end;
    std::size_t size() const { return end - begin; }
    const Point& operator[](std::size_t i) const { return pts[begin + i]; }
};

inline auto rep_hash(const std::vector<Point>& rep) {
    return [&rep](std::uint32_t w) { return hash_point(rep[w]); };
}
template <class Rep>
using WeldTable = detail::TaggedHashTable<decltype(rep_hash(std::declval<const Rep&>()))>;

// Exact weld of PTS into TABLE (over REP): map[i] = dense index (first-occurrence order, after
// REP's points) of the first point equal to point i; rep[w] = the coordinates of welded point w
// (kept compact: cache-friendly comparisons).
template <class Points, class Table>
void weld_exact_into(const Points& pts, Table& table, std::uint32_t* map, std::vector<Point>& rep) {
    constexpr std::size_t kAhead = 16;
    std::uint64_t ahead[kAhead];
    for (std::size_t i = 0; i < kAhead && i < pts.size(); ++i) ahead[i] = hash_point(pts[i]);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        // The lookups miss the cache (the table is larger than it): the slot of the point
        // kAhead places on is prefetched, so that several misses are in flight at once.
        const std::uint64_t h = ahead[i % kAhead];
        if (i + 2 * kAhead < pts.size()) __builtin_prefetch(&pts[i + 2 * kAhead]);  // in Morton order a random read
        if (i + kAhead < pts.size()) {
            const std::uint64_t later = hash_point(pts[i + kAhead]);
            ahead[i % kAhead] = later;
            table.prefetch(later);
        }
        const auto next = static_cast<std::uint32_t>(rep.size());
        map[i] = table.find_or_insert(h, next, [&](std::uint32_t w) { return same_point(rep[w], pts[i]); });
        if (map[i] == next) rep.push_back(pts[i]);
    }
}

template <class Points>
std::uint32_t weld_exact(const Points& pts, std::vector<std::uint32_t>& map, std::vector<Point>& rep) {
    WeldTable<std::vector<Point>> table(std::max<std::size_t>(pts.size() / 6, 1024), rep_hash(rep));
    io::reserve_huge(map, pts.size());
    io::reserve_huge(rep, pts.size());
    map.resize(pts.size());
    weld_exact_into(pts, table, map.data(), rep);
    return static_cast<std::uint32_t>(rep.size());
}

// The exact weld on THREADS threads, with weld_exact's result: chunk c of the points (in the
// visit's order) is welded on its own, into its own table; then, in chunk order, each later
// chunk's distinct points are looked up in (and, when new, added to) the first chunk's table,
// which gives them their ids in first-occurrence order; then each chunk renumbers its own map.
// The serial merge looks up a chunk's distinct points only (a sixth of its points on a closed
// triangulation). Every thread writes its own range of MAP. (Splitting the points by hash
// instead would have every thread scan all of them, which on two threads is slower than one.)
template <class Points>
std::uint32_t weld_exact_parallel(const Points& pts, unsigned threads, std::vector<std::uint32_t>& map,
                                  std::vector<Point>& rep) {
    const std::size_t n = pts.size();
    io::reserve_huge(map, n);
    map.resize(n);
    io::reserve_huge(rep, n);
    WeldTable<std::vector<Point>> table(std::max<std::size_t>(n / 6, 1024), rep_hash(rep));
    std::vector<std::vector<Point>> chunk_rep(threads);  // chunk 0 welds into REP itself
    const unsigned chunks = detail::for_chunks(threads, n, kWeldChunk, [&](unsigned c, std::size_t b, std::size_t e) {
        const PointRange<Points> range{pts, b, e};
        if (c == 0) return weld_exact_into(range, table, map.data(), rep);
        std::vector<Point>& own = chunk_rep[c];
        WeldTable<std::vector<Point>> own_table(std::max<std::size_t>((e - b) / 6, 1024), rep_hash(own));
        weld_exact_into(range, own_table, map.data() + b, own);
    });
    std::vector<std::vector<std::uint32_t>> renumber(chunks);
    for (unsigned c = 1; c < chunks; ++c) {
        const std::vector<Point>& own = chunk_rep[c];
        renumber[c].resize(own.size());
        constexpr std::size_t kAhead = 16;  // as in weld_exact_into: several lookups in flight
        std::uint64_t ahead[kAhead];
        for (std::size_t w = 0; w < kAhead && w < own.size(); ++w) ahead[w] = hash_point(own[w]);
        for (std::size_t w = 0; w < own.size(); ++w) {
            const std::uint64_t h = ahead[w % kAhead];
            if (w + kAhead < own.size()) {
                ahead[w % kAhead] = hash_point(own[w + kAhead]);
                table.prefetch(ahead[w % kAhead]);
            }
            const auto next = static_cast<std::uint32_t>(rep.size());
            const std::uint32_t id = table.find_or_insert(h, next, [&](std::uint32_t v) { return same_point(rep[v], own[w]); });
            if (id == next) rep.push_back(own[w]);
            renumber[c][w] = id;
        }
        std::vector<Point>().swap(chunk_rep[c]);
    }
    detail::for_chunks(threads, n, kWeldChunk, [&](unsigned c, std::size_t b, std::size_t e) {
        if (c == 0) return;
        for (std::size_t i = b; i < e; ++i) map[i] = renumber[c][map[i]];
    });
    return static_cast<std::uint32_t>(rep.size());
}

// Tolerance weld: a point joins the earliest representative within eps (Euclidean), looked up in
// its grid cell (size eps) and the 26 neighbours; otherwise it becomes a representative.
template <class Points>
std::uint32_t weld_tolerance(const Points& pts, const Point& lo, double eps,
                             std::vector<std::uint32_t>& map, std::vector<Point>& rep) {
    struct Cell {
        std::int64_t k[3];
        std::uint32_t head;  // first representative in the cell (chain through next), kNone = empty
    };
    auto cell_of = [&](const Point& p, int a) { return static_cast<std::int64_t>(std::floor((p[a] - lo[a]) / eps)); };
    auto hash_cell = [](const std::int64_t* k) {
        return mix(static_cast<std::uint64_t>(k[0]) * 0x9e3779b97f4a7c15ULL ^
                   mix(static_cast<std::uint64_t>(k[1]) + 0x632be59bd9b4e019ULL) ^
                   static_cast<std::uint64_t>(k[2]) * 0x2545f4914f6cdd1dULL);
    };
    std::size_t cap = detail::hash_capacity_for(pts.size());
    std::vector<Cell> table = big_vector(cap, Cell{{0, 0, 0}, kNone});
    std::vector<std::uint32_t> next;
    auto find_cell = [&](const std::int64_t* k) -> Cell& {
        std::size_t s = hash_cell(k) & (cap - 1);
        while (table[s].head != kNone && !(table[s].k[0] == k[0] && table[s].k[1] == k[1] && table[s].k[2] == k[2]))
            s = (s + 1) & (cap - 1);
        return table[s];
    };
    const double eps2 = eps * eps;
    map.resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Point& p = pts[i];
        std::int64_t c[3] = {cell_of(p, 0), cell_of(p, 1), cell_of(p, 2)};
        std::uint32_t best = kNone;
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    std::int64_t k[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
                    const Cell& cell = find_cell(k);
                    for (std::uint32_t r = cell.head; r != kNone; r = next[r]) {
                        if (r >= best) continue;
                        const Point& q = rep[r];
                        double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                    (p[2] - q[2]) * (p[2] - q[2]);
                        if (d2 <= eps2) best = r;
                    }
                }
        if (best != kNone) {
            map[i] = best;
            continue;
        }
        auto r = static_cast<std::uint32_t>(rep.size());
        rep.push_back(p);
        Cell& cell = find_cell(c);
        if (cell.head == kNone) std::copy(c, c + 3, cell.k);
        next.push_back(cell.head);  // chains are newest first; best = smallest id is kept anyway
        cell.head = r;
        map[i] = r;
    }
    return static_cast<std::uint32_t>(rep.size());
}

// Triangulates one polygon (welded corner ids, consecutive repeats removed, >= 4 corners) in the
// plane that drops the dominant axis of its Newell normal (an exact projection of the doubles).
class PolygonTriangulator {
public:
    explicit PolygonTriangulator(const std::vector<Point>& points) : points_(points) {}

    // Appends triangles; returns false when the polygon is not simple in projection (then nothing
    // is appended and the caller falls back to a fan).
    bool triangulate(const std::vector<std::uint32_t>& poly, std::vector<std::array<std::uint32_t, 3>>& out) {
        const std::size_t n = poly.size();
        double nrm[3] = {0, 0, 0};
        for (std::size_t i = 0; i < n; ++i) {
            const Point& a = points_[poly[i]];
            const Point& b = points_[poly[(i + 1) % n]];
            nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
            nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
            nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
        }
        int axis = 0;
        for (int a = 1; a < 3; ++a)
            if (std::abs(nrm[a]) > std::abs(nrm[axis])) axis = a;
        if (!(std::abs(nrm[axis]) > 0)) return false;  // no plane: collinear or zero area
        // (u, v) right-handed around the dominant axis; flipped when the normal points down it.
        u_ = (axis + 1) % 3;
        v_ = (axis + 2) % 3;
        if (nrm[axis] < 0) std::swap(u_, v_);
        if (n == 4) return quad(poly, out);
        return cdt(poly, out);
    }

private:
    K::Point_2 p2(std::uint32_t v) const { return {points_[v][u_], points_[v][v_]}; }
    bool ccw(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
        return CGAL::orientation(p2(a), p2(b), p2(c)) == CGAL::LEFT_TURN;
    }

    bool quad(const std::vector<std::uint32_t>& q, std::vector<std::array<std::uint32_t, 3>>& out) {
        if (ccw(q[0], q[1], q[2]) && ccw(q[0], q[2], q[3])) {
            out.push_back({q[0], q[1], q[2]});
            out.push_back({q[0], q[2], q[3]});
            return true;
        }
        if (ccw(q[1], q[2], q[3]) && ccw(q[1], q[3], q[0])) {
            out.push_back({q[1], q[2], q[3]});
            out.push_back({q[1], q[3], q[0]});
            return true;
        }
        return cdt(q, out);
    }

    using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
    using Fbi = CGAL::Triangulation_face_base_with_info_2<int, K>;
    using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
    using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
    using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;

    bool cdt(const std::vector<std::uint32_t>& poly, std::vector<std::array<std::uint32_t, 3>>& out) {
        try {
            Cdt t;
            std::vector<Cdt::Vertex_handle> vh;
            vh.reserve(poly.size());
            for (std::uint32_t v : poly) {
                std::size_t before = t.number_of_vertices();
                auto h = t.insert(p2(v));
                if (t.number_of_vertices() == before) return false;  // two corners project to one point
                h->info() = v;
                vh.push_back(h);
            }
            for (std::size_t i = 0; i < vh.size(); ++i) t.insert_constraint(vh[i], vh[(i + 1) % vh.size()]);
            if (t.number_of_vertices() != poly.size()) return false;
            // Nesting level by an explicit-stack flood from the infinite face; inside = odd level.
            for (auto f = t.all_faces_begin(); f != t.all_faces_end(); ++f) f->info() = -1;
            std::vector<Cdt::Face_handle> stack, next_ring{t.infinite_face()};
            int level = 0;
            while (!next_ring.empty()) {
                stack.swap(next_ring);
                next_ring.clear();
                while (!stack.empty()) {
                    auto f = stack.back();
                    stack.pop_back();
                    if (f->info() != -1) continue;
                    f->info() = level;
                    for (int e = 0; e < 3; ++e) {
                        auto g = f->neighbor(e);
                        if (g->info() != -1) continue;
                        (t.is_constrained({f, e}) ? next_ring : stack).push_back(g);
                    }
                }
                ++level;
            }
            std::size_t first = out.size();
            for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
                if (f->info() % 2 == 1)
                    out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
            if (out.size() - first != poly.size() - 2) {  // not a simple polygon
                out.resize(first);
                return false;
            }
            return true;
        } catch (const std::exception&) {  // intersecting constraints: self-intersecting polygon
            return false;
        }
    }

    const std::vector<Point>& points_;
    int u_ = 0, v_ = 1;
};

// Exactly collinear? A float filter first: each component of (b - a) x (c - a) computed in doubles
// is within 24 eps M^2 of the exact one (M the largest coordinate magnitude, eps = 2^-53), so one
// above 1e-13 M^2 (about 37 times that bound) proves the cross product non-zero; only the rest
// (degenerate or nearly so) go to CGAL's exact predicate.
bool collinear(const Point& a, const Point& b, const Point& c) {
    double m = 0;
    for (int i = 0; i < 3; ++i) m = std::max({m, std::abs(a[i]), std::abs(b[i]), std::abs(c[i])});
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double n = std::max({std::abs(uy * vz - uz * vy), std::abs(uz * vx - ux * vz), std::abs(ux * vy - uy * vx)});
    if (n > 1e-13 * m * m) return false;
    return CGAL::collinear(K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]), K::Point_3(c[0], c[1], c[2]));
}

using Triangles = std::vector<std::array<MeshVertexId, 3>>;

// The corner ids of T ascending.
std::array<std::uint32_t, 3> sorted_corners(const std::array<MeshVertexId, 3>& t) {
    return detail::sorted3(t[0].value, t[1].value, t[2].value);
}

// Removes from TRIS (and TRI_POLY beside it) every triangle with the same three corners, in any
// order, as an earlier one: the first stays. The triangles are bucketed by their smallest corner
// (a counting sort over the NV corner ids, in triangle order) and each bucket sorted by the other
// two corners, stably. The corners are welded ids, numbered in the order the soup first uses them,
// so these passes run nearly in order through memory, where a hash set of the triangles would
// miss the cache at every triangle once there are millions. Returns the number removed.
std::size_t drop_duplicate_triangles(Triangles& tris, std::vector<PolygonId>& tri_poly, std::uint32_t nv) {
    struct Entry {
        std::uint32_t k1, k2;  // the larger two corners
        std::uint32_t id;      // the triangle
    };
    const auto n = static_cast<std::uint32_t>(tris.size());
    std::vector<std::uint32_t> bucket = big_vector<std::uint32_t>(std::size_t(nv) + 1, 0);
    for (const auto& t : tris) ++bucket[sorted_corners(t)[0] + 1];
    for (std::uint32_t v = 0; v < nv; ++v) bucket[v + 1] += bucket[v];
    auto entries = io::uninitialized_huge<Entry>(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const auto k = sorted_corners(tris[i]);
        entries[bucket[k[0]]++] = {k[1], k[2], i};  // bucket[v] ends as the end of bucket v
    }
    std::vector<std::uint8_t> repeat(n, 0);
    std::size_t dropped = 0;
    for (std::uint32_t v = 0, b = 0; v < nv; b = bucket[v++]) {
        const std::uint32_t e = bucket[v];
        if (e - b < 2) continue;
        detail::small_stable_sort(&entries[b], &entries[e], [](const Entry& x, const Entry& y) {
            return x.k1 < y.k1 || (x.k1 == y.k1 && x.k2 < y.k2);
        });
        for (std::uint32_t j = b + 1; j < e; ++j)
            if (entries[j].k1 == entries[j - 1].k1 && entries[j].k2 == entries[j - 1].k2) repeat[entries[j].id] = 1, ++dropped;
    }
    if (dropped == 0) return 0;
    std::uint32_t kept = 0;
    for (std::uint32_t i = 0; i < n; ++i)
        if (!repeat[i]) tris[kept] = tris[i], tri_poly[kept++] = tri_poly[i];
    tris.resize(kept);
    tri_poly.resize(kept);
    return dropped;
}

// A triangle of welded corners T[0..2] (ids into WPTS) with a repeated corner, or collinear ones.
inline bool degenerate(const std::uint32_t* t, const std::vector<Point>& wpts) {
    return t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || collinear(wpts[t[0]], wpts[t[1]], wpts[t[2]]);
}

// The triangles of a soup with STL's layout: triangle k of the visit has the welded corners
// map[3k .. 3k + 2] and comes from polygon POLYGON_OF(k); the degenerate ones (a repeated corner,
// or collinear) are dropped and counted, the others appended to TRIS and TRI_POLY in the visit's
// order. On THREADS threads: one pass marks and counts the kept triangles per chunk, a second
// writes each chunk's at its offset.
template <class PolygonOf>
void emit_triangles(const std::vector<std::uint32_t>& map, std::size_t n, PolygonOf polygon_of, unsigned threads,
                    const std::vector<Point>& wpts, Triangles& tris, std::vector<PolygonId>& tri_poly, SoupReport& rep) {
    std::vector<std::uint8_t> keep(n);
    std::vector<std::size_t> count(threads + 1, 0);
    const unsigned chunks = detail::for_chunks(threads, n, kWeldChunk, [&](unsigned c, std::size_t b, std::size_t e) {
        std::size_t kept = 0;
        for (std::size_t k = b; k < e; ++k) {
            const bool ok = !degenerate(&map[3 * k], wpts);
            keep[k] = ok;
            kept += ok;
        }
        count[c + 1] = kept;
    });
    for (unsigned c = 0; c < chunks; ++c) count[c + 1] += count[c];
    const std::size_t first = tris.size();
    tris.resize(first + count[chunks]);
    tri_poly.resize(first + count[chunks]);
    detail::for_chunks(threads, n, kWeldChunk, [&](unsigned c, std::size_t b, std::size_t e) {
        std::size_t at = first + count[c];
        for (std::size_t k = b; k < e; ++k) {
            if (!keep[k]) continue;
            tris[at] = {MeshVertexId(map[3 * k]), MeshVertexId(map[3 * k + 1]), MeshVertexId(map[3 * k + 2])};
            tri_poly[at++] = polygon_of(k);
        }
    });
    rep.degenerate_dropped += n - count[chunks];
}

// surface_from_soup; FREE_POINTS (the soup's own points, or null) is emptied once they are welded.
// ORDER (null: the input's): the polygons are visited in that order; the soup has STL's layout.
SoupResult soup_to_surface(const PolygonSoup& soup, const WeldOptions& options, IdVector<MeshVertexId, Point>* free_points,
                           const std::vector<PolygonId>* order = nullptr) {
    const auto& pts = soup.points.raw();
    const std::size_t np = pts.size();
    const std::size_t npoly = soup.polygons.size();
    validate_soup(soup);

    SoupResult result;
    SoupReport& rep = result.report;
    rep.input_points = np;
    rep.input_polygons = npoly;
    for (PolygonId p : soup.polygons.ids()) rep.input_triangles += std::max<std::size_t>(soup.polygons.row_size(p), 3) - 2;

    // 1. Weld.
    std::vector<std::uint32_t> map;  // input point -> welded id
    std::vector<Point> wpts;         // welded id -> coordinates (of its first input point)
    std::uint32_t nw = 0;
    double eps = 0;
    Point lo{0, 0, 0};
    if (!(options.tolerance >= 0 && options.tolerance < 1))
        throw InvalidInput("weld tolerance must be a number in [0, 1) (relative to the bounding-box diagonal)");
    if (options.tolerance > 0 && np > 0) {
        Point hi = pts[0];
        lo = pts[0];
        for (const auto& p : pts)
            for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
        double diag = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
        eps = options.tolerance * diag;
        if (!(diag / eps < 1e15)) eps = 0;  // finer than the coordinates' resolution: exact
    }
    // chunks of at least kWeldChunk points: below that a thread's start costs more than it saves
    const auto threads = static_cast<unsigned>(std::clamp<std::size_t>(np / kWeldChunk, 1, std::max(1u, options.threads)));
    auto weld = [&](const auto& points) {
        return eps > 0         ? weld_tolerance(points, lo, eps, map, wpts)
               : threads > 1 ? weld_exact_parallel(points, threads, map, wpts)
                             : weld_exact(points, map, wpts);
    };
    // map is indexed by the visit: with an order, map[3k + c] is corner c of polygon order[k]
    nw = order ? weld(PointsInOrder{pts, *order}) : weld(pts);
    rep.welded_points = np - nw;
    // The unwelded points are not needed any more: the tables that follow take their place.
    if (free_points) *free_points = {};

    // 2. Triangulate, dropping degenerate triangles as they come, then the duplicates.
    // The kept triangles go straight into the output (welded ids, renumbered in place below).
    std::vector<std::array<std::uint32_t, 3>> pieces;
    auto& tris = result.mesh.triangles.raw();
    auto& tri_poly = result.triangle_polygon.raw();
    io::reserve_huge(tris, soup.polygons.items().size() / 3 + 1);
    io::reserve_huge(tri_poly, tris.capacity());
    PolygonTriangulator triangulator(wpts);
    std::size_t npoly_left = npoly;  // the polygons still to triangulate in the input's order
    std::vector<std::uint32_t> poly;
    auto emit = [&](const std::array<std::uint32_t, 3>& t, std::uint32_t pid) {
        if (degenerate(t.data(), wpts)) {
            ++rep.degenerate_dropped;
            return;
        }
        tris.push_back({MeshVertexId(t[0]), MeshVertexId(t[1]), MeshVertexId(t[2])});
        tri_poly.push_back(PolygonId(pid));
    };
    // Triangles only (STL's layout): in Morton order always, in the input's on more threads (on one,
    // the general loop below does the same at no cost for the layout test)
    if (order) {
        emit_triangles(map, npoly, [&](std::size_t k) { return (*order)[k]; }, threads, wpts, tris, tri_poly, rep);
        npoly_left = 0;
    } else if (threads > 1 && has_stl_layout(soup)) {
        emit_triangles(map, npoly, [](std::size_t k) { return PolygonId(static_cast<std::uint32_t>(k)); }, threads, wpts,
                       tris, tri_poly, rep);
        npoly_left = 0;
    }
    for (std::uint32_t p = 0; p < npoly_left; ++p) {
        auto corners = soup.polygons[PolygonId(p)];
        if (corners.size() == 3) {
            emit({map[corners[0].value], map[corners[1].value], map[corners[2].value]}, p);
            continue;
        }
        if (corners.size() < 3) {
            rep.degenerate_dropped += 1;
            continue;
        }
        poly.clear();
        for (auto c : corners) {
            std::uint32_t w = map[c.value];
            if (poly.empty() || poly.back() != w) poly.push_back(w);
        }
        while (poly.size() > 1 && poly.back() == poly.front()) poly.pop_back();
        if (poly.size() < 3) {
            rep.degenerate_dropped += corners.size() - 2;
            continue;
        }
        // each corner merged into its neighbour removes one (zero-area) triangle of the n - 2
        rep.degenerate_dropped += corners.size() - poly.size();
        if (poly.size() == 3) {
            emit({poly[0], poly[1], poly[2]}, p);
            continue;
        }
        pieces.clear();
        if (!triangulator.triangulate(poly, pieces)) {
            // Not simple in its plane (self-intersecting, folded or without a plane): a fan keeps
            // the surface closed; reported so the caller can say so.
            rep.nonsimple_polygon_ids.push_back(PolygonId(p));
            for (std::size_t i = 1; i + 1 < poly.size(); ++i) pieces.push_back({poly[0], poly[i], poly[i + 1]});
        }
        for (const auto& t : pieces) emit(t, p);
    }
    rep.nonsimple_polygons = rep.nonsimple_polygon_ids.size();
    // Done with the corner map: freed before the duplicates are found and the output is built.
    std::vector<std::uint32_t>().swap(map);
    rep.duplicate_merged = drop_duplicate_triangles(tris, tri_poly, nw);

    // 3. Remove unused points; keep the welded (first-occurrence) order.
    std::vector<std::uint32_t> renum = big_vector(nw, kNone);
    for (const auto& t : tris)
        for (auto v : t) renum[v.value] = 0;
    std::uint32_t nv = 0;
    for (std::uint32_t w = 0; w < nw; ++w)
        if (renum[w] == 0) renum[w] = nv++;
    rep.unused_points = nw - nv;
    SurfaceMesh& mesh = result.mesh;
    // (A copy, not a move of WPTS even when every point is used: the move would save little time
    // but raise the peak memory.)
    io::reserve_huge(mesh.points.raw(), nv);
    mesh.points.resize(nv);
    for (std::uint32_t w = 0; w < nw; ++w)
        if (renum[w] != kNone) mesh.points[MeshVertexId(renum[w])] = wpts[w];
    if (nv != nw)  // otherwise renum is the identity
        for (auto& t : tris)
            for (auto& v : t) v = MeshVertexId(renum[v.value]);
    rep.triangles = tris.size();
    if (!soup.polygon_tag.empty()) {
        mesh.surface_tag.resize(tris.size());
        for (MeshFaceId f : mesh.surface_tag.ids()) mesh.surface_tag[f] = soup.polygon_tag[tri_poly[f.value]];
    }
    mesh.tag_names = soup.tag_names;
    return result;
}

}  // namespace

void validate_soup(const PolygonSoup& soup) {
    const auto& pts = soup.points.raw();
    const std::size_t np = pts.size();
    const std::size_t npoly = soup.polygons.size();
    if (np >= kNone) throw InvalidInput("polygon soup: too many points for 32-bit ids");
    if (!soup.polygon_tag.empty() && soup.polygon_tag.size() != npoly)
        throw InvalidInput("polygon soup: " + std::to_string(soup.polygon_tag.size()) + " polygon tags for " +
                           std::to_string(npoly) + " polygons");
    for (std::size_t i = 0; i < soup.polygons.items().size(); ++i)
        if (soup.polygons.items()[i].value >= np)
            throw InvalidInput("polygon soup: corner " + std::to_string(i) + " refers to point " +
                               std::to_string(soup.polygons.items()[i].value) + " of " + std::to_string(np));
    for (std::size_t i = 0; i < np; ++i)
        if (!std::isfinite(pts[i][0]) || !std::isfinite(pts[i][1]) || !std::isfinite(pts[i][2]))
            throw InvalidInput("polygon soup: point " + std::to_string(i) + " has a non-finite coordinate");
}

SoupResult surface_from_soup(const PolygonSoup& soup, const WeldOptions& options) {
    return soup_to_surface(soup, options, nullptr);
}

SoupResult surface_from_soup(PolygonSoup&& soup, const WeldOptions& options) {
    return soup_to_surface(soup, options, &soup.points);
}

namespace {

SoupResult ordered(const PolygonSoup& soup, const WeldOptions& options, const std::vector<PolygonId>& order,
                   IdVector<MeshVertexId, Point>* free_points) {
    check_polygon_order(order, soup.polygons.size());
    if (has_stl_layout(soup)) return soup_to_surface(soup, options, free_points, &order);
    // Shared corners: the soup in that order (points renumbered by first use; its errors name the
    // input's corners), then its ids mapped back.
    PolygonSoup copy = reorder_polygons(soup, order, free_points);
    SoupResult r = soup_to_surface(copy, options, &copy.points);
    for (PolygonId& p : r.triangle_polygon) p = order[p.value];
    for (PolygonId& p : r.report.nonsimple_polygon_ids) p = order[p.value];
    std::sort(r.report.nonsimple_polygon_ids.begin(), r.report.nonsimple_polygon_ids.end());
    return r;
}

}  // namespace

SoupResult surface_from_soup(const PolygonSoup& soup, const WeldOptions& options, const std::vector<PolygonId>& order) {
    return ordered(soup, options, order, nullptr);
}

SoupResult surface_from_soup(PolygonSoup&& soup, const WeldOptions& options, const std::vector<PolygonId>& order) {
    return ordered(soup, options, order, &soup.points);
}

}  // namespace meshbrep
