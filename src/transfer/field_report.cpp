// The report of a transfer: per field component and region tag, min, max and integral on either
// mesh (node fields: of the P1 interpolant over the region's tets; cell fields: piecewise
// constant), NaN left out and counted. O(#cells + #nodes) per field, the two meshes on two threads.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "transfer/transfer_stages.hpp"
#include "util/parallel.hpp"

namespace meshbrep::detail {
namespace {

struct Figures {
    double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
    double integral = 0;
    std::size_t nan = 0;
    void see(double v) {
        if (std::isnan(v)) ++nan;
        else min = std::min(min, v), max = std::max(max, v);
    }
};

// Figures of every component of FIELD on MESH (tet volumes VOLUME), by region tag: one pass over
// the cells.
std::map<Tag, std::vector<Figures>> figures(const VolumeMesh& mesh, const std::vector<double>& volume, const MeshField& field,
                                            bool cell) {
    std::map<Tag, std::vector<Figures>> out;
    const int k = field.components;
    auto value = [&](std::uint32_t i, int j) { return field.values[std::size_t(i) * k + j]; };
    std::array<std::array<MeshVertexId, 4>, 6> split;
    std::size_t first = 0;  // the cell's first tet in VOLUME
    Tag last = kNoTag;
    std::vector<Figures>* f = nullptr;
    std::map<Tag, std::vector<bool>> seen;
    std::vector<bool>* s = nullptr;
    for (CellId c : mesh.cell_ids()) {
        if (!f || mesh.cell_tag[c] != last) {
            last = mesh.cell_tag[c];
            f = &out.try_emplace(last, std::size_t(k)).first->second;
            if (!cell) s = &seen[last], s->resize(mesh.points.size());
        }
        const double* vol = volume.data() + first;
        if (cell) {
            const int n = tet_count(mesh.cell_type[c]);
            first += std::size_t(n);
            for (int j = 0; j < k; ++j) {
                const double v = value(c.value, j);
                (*f)[j].see(v);
                if (std::isnan(v)) continue;
                for (int i = 0; i < n; ++i) (*f)[j].integral += vol[i] * v;
            }
            continue;
        }
        const int n = cell_tets(mesh, c, split);
        first += std::size_t(n);
        for (MeshVertexId v : mesh.cell_nodes[c])
            if (!(*s)[v.value]) {
                (*s)[v.value] = true;
                for (int j = 0; j < k; ++j) (*f)[j].see(value(v.value, j));
            }
        for (int j = 0; j < k; ++j)
            for (int i = 0; i < n; ++i) {
                double mean = 0;
                for (MeshVertexId v : split[i]) mean += value(v.value, j) / 4;
                if (!std::isnan(mean)) (*f)[j].integral += vol[i] * mean;
            }
    }
    return out;
}

}  // namespace

void report_field(const std::string& name, bool cell, bool integer, const VolumeMesh& old_mesh,
                  const std::vector<double>& old_volume, const MeshField& old, const VolumeMesh& new_mesh,
                  const std::vector<double>& new_volume, const MeshField& now, unsigned threads,
                  std::vector<FieldRegionReport>& rows) {
    std::map<Tag, std::vector<Figures>> before, after;
    run_both(
        threads, [&] { before = figures(old_mesh, old_volume, old, cell); },
        [&] { after = figures(new_mesh, new_volume, now, cell); });
    std::set<Tag> tags;
    for (const auto& [t, f] : before) tags.insert(t);
    for (const auto& [t, f] : after) tags.insert(t);
    for (int j = 0; j < old.components; ++j) {
        for (Tag t : tags) {
            const Figures b = before.count(t) ? before.at(t)[j] : Figures{}, a = after.count(t) ? after.at(t)[j] : Figures{};
            const double nan = std::numeric_limits<double>::quiet_NaN();
            auto finite_or_nan = [&](double v) { return std::isfinite(v) ? v : nan; };
            rows.push_back({name, j, cell, integer, t, finite_or_nan(b.min), finite_or_nan(b.max), b.integral,
                            finite_or_nan(a.min), finite_or_nan(a.max), a.integral, b.nan, a.nan});
        }
    }
}

}  // namespace meshbrep::detail
