// The report of a transfer: per field component and region tag, min, max and integral on either
// mesh (node fields: of the P1 interpolant over the region's tets; cell fields: piecewise
// constant), NaN left out and counted. O(#cells + #nodes) per component.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "transfer/transfer_stages.hpp"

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

// Figures of component J of FIELD on MESH, by region tag.
std::map<Tag, Figures> figures(const VolumeMesh& mesh, const MeshField& field, int j, bool cell) {
    std::map<Tag, Figures> out;
    const int k = field.components;
    auto value = [&](std::uint32_t i) { return field.values[std::size_t(i) * k + j]; };
    std::array<std::array<MeshVertexId, 4>, 6> split;
    if (cell) {
        for (CellId c : mesh.cell_ids()) {
            Figures& f = out[mesh.cell_tag[c]];
            const double v = value(c.value);
            f.see(v);
            if (std::isnan(v)) continue;
            for (int i = 0, n = cell_tets(mesh, c, split); i < n; ++i) f.integral += tet_volume(tet_points(mesh, split[i])) * v;
        }
        return out;
    }
    std::map<Tag, std::vector<bool>> seen;
    for (CellId c : mesh.cell_ids()) {
        const Tag tag = mesh.cell_tag[c];
        Figures& f = out[tag];
        std::vector<bool>& s = seen[tag];
        s.resize(mesh.points.size());
        for (MeshVertexId v : mesh.cell_nodes[c])
            if (!s[v.value]) s[v.value] = true, f.see(value(v.value));
        for (int i = 0, n = cell_tets(mesh, c, split); i < n; ++i) {
            double mean = 0;
            for (MeshVertexId v : split[i]) mean += value(v.value) / 4;
            if (!std::isnan(mean)) f.integral += tet_volume(tet_points(mesh, split[i])) * mean;
        }
    }
    return out;
}

}  // namespace

void report_field(const std::string& name, bool cell, bool integer, const VolumeMesh& old_mesh, const MeshField& old,
                  const VolumeMesh& new_mesh, const MeshField& now, std::vector<FieldRegionReport>& rows) {
    for (int j = 0; j < old.components; ++j) {
        const auto before = figures(old_mesh, old, j, cell), after = figures(new_mesh, now, j, cell);
        std::set<Tag> tags;
        for (const auto& [t, f] : before) tags.insert(t);
        for (const auto& [t, f] : after) tags.insert(t);
        for (Tag t : tags) {
            const Figures b = before.count(t) ? before.at(t) : Figures{}, a = after.count(t) ? after.at(t) : Figures{};
            const double nan = std::numeric_limits<double>::quiet_NaN();
            auto finite_or_nan = [&](double v) { return std::isfinite(v) ? v : nan; };
            rows.push_back({name, j, cell, integer, t, finite_or_nan(b.min), finite_or_nan(b.max), b.integral,
                            finite_or_nan(a.min), finite_or_nan(a.max), a.integral, b.nan, a.nan});
        }
    }
}

}  // namespace meshbrep::detail
