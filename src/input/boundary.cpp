// Boundary and interface faces of a tagged volume mesh (paper §2) and its regions (TRs, DESIGN.md):
// every cell face and tagged facet is keyed by its sorted corner ids, bucketed by its smallest corner
// (a counting sort over node ids) and matched inside its bucket; a union-find over the interior
// faces gives the TRs. O(N) in the number of cell faces (buckets hold a few dozen keys), on
// ExtractOptions::threads threads with the same result for any count (parallel.hpp).
#include "meshbrep/boundary.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <tuple>
#include <utility>

#include "input/cell_faces.hpp"
#include "util/huge_pages.hpp"
#include "meshbrep/errors.hpp"
#include "util/parallel.hpp"
#include "util/small_sort.hpp"
#include "util/union_find.hpp"
#include "util/vec3.hpp"

namespace meshbrep {
namespace {

constexpr std::uint32_t kFacetBit = 0x80000000u;  // owner of a face record that is a tagged facet
constexpr std::size_t kMaxListed = 8;            // element ids listed in one note

// Smallest chunks worth a thread (parallel.hpp): cells validated, measured and keyed; face keys
// matched.
constexpr std::size_t kMinCells = 1 << 14;
constexpr std::size_t kMinKeys = 1 << 16;
constexpr std::size_t kMinFaces = 1 << 11;  // surface faces oriented and written

// A cell face or a tagged facet in the bucket of its smallest corner id k0: its other corner ids,
// ascending (a triangle has kNone as k3), and its owner (cell * 8 + local face, or kFacetBit | facet
// id). Buckets in node order, each sorted by (k1, k2, k3, owner), give the order of a sort of the
// whole keys.
struct Entry {
    std::uint32_t k1, k2, k3, owner;
};

bool same_key(const Entry& a, const Entry& b) { return a.k1 == b.k1 && a.k2 == b.k2 && a.k3 == b.k3; }

inline bool entry_less(const Entry& a, const Entry& b) {
    const std::uint64_t x = std::uint64_t(a.k1) << 32 | a.k2, y = std::uint64_t(b.k1) << 32 | b.k2;
    if (x != y) return x < y;
    return (std::uint64_t(a.k3) << 32 | a.owner) < (std::uint64_t(b.k3) << 32 | b.owner);
}

// Unites the sets of A and B in the union-find PARENT (union_find.hpp) while other threads do the
// same: a root is linked under a smaller root by compare-and-swap; paths are halved by plain
// (atomic) stores, as a non-root's parent only ever moves to one of its ancestors. A parent is never
// larger than its child, so the sets end as the connected components, each rooted at its smallest
// member, whatever the interleaving.
void unite_concurrently(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
    auto at = [&](std::uint32_t x) { return std::atomic_ref<std::uint32_t>(parent[x]); };
    auto find = [&](std::uint32_t x) {
        for (;;) {
            std::uint32_t p = at(x).load(std::memory_order_relaxed);
            if (p == x) return x;
            const std::uint32_t g = at(p).load(std::memory_order_relaxed);
            if (g != p) at(x).store(g, std::memory_order_relaxed);  // still an ancestor, whatever raced
            x = g;
        }
    };
    for (;;) {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (a < b) std::swap(a, b);
        std::uint32_t root = a;
        if (at(a).compare_exchange_strong(root, b, std::memory_order_relaxed)) return;
    }
}

void sort4(std::uint32_t* k, int n) {
    if (n == 3) {
        if (k[0] > k[1]) std::swap(k[0], k[1]);
        if (k[1] > k[2]) std::swap(k[1], k[2]);
        if (k[0] > k[1]) std::swap(k[0], k[1]);
        k[3] = kNone;
    } else {
        if (k[0] > k[1]) std::swap(k[0], k[1]);
        if (k[2] > k[3]) std::swap(k[2], k[3]);
        if (k[0] > k[2]) std::swap(k[0], k[2]);
        if (k[1] > k[3]) std::swap(k[1], k[3]);
        if (k[1] > k[2]) std::swap(k[1], k[2]);
    }
}

template <class T>
std::string id_list(const std::vector<T>& ids, std::uint64_t total) {
    std::string s;
    for (std::size_t i = 0; i < ids.size() && i < kMaxListed; ++i) (s += i ? ", " : "") += std::to_string(ids[i]);
    if (total > kMaxListed) s += ", ...";
    return s;
}

class Extractor {
public:
    Extractor(const VolumeMesh& mesh, unsigned threads) : mesh_(mesh), threads_(detail::thread_count(threads)) {}

    VolumeBoundary run() {
        validate();
        measure_cells();
        std::vector<char> dropped(mesh_.num_cells(), 0);
        for (int attempt = 0;; ++attempt) {
            build_records(dropped);
            if (!scan_groups() || attempt > 0) break;
            drop_duplicates(dropped);  // duplicated cells found: drop the copies and start over
        }
        make_regions(dropped);
        make_surface();
        check_nodes(dropped);
        check_conformity();
        out_.report.cells = mesh_.num_cells();
        out_.surface_node.raw().reserve(surface_node_.size());
        for (std::uint32_t v : surface_node_) out_.surface_node.push_back(MeshVertexId(v));
        return std::move(out_);
    }

private:
    const VolumeMesh& mesh_;
    const unsigned threads_;
    VolumeBoundary out_;
    std::vector<std::uint32_t> bucket_;  // CSR over node ids: the entries whose smallest corner is v
    std::unique_ptr<Entry[], io::FreeDeleter> entries_;
    std::unique_ptr<double[], io::FreeDeleter> cell_volume_;  // signed
    // Per cell, for matching: its tag, and a hash of its kind and node set (equal for duplicates).
    struct CellInfo {
        std::uint32_t hash;
        Tag tag;
    };
    std::unique_ptr<CellInfo[], io::FreeDeleter> cell_info_;
    // Surface faces from the scan: the two cell owners (second kNone on the boundary) and the facet.
    struct SurfaceFace {
        std::uint32_t first, second, facet;
        std::uint32_t k0, index;  // its smallest corner, its entry
    };
    std::vector<SurfaceFace> faces_;
    UnionFind regions_{0};  // cells united through interior faces
    std::vector<std::uint32_t> surface_node_;  // input node of each surface MV

    Tag cell_tag(std::uint32_t c) const { return mesh_.cell_tag.empty() ? kNoTag : mesh_.cell_tag[CellId(c)]; }
    std::span<const MeshVertexId> nodes(std::uint32_t c) const { return mesh_.cell_nodes[CellId(c)]; }
    const Point& point(MeshVertexId v) const { return mesh_.points[v]; }

    void validate() {
        const auto nc = mesh_.num_cells();
        if (mesh_.cell_nodes.size() != nc) throw InvalidInput("volume mesh: cell node lists do not match the cell count");
        if (!mesh_.cell_tag.empty() && mesh_.cell_tag.size() != nc)
            throw InvalidInput("volume mesh: cell tags do not match the cell count");
        if (nc >= (1u << 28)) throw InvalidInput("volume mesh: more than 2^28 cells");
        if (mesh_.num_facets() >= (1u << 31) || mesh_.facet_nodes.size() != mesh_.num_facets())
            throw InvalidInput("volume mesh: facet node lists do not match the facet count");
        const auto np = mesh_.points.size();
        detail::for_chunks(threads_, nc, kMinCells, [&](unsigned, std::size_t begin, std::size_t end) {
            for (auto c = static_cast<std::uint32_t>(begin); c < end; ++c) validate_cell(c, np);
        });
        validate_facets(np);
    }

    void validate_cell(std::uint32_t c, std::size_t np) const {
        auto t = mesh_.cell_type[CellId(c)];
        auto ns = nodes(c);
        if (ns.size() != std::size_t(corner_count(t)))
            throw InvalidInput("cell " + std::to_string(c) + " (" + cell_type_name(t) + ") has " +
                               std::to_string(ns.size()) + " nodes, expected " + std::to_string(corner_count(t)));
        for (std::size_t i = 0; i < ns.size(); ++i) {
            if (ns[i].value >= np)
                throw InvalidInput("cell " + std::to_string(c) + " references node " + std::to_string(ns[i].value) +
                                   " of " + std::to_string(np));
            for (std::size_t j = 0; j < i; ++j)
                if (ns[i] == ns[j])
                    throw InvalidInput("cell " + std::to_string(c) + " (" + cell_type_name(t) + ") references node " +
                                       std::to_string(ns[i].value) + " twice: its faces are undefined");
        }
    }

    void validate_facets(std::size_t np) const {
        for (std::uint32_t f = 0; f < mesh_.num_facets(); ++f) {
            auto ns = mesh_.facet_nodes[FacetId(f)];
            if (ns.size() != 3 && ns.size() != 4)
                throw InvalidInput("facet " + std::to_string(f) + " has " + std::to_string(ns.size()) + " nodes");
            for (auto v : ns)
                if (v.value >= np)
                    throw InvalidInput("facet " + std::to_string(f) + " references node " + std::to_string(v.value) +
                                       " of " + std::to_string(np));
        }
    }

    // The corner points of cell C to the cache: cells are visited in order, their corners at random.
    static constexpr std::uint32_t kAhead = 16;
    void prefetch_points(std::uint32_t c) const {
        for (auto v : nodes(c)) __builtin_prefetch(&point(v));
    }

    Point centroid(std::uint32_t c) const {
        Point p{0, 0, 0};
        auto ns = nodes(c);
        for (auto v : ns)
            for (int d = 0; d < 3; ++d) p[d] += point(v)[d];
        for (int d = 0; d < 3; ++d) p[d] /= double(ns.size());
        return p;
    }

    // Signed volume: tets by their determinant; other cells by the divergence theorem over their
    // outward faces from the centroid, each quad split along the diagonal from its smallest node as
    // on the surface, so that the cells of a region add up to exactly the volume its surface
    // encloses. Negative: the cell is inverted.
    double signed_volume(std::uint32_t c) const {
        auto ns = nodes(c);
        auto t = mesh_.cell_type[CellId(c)];
        if (t == CellType::tet) {
            const Point& a = point(ns[0]);
            return det(sub(point(ns[1]), a), sub(point(ns[2]), a), sub(point(ns[3]), a)) / 6.0;
        }
        Point o = centroid(c);
        double six = 0;
        for (const auto& f : local_faces(t)) {
            auto tet = [&](int a, int b, int d) {
                six += det(sub(point(ns[f.c[a]]), o), sub(point(ns[f.c[b]]), o), sub(point(ns[f.c[d]]), o));
            };
            if (f.n == 3) {
                tet(0, 1, 2);
                continue;
            }
            int s = 0;
            for (int i = 1; i < 4; ++i)
                if (ns[f.c[i]] < ns[f.c[s]]) s = i;
            tet(s, (s + 1) % 4, (s + 2) % 4);
            tet(s, (s + 2) % 4, (s + 3) % 4);
        }
        return six / 6.0;
    }

    void measure_cells() {
        const auto nc = mesh_.num_cells();
        cell_volume_ = io::uninitialized_huge<double>(nc);
        cell_info_ = io::uninitialized_huge<CellInfo>(nc);
        // inverted and degenerate cells per chunk, in cell order
        std::vector<std::vector<std::uint32_t>> bad(2 * threads_);
        const unsigned chunks = detail::for_chunks(threads_, nc, kMinCells, [&](unsigned chunk, std::size_t begin, std::size_t end) {
            auto& inverted = bad[2 * chunk];
            auto& degenerate = bad[2 * chunk + 1];
            for (auto c = static_cast<std::uint32_t>(begin); c < end; ++c) {
                if (c + kAhead < end) prefetch_points(c + kAhead);
                double v = signed_volume(c);
                cell_volume_[c] = v;
                // degenerate: volume negligible against the cube of the cell's extent
                Point lo = point(nodes(c)[0]), hi = lo;
                std::uint32_t hash = static_cast<std::uint32_t>(mesh_.cell_type[CellId(c)]) * 0x9e3779b9u;
                for (auto n : nodes(c)) {
                    hash += n.value;
                    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], point(n)[d]), hi[d] = std::max(hi[d], point(n)[d]);
                }
                cell_info_[c] = {hash, cell_tag(c)};
                double ext = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
                if (!(std::abs(v) > 1e-12 * ext * ext * ext)) degenerate.push_back(c);
                else if (v < 0) inverted.push_back(c);
            }
        });
        std::vector<std::uint32_t> inverted = std::move(bad[0]), degenerate = std::move(bad[1]);
        for (unsigned k = 1; k < chunks; ++k) {
            inverted.insert(inverted.end(), bad[2 * k].begin(), bad[2 * k].end());
            degenerate.insert(degenerate.end(), bad[2 * k + 1].begin(), bad[2 * k + 1].end());
        }
        auto& r = out_.report;
        r.inverted_cells = inverted.size();
        r.degenerate_cells = degenerate.size();
        if (!inverted.empty())
            r.notes.push_back(std::to_string(inverted.size()) + " inverted cells (negative volume; orientation taken "
                              "from the geometry, volume counted positive): cells " + id_list(inverted, inverted.size()));
        if (!degenerate.empty())
            r.notes.push_back(std::to_string(degenerate.size()) + " degenerate cells (zero volume): cells " +
                              id_list(degenerate, degenerate.size()));
    }

    // Calls FN(k, local face) for each face of cell C, K its corner ids ascending (kNone 4th for a
    // triangle).
    template <class Fn>
    void cell_face_keys(std::uint32_t c, Fn&& fn) const {
        const auto ns = nodes(c);
        const auto t = mesh_.cell_type[CellId(c)];
        std::uint32_t k[4];
        if (t == CellType::tet) {
            // corners sorted once; local face f is the one without corner 3 - f
            std::uint32_t s[4] = {ns[0].value, ns[1].value, ns[2].value, ns[3].value};
            std::uint32_t local[4] = {0, 1, 2, 3};
            for (int i = 1; i < 4; ++i)
                for (int j = i; j > 0 && s[j] < s[j - 1]; --j) std::swap(s[j], s[j - 1]), std::swap(local[j], local[j - 1]);
            k[3] = kNone;
            for (int p = 0; p < 4; ++p) {  // p: position of the left-out corner
                for (int i = 0, o = 0; i < 4; ++i)
                    if (i != p) k[o++] = s[i];
                fn(k, 3 - local[p]);
            }
            return;
        }
        const auto lf = local_faces(t);
        for (std::uint32_t f = 0; f < lf.size(); ++f) {
            for (int i = 0; i < lf[f].n; ++i) k[i] = ns[lf[f].c[i]].value;
            sort4(k, lf[f].n);
            fn(k, f);
        }
    }

    // Buckets every face key of the kept cells and the facets by its smallest corner: a count per
    // node, then a scatter, both in chunks of cells (the last one also takes the facets); each
    // bucket then holds its keys in owner order, whatever the chunks.
    void build_records(const std::vector<char>& dropped) {
        const std::size_t np = mesh_.points.size(), nc = mesh_.num_cells();
        auto each_key = [&](std::size_t begin, std::size_t end, auto&& fn) {
            for (auto c = static_cast<std::uint32_t>(begin); c < end; ++c)
                if (!dropped[c]) cell_face_keys(c, [&](const std::uint32_t* k, std::uint32_t f) { fn(k, c * 8 + f); });
            if (end != nc) return;
            for (std::uint32_t f = 0; f < mesh_.num_facets(); ++f) {
                auto ns = mesh_.facet_nodes[FacetId(f)];
                std::uint32_t k[4];
                for (std::size_t i = 0; i < ns.size(); ++i) k[i] = ns[i].value;
                sort4(k, int(ns.size()));
                fn(k, kFacetBit | f);
            }
        };
        std::vector<std::vector<std::uint32_t>> next(threads_);  // per chunk and node: count, then next slot
        const unsigned chunks = detail::for_chunks(threads_, nc, kMinCells, [&](unsigned chunk, std::size_t begin, std::size_t end) {
            auto& count = next[chunk];
            count.assign(np, 0);
            each_key(begin, end, [&](const std::uint32_t* k, std::uint32_t) { ++count[k[0]]; });
        });
        bucket_.resize(np + 1);
        std::uint32_t at = 0;  // under 2^32: validate() bounds the cells and facets
        for (std::size_t v = 0; v < np; ++v) {
            bucket_[v] = at;
            for (unsigned chunk = 0; chunk < chunks; ++chunk) at += std::exchange(next[chunk][v], at);
        }
        bucket_[np] = at;
        entries_.reset();
        entries_ = io::uninitialized_huge<Entry>(at);
        detail::for_chunks(threads_, nc, kMinCells, [&](unsigned chunk, std::size_t begin, std::size_t end) {
            auto& slot = next[chunk];
            Entry* entries = entries_.get();
            each_key(begin, end, [&](const std::uint32_t* k, std::uint32_t owner) {
                entries[slot[k[0]]++] = {k[1], k[2], k[3], owner};
            });
        });
    }

    bool duplicates(std::uint32_t a, std::uint32_t b) const {
        if (cell_info_[a].hash != cell_info_[b].hash) return false;
        if (mesh_.cell_type[CellId(a)] != mesh_.cell_type[CellId(b)]) return false;
        auto na = nodes(a), nb = nodes(b);
        std::uint64_t sa = 0, sb = 0;
        for (auto v : na) sa += v.value;
        for (auto v : nb) sb += v.value;
        if (sa != sb) return false;
        std::vector<std::uint32_t> x, y;
        for (auto v : na) x.push_back(v.value);
        for (auto v : nb) y.push_back(v.value);
        std::sort(x.begin(), x.end());
        std::sort(y.begin(), y.end());
        return x == y;
    }

    // What the scan of one range of buckets finds, in key order.
    struct Scan {
        std::vector<SurfaceFace> faces;
        std::vector<std::uint32_t> unmatched, repeated_facets;
        std::vector<std::string> overshared;  // the first kMaxListed
        std::uint64_t matched = 0, interior_faces = 0, overshared_faces = 0;
        bool saw_duplicates = false;
    };

    // Sorts the buckets of nodes [V0, V1) and classifies their groups of equal keys; the cells across
    // interior faces are united in UF, CONCURRENT when other chunks unite at the same time (the sets
    // end as the same components, rooted at their smallest cells, in any order of the unions).
    void scan_buckets(std::size_t v0, std::size_t v1, Scan& out, UnionFind* uf, bool concurrent) const {
        Entry* const entries = entries_.get();
        const CellInfo* const info = cell_info_.get();
        for (std::size_t v = v0; v < v1; ++v) {
            const std::size_t n = bucket_[v + 1];
            // the next bucket's cells, to the cache (they are read in random order)
            if (v + 1 < v1)
                for (std::size_t x = n, e = bucket_[v + 2]; x < e; ++x)
                    if (!(entries[x].owner & kFacetBit)) {
                        __builtin_prefetch(info + entries[x].owner / 8);
                        __builtin_prefetch(uf->parent.data() + entries[x].owner / 8);
                    }
            // owners are distinct, so the order is unique
            detail::small_stable_sort(entries + bucket_[v], entries + n, entry_less);
            for (std::size_t i = bucket_[v]; i < n;) {
                std::size_t j = i + 1;
                while (j < n && same_key(entries[j], entries[i])) ++j;
                std::size_t cells = 0;
                while (i + cells < j && !(entries[i + cells].owner & kFacetBit)) ++cells;
                const std::size_t facets = j - i - cells;
                const std::uint32_t facet = facets ? (entries[i + cells].owner & ~kFacetBit) : kNone;
                if (cells > 0 && facets > 1)
                    for (std::size_t k = i + cells + 1; k < j; ++k) out.repeated_facets.push_back(entries[k].owner & ~kFacetBit);
                if (cells > 0 && facets > 0) ++out.matched;
                const auto k0 = static_cast<std::uint32_t>(v);
                if (cells == 0) {
                    for (std::size_t k = i; k < j; ++k) out.unmatched.push_back(entries[k].owner & ~kFacetBit);
                } else if (cells == 1) {
                    out.faces.push_back({entries[i].owner, kNone, facet, k0, std::uint32_t(i)});
                } else if (cells == 2) {
                    std::uint32_t a = entries[i].owner / 8, b = entries[i + 1].owner / 8;
                    if (duplicates(a, b)) out.saw_duplicates = true;
                    if (info[a].tag != info[b].tag || facet != kNone)
                        out.faces.push_back({entries[i].owner, entries[i + 1].owner, facet, k0, std::uint32_t(i)});
                    else {
                        if (concurrent) unite_concurrently(uf->parent, a, b);
                        else uf->unite(a, b);
                        out.interior_faces += entries[i].k3 == kNone ? 1 : 2;
                    }
                } else {
                    for (std::size_t x = i; x < i + cells; ++x)
                        for (std::size_t y = i; y < x; ++y)
                            if (duplicates(entries[x].owner / 8, entries[y].owner / 8)) out.saw_duplicates = true;
                    ++out.overshared_faces;
                    if (out.overshared.size() < kMaxListed) {
                        std::string s = "cells";
                        for (std::size_t x = i; x < i + cells; ++x) (s += ' ') += std::to_string(entries[x].owner / 8);
                        s += " (nodes " + std::to_string(k0);
                        for (std::uint32_t k : {entries[i].k1, entries[i].k2, entries[i].k3})
                            if (k != kNone) (s += ' ') += std::to_string(k);
                        out.overshared.push_back(s + ")");
                    }
                }
                i = j;
            }
        }
    }

    // Classifies every group of equal keys, the buckets in chunks of about equal key counts whose
    // findings are joined in order. Returns true when duplicated cells were seen (the caller drops
    // them and scans again); throws on faces shared by 3+ cells.
    bool scan_groups() {
        const std::size_t np = mesh_.points.size(), total = bucket_[np];
        auto node_at = [&](std::size_t key) {  // first node whose bucket starts at or after KEY
            return key == total ? np : std::size_t(std::lower_bound(bucket_.begin(), bucket_.end(), key) - bucket_.begin());
        };
        std::vector<Scan> parts(threads_);
        regions_.parent.clear();  // UnionFind(nc), on huge pages (it is read at random)
        io::reserve_huge(regions_.parent, mesh_.num_cells());
        regions_.parent.resize(mesh_.num_cells());
        std::iota(regions_.parent.begin(), regions_.parent.end(), 0u);
        const unsigned chunks = detail::for_chunks(threads_, total, kMinKeys, [&](unsigned chunk, std::size_t begin, std::size_t end) {
            scan_buckets(node_at(begin), node_at(end), parts[chunk], &regions_, threads_ > 1);
        });
        Scan all = std::move(parts[0]);
        for (unsigned k = 1; k < chunks; ++k) {
            Scan& p = parts[k];
            all.faces.insert(all.faces.end(), p.faces.begin(), p.faces.end());
            all.unmatched.insert(all.unmatched.end(), p.unmatched.begin(), p.unmatched.end());
            all.repeated_facets.insert(all.repeated_facets.end(), p.repeated_facets.begin(), p.repeated_facets.end());
            for (auto& s : p.overshared)
                if (all.overshared.size() < kMaxListed) all.overshared.push_back(std::move(s));
            all.matched += p.matched;
            all.interior_faces += p.interior_faces;
            all.overshared_faces += p.overshared_faces;
            all.saw_duplicates = all.saw_duplicates || p.saw_duplicates;
            p = Scan();
        }
        faces_ = std::move(all.faces);
        auto& r = out_.report;
        r.unmatched_facets = all.unmatched.size();
        r.matched_facets = all.matched;
        r.repeated_facets = all.repeated_facets.size();
        r.interior_faces = all.interior_faces;
        r.overshared_faces = all.overshared_faces;
        const auto& unmatched = all.unmatched;
        const auto& overshared = all.overshared;
        auto& repeated_facets = all.repeated_facets;
        if (all.saw_duplicates) return true;
        if (r.overshared_faces) {
            std::string s = std::to_string(r.overshared_faces) + " faces are shared by 3 or more cells, so the regions "
                            "around them are undefined (ids from 0, in input order): ";
            for (std::size_t k = 0; k < overshared.size(); ++k) s += (k ? "; " : "") + overshared[k];
            if (r.overshared_faces > overshared.size()) s += "; ...";
            throw InvalidInput(s);
        }
        if (!unmatched.empty())
            r.notes.push_back(std::to_string(unmatched.size()) + " tagged facets match no cell face and were ignored: facets " +
                              id_list(unmatched, unmatched.size()));
        if (!repeated_facets.empty()) {
            std::sort(repeated_facets.begin(), repeated_facets.end());
            r.notes.push_back(std::to_string(repeated_facets.size()) + " tagged facets repeat another facet (the first "
                              "one's tag is kept, the repeats dropped): facets " + id_list(repeated_facets, repeated_facets.size()));
        }
        return false;
    }

    // Sorted (nodes, cell) keys of all cells: copies end up next to each other, the first one first.
    std::vector<std::array<std::uint32_t, 9>> cell_keys() const {
        const auto nc = mesh_.num_cells();
        std::vector<std::array<std::uint32_t, 9>> keys(nc);
        for (std::uint32_t c = 0; c < nc; ++c) {
            auto& k = keys[c];
            k.fill(kNone);
            auto ns = nodes(c);
            for (std::size_t i = 0; i < ns.size(); ++i) k[i] = ns[i].value;
            std::sort(k.begin(), k.begin() + ns.size());
            k[8] = c;
        }
        std::sort(keys.begin(), keys.end());
        return keys;
    }
    static bool same_nodes(const std::array<std::uint32_t, 9>& a, const std::array<std::uint32_t, 9>& b) {
        return std::equal(a.begin(), a.begin() + 8, b.begin());
    }

    // Keeps the first of each group of cells with the same nodes; a copy with another tag makes the
    // region of that volume undefined.
    void drop_duplicates(std::vector<char>& dropped) {
        auto keys = cell_keys();
        std::vector<std::uint32_t> copies;
        std::uint32_t keep = kNone;
        for (std::size_t i = 0; i < keys.size(); ++i) {
            if (i == 0 || !same_nodes(keys[i], keys[i - 1])) {
                keep = keys[i][8];
                continue;
            }
            std::uint32_t copy = keys[i][8];
            if (cell_tag(keep) != cell_tag(copy))
                throw InvalidInput("cells " + std::to_string(keep) + " and " + std::to_string(copy) +
                                   " have the same nodes but different tags (" + std::to_string(cell_tag(keep)) + ", " +
                                   std::to_string(cell_tag(copy)) + ")");
            dropped[copy] = 1;
            copies.push_back(copy);
        }
        std::sort(copies.begin(), copies.end());
        out_.report.duplicate_cells = copies.size();
        out_.report.dropped_cells.assign(copies.begin(), copies.end());
        out_.report.notes.push_back(std::to_string(copies.size()) + " duplicated cells (same nodes as an earlier cell) "
                                    "were dropped: cells " + id_list(copies, copies.size()));
    }

    void make_regions(const std::vector<char>& dropped) {
        const auto nc = static_cast<std::uint32_t>(mesh_.num_cells());
        // A parent is never larger than its cell, and a set's root is its smallest cell: in cell order
        // each cell's parent has its root already, and the first cell of each TR is its root.
        std::uint32_t* const parent = regions_.parent.data();
        out_.cell_region.resize(nc);
        for (std::uint32_t c = 0; c < nc; ++c) {
            const std::uint32_t root = parent[c] = parent[parent[c]];
            if (dropped[c]) continue;
            if (root == c) {
                out_.cell_region[CellId(c)] = out_.region_tag.next_id();
                out_.region_tag.push_back(cell_tag(c));
                out_.region_volume.push_back(0.0);
            } else {
                out_.cell_region[CellId(c)] = out_.cell_region[CellId(root)];
            }
            out_.region_volume[out_.cell_region[CellId(c)]] += std::abs(cell_volume_[c]);
        }
        number_regions_by_tag(dropped);
        if (!out_.report.duplicate_cells) return;
        // a dropped copy gets the region of the kept cell with its nodes
        auto keys = cell_keys();
        RegionId current;
        for (std::size_t i = 0; i < keys.size(); ++i) {
            std::uint32_t c = keys[i][8];
            if (i == 0 || !same_nodes(keys[i], keys[i - 1])) current = out_.cell_region[CellId(c)];
            else out_.cell_region[CellId(c)] = current;
        }
    }

    // TR ids in ascending tag order, the TRs of one tag by their lexicographically smallest node, so
    // that the numbering is the same for any order of the cells (a remesh cycle renumbers them all)
    // and, since interface triangles point out of the smaller TR id, an interface's normal points
    // from the smaller tag into the larger.
    void number_regions_by_tag(const std::vector<char>& dropped) {
        const std::size_t nr = out_.region_tag.size();
        if (nr < 2) return;
        std::vector<Point> lowest(nr, Point{INFINITY, INFINITY, INFINITY});
        for (std::uint32_t c = 0; c < mesh_.num_cells(); ++c) {
            if (dropped[c]) continue;
            Point& low = lowest[out_.cell_region[CellId(c)].value];
            for (MeshVertexId v : mesh_.cell_nodes[CellId(c)]) low = std::min(low, mesh_.points[v]);
        }
        std::vector<std::uint32_t> order(nr);
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
            const Tag ta = out_.region_tag[RegionId(a)], tb = out_.region_tag[RegionId(b)];
            if (ta != tb) return ta < tb;
            return lowest[a] != lowest[b] ? lowest[a] < lowest[b] : a < b;
        });
        std::vector<std::uint32_t> to(nr);
        for (std::uint32_t k = 0; k < nr; ++k) to[order[k]] = k;
        IdVector<RegionId, Tag> tags(nr);
        IdVector<RegionId, double> volumes(nr);
        for (std::uint32_t r = 0; r < nr; ++r) {
            tags[RegionId(to[r])] = out_.region_tag[RegionId(r)];
            volumes[RegionId(to[r])] = out_.region_volume[RegionId(r)];
        }
        out_.region_tag = std::move(tags);
        out_.region_volume = std::move(volumes);
        for (std::uint32_t c = 0; c < mesh_.num_cells(); ++c)
            if (!dropped[c]) out_.cell_region[CellId(c)] = RegionId(to[out_.cell_region[CellId(c)].value]);
    }

    void make_surface() {
        const auto np = mesh_.points.size();
        std::vector<std::uint32_t> new_id(np, kNone);
        for (const auto& f : faces_) {
            const Entry& e = entries_[f.index];
            new_id[f.k0] = new_id[e.k1] = new_id[e.k2] = 0;
            if (e.k3 != kNone) new_id[e.k3] = 0;
        }
        auto& s = out_.surface;
        for (std::uint32_t v = 0; v < np; ++v)
            if (new_id[v] == 0) {
                new_id[v] = static_cast<std::uint32_t>(s.points.size());
                s.points.push_back(mesh_.points[MeshVertexId(v)]);
                surface_node_.push_back(v);
            }
        const bool tagged = mesh_.num_facets() > 0;
        s.tag_names = mesh_.surface_names;
        // the first MF of each face (a triangle gives one, a quad two), then the faces in chunks
        const std::size_t nf = faces_.size();
        std::vector<std::uint32_t> first(nf + 1, 0);
        for (std::size_t i = 0; i < nf; ++i) first[i + 1] = first[i] + (entries_[faces_[i].index].k3 == kNone ? 1 : 2);
        s.triangles.resize(first[nf]);
        s.triangle_regions.resize(first[nf]);
        if (tagged) s.surface_tag.resize(first[nf]);
        std::vector<std::array<std::uint64_t, 3>> counts(threads_, {0, 0, 0});  // boundary, interface, sheet
        const unsigned chunks = detail::for_chunks(threads_, nf, kMinFaces, [&](unsigned chunk, std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                const SurfaceFace& f = faces_[i];
                std::uint32_t c1 = f.first / 8, c2 = f.second == kNone ? kNone : f.second / 8;
                RegionId r1 = out_.cell_region[CellId(c1)];
                RegionId r2 = c2 == kNone ? RegionId() : out_.cell_region[CellId(c2)];
                // the normal points out of the region of smaller id (out of the first cell on a tie)
                bool second_owns = c2 != kNone && r2 < r1;
                std::uint32_t owner = second_owns ? f.second : f.first;
                RegionPair sides = second_owns ? RegionPair{r1, r2} : RegionPair{r2, r1};
                Tag tag = f.facet == kNone ? kNoTag : mesh_.facet_tag[FacetId(f.facet)];
                counts[chunk][c2 == kNone ? 0 : cell_tag(c1) != cell_tag(c2) ? 1 : 2] +=
                    emit(owner, sides, tag, tagged, new_id, first[i]);
            }
        });
        auto& r = out_.report;
        for (unsigned chunk = 0; chunk < chunks; ++chunk) {
            r.boundary_faces += counts[chunk][0];
            r.interface_faces += counts[chunk][1];
            r.sheet_faces += counts[chunk][2];
        }
        if (r.sheet_faces)
            r.notes.push_back(std::to_string(r.sheet_faces) + " triangles of tagged facets lie between two cells of the "
                              "same tag (neither boundary nor interface): kept as sheets (cracks, screens)");
    }

    // Writes the triangles of one cell face, facing out of the cell, as MFs AT...; returns how many.
    std::uint64_t emit(std::uint32_t owner, RegionPair sides, Tag tag, bool tagged,
                       const std::vector<std::uint32_t>& new_id, std::uint32_t at) {
        const std::uint32_t c = owner / 8;
        const auto ns = nodes(c);
        const auto t = mesh_.cell_type[CellId(c)];
        const LocalFace& lf = local_faces(t)[owner % 8];
        std::uint32_t v[4];
        for (int i = 0; i < lf.n; ++i) v[i] = ns[lf.c[i]].value;
        // inside reference: the opposite corner of a tet, the centroid otherwise
        Point inside = t == CellType::tet ? point(ns[6 - lf.c[0] - lf.c[1] - lf.c[2]]) : centroid(c);
        // the face's normal (Newell's for a quad) against the inside point; a degenerate cell falls
        // back on its corner order and the sign of its volume
        Point n{0, 0, 0}, m{0, 0, 0};
        for (int i = 0; i < lf.n; ++i) {
            const Point& a = point(MeshVertexId(v[i]));
            const Point& b = point(MeshVertexId(v[(i + 1) % lf.n]));
            n[0] += (a[1] - b[1]) * (a[2] + b[2]);
            n[1] += (a[2] - b[2]) * (a[0] + b[0]);
            n[2] += (a[0] - b[0]) * (a[1] + b[1]);
            for (int d = 0; d < 3; ++d) m[d] += a[d] / lf.n;
        }
        if (lf.n == 3) n = cross(sub(point(MeshVertexId(v[1])), point(MeshVertexId(v[0]))),
                                 sub(point(MeshVertexId(v[2])), point(MeshVertexId(v[0]))));
        double side = dot(n, sub(inside, lf.n == 3 ? point(MeshVertexId(v[0])) : m));
        bool flip = side > 0 || (side == 0 && cell_volume_[c] < 0);
        if (flip) std::reverse(v, v + lf.n);
        auto push = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) {
            // smallest corner first (same rotation whatever the cell's corner order)
            if (b < a && b < d) std::tie(a, b, d) = std::tuple(b, d, a);
            else if (d < a && d < b) std::tie(a, b, d) = std::tuple(d, a, b);
            const MeshFaceId t(at++);
            out_.surface.triangles[t] = {MeshVertexId(new_id[a]), MeshVertexId(new_id[b]), MeshVertexId(new_id[d])};
            out_.surface.triangle_regions[t] = sides;
            if (tagged) out_.surface.surface_tag[t] = tag;
        };
        if (lf.n == 3) {
            push(v[0], v[1], v[2]);
            return 1;
        }
        // split along the diagonal from the smallest node id: both cells of the face agree
        int s = int(std::min_element(v, v + 4) - v);
        push(v[s], v[(s + 1) % 4], v[(s + 2) % 4]);
        push(v[s], v[(s + 2) % 4], v[(s + 3) % 4]);
        return 2;
    }

    void check_nodes(const std::vector<char>& dropped) {
        std::vector<char> used(mesh_.points.size(), 0);
        for (std::uint32_t c = 0; c < mesh_.num_cells(); ++c)
            if (!dropped[c])
                for (auto v : nodes(c)) used[v.value] = 1;
        std::vector<std::uint32_t> unused;
        for (std::uint32_t v = 0; v < used.size(); ++v)
            if (!used[v]) unused.push_back(v);
        out_.report.unused_nodes = unused.size();
        if (!unused.empty())
            out_.report.notes.push_back(std::to_string(unused.size()) + " nodes are used by no cell and were left out: nodes " +
                                        id_list(unused, unused.size()));
    }

    // Non-conforming interfaces, where the surface shows them: no surface MV of a conforming mesh lies
    // inside a surface ME whose ends are both its neighbours (a hanging node). (Open MEs cannot show
    // them: the boundary of any set of cells is closed.) O(sum of squared surface MV degrees).
    void check_conformity() {
        const auto& s = out_.surface;
        // both directions, for adjacency, sorted and unique: bucketed by their first vertex (a
        // counting sort), then each row sorted
        const std::size_t nv = s.num_vertices();
        std::vector<std::uint32_t> first(nv + 1, 0);
        for (const auto& tri : s.triangles)
            for (int k = 0; k < 3; ++k) ++first[tri[k].value + 1], ++first[tri[(k + 1) % 3].value + 1];
        for (std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
        std::vector<std::pair<std::uint32_t, std::uint32_t>> edges(first[nv]);
        {
            std::vector<std::uint32_t> next(first.begin(), first.end() - 1);
            for (const auto& tri : s.triangles)
                for (int k = 0; k < 3; ++k) {
                    auto a = tri[k].value, b = tri[(k + 1) % 3].value;
                    edges[next[a]++] = {a, b};
                    edges[next[b]++] = {b, a};
                }
        }
        std::size_t kept = 0;
        for (std::size_t v = 0; v < nv; ++v) {
            const auto lo = edges.begin() + first[v], hi = edges.begin() + first[v + 1];
            std::sort(lo, hi);
            const std::size_t row = kept;
            first[v] = static_cast<std::uint32_t>(row);
            for (auto e = lo; e != hi; ++e)
                if (kept == row || *e != edges[kept - 1]) edges[kept++] = *e;
        }
        first[nv] = static_cast<std::uint32_t>(kept);
        edges.resize(kept);
        std::vector<std::uint32_t> hanging;
        auto is_neighbour = [&](std::uint32_t a, std::uint32_t b) {
            auto lo = edges.begin() + first[a], hi = edges.begin() + first[a + 1];
            return std::binary_search(lo, hi, std::pair{a, b});
        };
        std::vector<char> is_hanging(s.num_vertices(), 0);
        for (const auto& [a, b] : edges) {
            if (a > b) continue;
            const Point& pa = s.points[MeshVertexId(a)];
            Point ab = sub(s.points[MeshVertexId(b)], pa);
            double len2 = dot(ab, ab);
            for (std::uint32_t k = first[a]; k < first[a + 1]; ++k) {
                std::uint32_t m = edges[k].second;
                if (m == b || is_hanging[m] || !is_neighbour(b, m)) continue;
                Point am = sub(s.points[MeshVertexId(m)], pa);
                double t = dot(am, ab);
                Point c = cross(am, ab);
                if (t > 0 && t < len2 && dot(c, c) <= 1e-20 * len2 * len2) is_hanging[m] = 1;
            }
        }
        for (std::uint32_t v = 0; v < s.num_vertices(); ++v)
            if (is_hanging[v]) hanging.push_back(surface_node_[v]);
        out_.report.hanging_nodes = hanging.size();
        if (!hanging.empty())
            out_.report.notes.push_back(std::to_string(hanging.size()) + " hanging nodes (inside an edge of a "
                                        "neighbouring cell face: non-conforming interface): nodes " +
                                        id_list(hanging, hanging.size()));
    }
};

}  // namespace

VolumeBoundary extract_boundary(const VolumeMesh& mesh) { return Extractor(mesh, 1).run(); }

VolumeBoundary extract_boundary(const VolumeMesh& mesh, unsigned threads) { return Extractor(mesh, threads).run(); }

}  // namespace meshbrep
