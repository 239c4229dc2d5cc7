// Cell fields: where each new cell takes its values in the old cells of its region (a 5-point rule,
// or the exact overlap volumes with the old tets its box touches), computed once for every field;
// then each field averaged, and in conservative mode corrected per region. New cells in Morton
// order, each point found by a walk from the last one's old tet (else the tree); cells split over
// the threads, their samples joined in chunk order.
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

}  // namespace

std::vector<double> cell_volumes(const VolumeMesh& mesh) {
    std::vector<double> out(mesh.num_cells(), 0);
    std::array<std::array<MeshVertexId, 4>, 6> split;
    for (CellId c : mesh.cell_ids())
        for (int i = 0, n = cell_tets(mesh, c, split); i < n; ++i) out[c.value] += tet_volume(tet_points(mesh, split[i]));
    return out;
}

CellSamples sample_cells(const Locators& old_tets, const VolumeMesh& new_mesh, CellTransfer mode, unsigned threads) {
    const std::size_t n = new_mesh.num_cells();
    const unsigned chunks = thread_count(threads);
    std::vector<Point> centroids(n, Point{0, 0, 0});
    for (CellId c : new_mesh.cell_ids()) {
        for (MeshVertexId v : new_mesh.cell_nodes[c]) centroids[c.value] = add(centroids[c.value], new_mesh.points[v]);
        centroids[c.value] = mul(centroids[c.value], 1.0 / double(new_mesh.cell_nodes[c].size()));
    }
    // Cells visited in a spatial order, so that neighbours' queries share the tree's cached paths.
    const std::vector<std::uint32_t> order = spatial_order(centroids);
    struct Part {
        std::size_t begin = 0, end = 0;  // positions in ORDER
        CellSamples samples;             // offsets: per position, the end of its samples
    };
    std::vector<Part> part(chunks);
    CellSamples all;
    all.centroid_cell.resize(n);
    for_chunks(chunks, n, 256, [&](unsigned chunk, std::size_t begin, std::size_t end) {
        part[chunk].begin = begin, part[chunk].end = end;
        CellSamples& out = part[chunk].samples;
        out.offsets.clear();
        out.offsets.reserve(end - begin);
        io::reserve_whole_huge(out.cell, 5 * (end - begin));  // a tet's 5 points
        io::reserve_whole_huge(out.weight, 5 * (end - begin));
        std::array<std::array<MeshVertexId, 4>, 6> split;
        std::map<Tag, std::uint32_t> last;  // per region, the last tet a point was found in: a walk's start
        for (std::size_t pos = begin; pos < end; ++pos) {
            const std::size_t ci = order[pos];
            const CellId c(static_cast<std::uint32_t>(ci));
            const TetLocator& loc = old_tets.at(new_mesh.cell_tag[c]);
            const RegionTets& old = loc.tets();
            const std::size_t first = out.cell.size();
            std::uint32_t& hint = last.try_emplace(new_mesh.cell_tag[c], UINT32_MAX).first->second;
            const Located hold = loc.locate(centroids[ci], hint);
            if (hold.distance == 0) hint = hold.tet;
            all.centroid_cell[ci] = hold.tet == UINT32_MAX ? CellId() : old.cell[hold.tet];
            const int pieces = cell_tets(new_mesh, c, split);
            if (mode == CellTransfer::conservative) {
                double covered = 0;
                for (int i = 0; i < pieces; ++i) {
                    const auto x = tet_points(new_mesh, split[i]);
                    Box box{x[0], x[0]};
                    for (const Point& p : x)
                        for (int k = 0; k < 3; ++k) box.lo[k] = std::min(box.lo[k], p[k]), box.hi[k] = std::max(box.hi[k], p[k]);
                    loc.for_overlapping(box, [&](std::uint32_t t) {
                        const double v = tet_overlap_volume(x, loc.corners(t));
                        if (v > 0) out.cell.push_back(old.cell[t]), out.weight.push_back(v), covered += v;
                    });
                }
                if (covered > 0) {
                    for (std::size_t i = first; i < out.cell.size(); ++i) out.weight[i] /= covered;
                    out.offsets.push_back(out.cell.size());
                    continue;
                }
                out.cell.resize(first), out.weight.resize(first);  // outside the old cells: the rule
            }
            double total = 0;
            for (int i = 0; i < pieces; ++i) total += tet_volume(tet_points(new_mesh, split[i]));
            for (int i = 0; i < pieces; ++i) {
                const auto x = tet_points(new_mesh, split[i]);
                const double share = total > 0 ? tet_volume(x) / total : 1.0 / pieces;
                for (const RulePoint& q : kRule) {
                    const Located l = loc.locate(at(x, q.bary), hint);
                    if (l.tet == UINT32_MAX) continue;
                    if (l.distance == 0) hint = l.tet;
                    out.cell.push_back(old.cell[l.tet]);
                    out.weight.push_back(share * q.weight);
                }
            }
            out.offsets.push_back(out.cell.size());
        }
    });
    io::resize_whole_huge(all.first, n);
    io::resize_whole_huge(all.last, n);
    std::size_t total = 0;
    for (const Part& p : part) total += p.samples.cell.size();
    io::reserve_whole_huge(all.cell, total);
    io::reserve_whole_huge(all.weight, total);
    for (const Part& p : part) {
        const std::size_t base = all.cell.size();
        for (std::size_t pos = p.begin, start = 0; pos < p.end; ++pos) {
            const std::size_t stop = p.samples.offsets[pos - p.begin];
            all.first[order[pos]] = base + start, all.last[order[pos]] = base + stop;
            start = stop;
        }
        all.cell.insert(all.cell.end(), p.samples.cell.begin(), p.samples.cell.end());
        all.weight.insert(all.weight.end(), p.samples.weight.begin(), p.samples.weight.end());
    }
    return all;
}

MeshField average_cells(const CellSamples& samples, const MeshField& old, bool integer, unsigned threads) {
    const int k = old.components;
    const std::size_t n = samples.centroid_cell.size();
    MeshField out{k, std::vector<double>(n * std::size_t(k), std::numeric_limits<double>::quiet_NaN())};
    for_chunks(threads, n, 4096, [&](unsigned, std::size_t begin, std::size_t end) {
        for (std::size_t c = begin; c < end; ++c) {
            if (integer) {
                const CellId h = samples.centroid_cell[c];
                if (h.valid())
                    for (int j = 0; j < k; ++j) out.values[c * k + j] = old.values[std::size_t(h.value) * k + j];
                continue;
            }
            for (int j = 0; j < k; ++j) {
                double sum = 0, weight = 0;
                for (std::size_t i = samples.first[c]; i < samples.last[c]; ++i) {
                    const double v = old.values[std::size_t(samples.cell[i].value) * k + j];
                    if (std::isnan(v)) continue;
                    sum += samples.weight[i] * v;
                    weight += samples.weight[i];
                }
                if (weight > 0) out.values[c * k + j] = sum / weight;
            }
        }
    });
    return out;
}

void correct_integrals(const VolumeMesh& old_mesh, const MeshField& old, const VolumeMesh& new_mesh, MeshField& now) {
    const int k = old.components;
    const std::vector<double> old_volume = cell_volumes(old_mesh), new_volume = cell_volumes(new_mesh);
    for (int j = 0; j < k; ++j) {
        struct Sums {
            double old_integral = 0, new_integral = 0, new_volume = 0;
        };
        std::map<Tag, Sums> by_tag;
        for (CellId c : old_mesh.cell_ids())
            if (const double v = old.values[std::size_t(c.value) * k + j]; !std::isnan(v))
                by_tag[old_mesh.cell_tag[c]].old_integral += old_volume[c.value] * v;
        for (CellId c : new_mesh.cell_ids())
            if (const double v = now.values[std::size_t(c.value) * k + j]; !std::isnan(v)) {
                Sums& s = by_tag[new_mesh.cell_tag[c]];
                s.new_integral += new_volume[c.value] * v;
                s.new_volume += new_volume[c.value];
            }
        for (CellId c : new_mesh.cell_ids()) {
            double& v = now.values[std::size_t(c.value) * k + j];
            const Sums& s = by_tag[new_mesh.cell_tag[c]];
            if (!std::isnan(v) && s.new_volume > 0) v += (s.old_integral - s.new_integral) / s.new_volume;
        }
    }
}

}  // namespace meshbrep::detail
