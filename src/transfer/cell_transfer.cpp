// Cell fields: where each new cell takes its values in the old tets of its region (a 5-point rule,
// or the exact overlap volumes with the old tets its box touches), computed once for every field;
// then each field averaged, and in conservative mode corrected per region. New cells in Morton
// order: each centroid found by a walk from the last centroid's old tet, the cell's other points by
// walks from its centroid's (else the tree); cells split over the threads. The 5-point rule's
// samples go straight to their place (5 a tet); the overlaps are gathered per thread and joined in
// chunk order.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "transfer/transfer_stages.hpp"
#include "util/huge_pages.hpp"
#include "util/parallel.hpp"
#include "util/vec3.hpp"

namespace meshbrep::detail {
namespace {

// Degree-1 rule with positive weights: the centroid (1/2, the central octahedron of the tet's
// regular split) and the centroids of the four corner tets (1/8 each).
struct RulePoint {
    std::array<double, 4> bary;
    double weight;
};
constexpr std::array<RulePoint, 5> kRule{{{{0.25, 0.25, 0.25, 0.25}, 0.5},
                                          {{0.625, 0.125, 0.125, 0.125}, 0.125},
                                          {{0.125, 0.625, 0.125, 0.125}, 0.125},
                                          {{0.125, 0.125, 0.625, 0.125}, 0.125},
                                          {{0.125, 0.125, 0.125, 0.625}, 0.125}}};

Point at(const std::array<Point, 4>& x, const std::array<double, 4>& bary) {
    Point p{0, 0, 0};
    for (int i = 0; i < 4; ++i) p = add(p, mul(x[i], bary[i]));
    return p;
}

// An old region's locator and the position of its first tet among all regions' (Locators' order).
struct Region {
    const TetLocator* locator = nullptr;
    std::uint32_t offset = 0;
};

// Per thread: the region of the last cell looked up, and per region the old tet the last centroid
// was found in (a walk's start).
class RegionCursor {
public:
    explicit RegionCursor(const std::map<Tag, Region>& regions) : regions_(regions) {}
    const Region& region(Tag tag) {
        if (!current_ || tag != tag_) {
            tag_ = tag, current_ = &regions_.at(tag);
            hint_ = &hints_.try_emplace(tag, UINT32_MAX).first->second;
        }
        return *current_;
    }
    std::uint32_t& hint() { return *hint_; }

private:
    const std::map<Tag, Region>& regions_;
    std::map<Tag, std::uint32_t> hints_;
    const Region* current_ = nullptr;
    std::uint32_t* hint_ = nullptr;
    Tag tag_ = kNoTag;
};

// The 5-point rule on the PIECES tets SPLIT of a cell of MESH in region R, each point found by a
// walk from old tet START; EMIT(global old tet, weight) for each point, in the rule's order (tet
// UINT32_MAX: not found). HOLD: where the cell's centroid lies, which is a tet's first rule point.
template <class Emit>
void rule_samples(const Region& r, const VolumeMesh& mesh, const std::array<std::array<MeshVertexId, 4>, 6>& split,
                  int pieces, const Located& hold, std::uint32_t start, Emit&& emit) {
    const TetLocator& loc = *r.locator;
    auto global = [&](const Located& l) { return l.tet != UINT32_MAX ? r.offset + l.tet : UINT32_MAX; };
    if (pieces == 1) {
        const auto x = tet_points(mesh, split[0]);
        emit(global(hold), kRule[0].weight);
        for (std::size_t q = 1; q < kRule.size(); ++q) emit(global(loc.locate(at(x, kRule[q].bary), start)), kRule[q].weight);
        return;
    }
    double total = 0;
    for (int i = 0; i < pieces; ++i) total += tet_volume(tet_points(mesh, split[i]));
    for (int i = 0; i < pieces; ++i) {
        const auto x = tet_points(mesh, split[i]);
        const double share = total > 0 ? tet_volume(x) / total : 1.0 / pieces;
        for (const RulePoint& q : kRule) emit(global(loc.locate(at(x, q.bary), start)), share * q.weight);
    }
}

}  // namespace

std::vector<double> tet_volumes(const VolumeMesh& mesh) {
    std::size_t total = 0;
    for (CellId c : mesh.cell_ids()) total += std::size_t(tet_count(mesh.cell_type[c]));
    std::vector<double> out;
    io::reserve_whole_huge(out, total);
    std::array<std::array<MeshVertexId, 4>, 6> split;
    for (CellId c : mesh.cell_ids())
        for (int i = 0, n = cell_tets(mesh, c, split); i < n; ++i) out.push_back(tet_volume(tet_points(mesh, split[i])));
    return out;
}

CellSamples sample_cells(const Locators& old_tets, const VolumeMesh& new_mesh, CellTransfer mode, unsigned threads,
                         io::Scratch& scratch) {
    const std::size_t n = new_mesh.num_cells();
    const unsigned chunks = thread_count(threads);
    CellSamples all;
    std::map<Tag, Region> regions;
    std::size_t old_count = 0;
    for (const auto& [tag, locator] : old_tets) old_count += locator.size();
    if (old_count >= UINT32_MAX) throw std::length_error("sample_cells: more than 2^32 - 1 old tets");
    io::reserve_whole_huge(all.tet_cell, old_count);
    for (const auto& [tag, locator] : old_tets) {
        regions[tag] = {&locator, std::uint32_t(all.tet_cell.size())};
        all.tet_cell.insert(all.tet_cell.end(), locator.cells().begin(), locator.cells().end());
    }
    // The vertex centroid of new cell C.
    auto centroid = [&](CellId c) {
        Point sum{0, 0, 0};
        const auto nodes = new_mesh.cell_nodes[c];
        for (MeshVertexId v : nodes) sum = add(sum, new_mesh.points[v]);
        return mul(sum, 1.0 / double(nodes.size()));
    };
    // Cells visited in a spatial order, so that neighbours' walks start near each other; what the
    // walks read of each gathered into that order first (a tight loop, whose cache misses overlap,
    // instead of several in each walk's long one).
    const io::Scratch::Frame frame(scratch);
    all.order = morton_order(n, [&](std::size_t c) { return centroid(CellId(std::uint32_t(c))); }, threads, scratch);
    Tag* const tag_at = scratch.take<Tag>(n);
    std::array<MeshVertexId, 4>* const tet_at = scratch.take<std::array<MeshVertexId, 4>>(n);  // other kinds: cell_tets
    for_chunks(chunks, n, 4096, [&](unsigned, std::size_t begin, std::size_t end) {
        for (std::size_t pos = begin; pos < end; ++pos) {
            const CellId c(all.order[pos]);
            tag_at[pos] = new_mesh.cell_tag[c];
            if (new_mesh.cell_type[c] == CellType::tet) {
                const auto nodes = new_mesh.cell_nodes[c];
                tet_at[pos] = {nodes[0], nodes[1], nodes[2], nodes[3]};
            } else {
                tet_at[pos][0] = MeshVertexId();
            }
        }
    });
    io::resize_whole_huge(all.centroid_cell, n);
    // VISIT(chunk, position, region, hold, start, split, pieces) for each new cell in Morton order, the
    // cells chunked over the threads (BEGIN(chunk, first position, end position) first in each):
    // HOLD is where its centroid lies (found by a walk from the last one's), START the old tet the
    // walks to its other points start from, SPLIT its PIECES tets.
    auto each_cell = [&](auto&& begin_chunk, auto&& visit) {
        for_chunks(chunks, n, 256, [&](unsigned chunk, std::size_t begin, std::size_t end) {
            begin_chunk(chunk, begin, end);
            RegionCursor cursor(regions);
            std::array<std::array<MeshVertexId, 4>, 6> split;
            for (std::size_t pos = begin; pos < end; ++pos) {
                const Region& r = cursor.region(tag_at[pos]);
                std::uint32_t& hint = cursor.hint();
                int pieces = 1;
                Point at;
                if (tet_at[pos][0].valid()) {
                    split[0] = tet_at[pos];
                    const auto x = tet_points(new_mesh, split[0]);
                    at = mul(add(add(x[0], x[1]), add(x[2], x[3])), 0.25);
                } else {
                    pieces = cell_tets(new_mesh, CellId(all.order[pos]), split);
                    at = centroid(CellId(all.order[pos]));
                }
                const Located hold = r.locator->locate(at, hint);
                if (hold.distance == 0) hint = hold.tet;
                all.centroid_cell[pos] = hold.tet == UINT32_MAX ? CellId() : r.locator->cells()[hold.tet];
                visit(chunk, pos, r, hold, hold.tet != UINT32_MAX ? hold.tet : hint, split, pieces);
            }
        });
    };

    bool tets_only = true;
    for (CellId c : new_mesh.cell_ids()) tets_only = tets_only && new_mesh.cell_type[c] == CellType::tet;
    if (mode == CellTransfer::average && tets_only) {
        // A tet's rule points in its 5 places: neither the weights nor the ranges are stored.
        all.rule = true;
        all.tet = io::uninitialized_huge<std::uint32_t>(kRule.size() * n);
        each_cell([](unsigned, std::size_t, std::size_t) {},
                  [&](unsigned, std::size_t pos, const Region& r, const Located& hold, std::uint32_t start, const auto& split, int pieces) {
                      std::uint32_t* t = all.tet.get() + kRule.size() * pos;
                      rule_samples(r, new_mesh, split, pieces, hold, start, [&](std::uint32_t tet, double) { *t++ = tet; });
                  });
        return all;
    }
    all.first = io::uninitialized_huge<std::size_t>(n), all.last = io::uninitialized_huge<std::size_t>(n);
    if (mode == CellTransfer::average) {
        // At most 5 samples a tet, at places fixed beforehand: positions in the Morton order.
        std::size_t room = 0;
        for (std::size_t pos = 0; pos < n; ++pos) {
            const int pieces = tet_at[pos][0].valid() ? 1 : tet_count(new_mesh.cell_type[CellId(all.order[pos])]);
            all.first[pos] = room, room += 5 * std::size_t(pieces);
        }
        all.tet = io::uninitialized_huge<std::uint32_t>(room), all.weight = io::uninitialized_huge<double>(room);
        each_cell([](unsigned, std::size_t, std::size_t) {},
                  [&](unsigned, std::size_t pos, const Region& r, const Located& hold, std::uint32_t start, const auto& split, int pieces) {
                      std::size_t w = all.first[pos];
                      rule_samples(r, new_mesh, split, pieces, hold, start, [&](std::uint32_t t, double weight) {
                          if (t != UINT32_MAX) all.tet[w] = t, all.weight[w] = weight, ++w;
                      });
                      all.last[pos] = w;
                  });
        return all;
    }

    struct Part {
        std::size_t begin = 0, end = 0;  // positions in ORDER
        std::vector<std::size_t> ends;   // per position, the end of its samples
        std::vector<std::uint32_t> tet;
        std::vector<double> weight;
    };
    std::vector<Part> part(chunks);
    each_cell(
        [&](unsigned chunk, std::size_t begin, std::size_t end) {
            Part& out = part[chunk];
            out.begin = begin, out.end = end;
            out.ends.reserve(end - begin);
            io::reserve_whole_huge(out.tet, 5 * (end - begin));
            io::reserve_whole_huge(out.weight, 5 * (end - begin));
        },
        [&](unsigned chunk, std::size_t, const Region& r, const Located& hold, std::uint32_t start, const auto& split, int pieces) {
            Part& out = part[chunk];
            const std::size_t first = out.tet.size();
            double covered = 0;
            for (int i = 0; i < pieces; ++i) {
                const auto x = tet_points(new_mesh, split[i]);
                r.locator->for_overlapping(tet_box(x), [&](std::uint32_t t) {
                    const double v = tet_overlap_volume(x, r.locator->corners(t));
                    if (v > 0) out.tet.push_back(r.offset + t), out.weight.push_back(v), covered += v;
                });
            }
            if (covered > 0) {
                for (std::size_t i = first; i < out.tet.size(); ++i) out.weight[i] /= covered;
            } else {  // outside the old cells: the rule
                out.tet.resize(first), out.weight.resize(first);
                rule_samples(r, new_mesh, split, pieces, hold, start, [&](std::uint32_t t, double weight) {
                    if (t != UINT32_MAX) out.tet.push_back(t), out.weight.push_back(weight);
                });
            }
            out.ends.push_back(out.tet.size());
        });
    std::size_t total = 0;
    for (const Part& p : part) total += p.tet.size();
    all.tet = io::uninitialized_huge<std::uint32_t>(total), all.weight = io::uninitialized_huge<double>(total);
    std::size_t base = 0;
    for (const Part& p : part) {
        for (std::size_t pos = p.begin, start = 0; pos < p.end; ++pos) {
            const std::size_t stop = p.ends[pos - p.begin];
            all.first[pos] = base + start, all.last[pos] = base + stop;
            start = stop;
        }
        std::copy(p.tet.begin(), p.tet.end(), all.tet.get() + base);
        std::copy(p.weight.begin(), p.weight.end(), all.weight.get() + base);
        base += p.tet.size();
    }
    return all;
}

MeshField average_cells(const CellSamples& samples, const MeshField& old, bool integer, unsigned threads,
                        io::Scratch& scratch) {
    const std::size_t k = std::size_t(old.components);
    const std::size_t n = samples.centroid_cell.size();
    MeshField out{old.components, io::big_vector(n * k, std::numeric_limits<double>::quiet_NaN())};
    if (integer) {
        for_chunks(threads, n, 4096, [&](unsigned, std::size_t begin, std::size_t end) {
            for (std::size_t pos = begin; pos < end; ++pos)
                if (const CellId h = samples.centroid_cell[pos]; h.valid())
                    for (std::size_t j = 0; j < k; ++j)
                        out.values[std::size_t(samples.order[pos]) * k + j] = old.values[std::size_t(h.value) * k + j];
        });
        return out;
    }
    // The field per old tet in the locators' order, where the walks went: the samples read it
    // near each other instead of all over the old cells' order.
    const io::Scratch::Frame frame(scratch);
    double* const by_tet = scratch.take<double>(samples.tet_cell.size() * k);
    for_chunks(threads, samples.tet_cell.size(), 4096, [&](unsigned, std::size_t begin, std::size_t end) {
        for (std::size_t t = begin; t < end; ++t)
            for (std::size_t j = 0; j < k; ++j) by_tet[t * k + j] = old.values[std::size_t(samples.tet_cell[t].value) * k + j];
    });
    // Cells in the order they were sampled; every component in one pass over a cell's samples.
    for_chunks(threads, n, 4096, [&](unsigned, std::size_t begin, std::size_t end) {
        std::vector<double> sum(k), weight(k);
        auto add = [&](std::uint32_t t, double w) {
            const double* v = by_tet + std::size_t(t) * k;
            for (std::size_t j = 0; j < k; ++j)
                if (!std::isnan(v[j])) sum[j] += w * v[j], weight[j] += w;
        };
        for (std::size_t pos = begin; pos < end; ++pos) {
            const std::size_t c = samples.order[pos];
            std::fill(sum.begin(), sum.end(), 0.0), std::fill(weight.begin(), weight.end(), 0.0);
            if (samples.rule) {
                for (std::size_t q = 0; q < kRule.size(); ++q)
                    if (const std::uint32_t t = samples.tet[kRule.size() * pos + q]; t != UINT32_MAX) add(t, kRule[q].weight);
            } else {
                for (std::size_t i = samples.first[pos]; i < samples.last[pos]; ++i) add(samples.tet[i], samples.weight[i]);
            }
            for (std::size_t j = 0; j < k; ++j)
                if (weight[j] > 0) out.values[c * k + j] = sum[j] / weight[j];
        }
    });
    return out;
}

void correct_integrals(const VolumeMesh& old_mesh, const std::vector<double>& old_volume, const MeshField& old,
                       const VolumeMesh& new_mesh, const std::vector<double>& new_volume, MeshField& now) {
    const int k = old.components;
    // The volume of each cell: the sum of its tets' (VOLUME, cell after cell).
    auto cell_volume = [](const VolumeMesh& mesh, const std::vector<double>& volume) {
        std::vector<double> out(mesh.num_cells(), 0);
        std::size_t t = 0;
        for (CellId c : mesh.cell_ids())
            for (int i = 0, n = tet_count(mesh.cell_type[c]); i < n; ++i) out[c.value] += volume[t++];
        return out;
    };
    const std::vector<double> old_cell = cell_volume(old_mesh, old_volume), new_cell = cell_volume(new_mesh, new_volume);
    for (int j = 0; j < k; ++j) {
        struct Sums {
            double old_integral = 0, new_integral = 0, new_volume = 0;
        };
        std::map<Tag, Sums> by_tag;
        for (CellId c : old_mesh.cell_ids())
            if (const double v = old.values[std::size_t(c.value) * k + j]; !std::isnan(v))
                by_tag[old_mesh.cell_tag[c]].old_integral += old_cell[c.value] * v;
        for (CellId c : new_mesh.cell_ids())
            if (const double v = now.values[std::size_t(c.value) * k + j]; !std::isnan(v)) {
                Sums& s = by_tag[new_mesh.cell_tag[c]];
                s.new_integral += new_cell[c.value] * v;
                s.new_volume += new_cell[c.value];
            }
        for (CellId c : new_mesh.cell_ids()) {
            double& v = now.values[std::size_t(c.value) * k + j];
            const Sums& s = by_tag[new_mesh.cell_tag[c]];
            if (!std::isnan(v) && s.new_volume > 0) v += (s.old_integral - s.new_integral) / s.new_volume;
        }
    }
}

}  // namespace meshbrep::detail
