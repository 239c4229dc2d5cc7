// transfer_fields (meshbrep/transfer.hpp): the checks (fields asked for, their sizes, region tags,
// the two meshes of one body), one locator per old region, then every node field and every cell
// field carried, and the report.
#include <algorithm>
#include <cmath>
#include <set>

#include "meshbrep/errors.hpp"
#include "transfer/transfer_stages.hpp"
#include "util/number_text.hpp"
#include "util/parallel.hpp"
#include "util/stopwatch.hpp"

namespace meshbrep {

detail::Locators detail::build_locators(const VolumeMesh& mesh, unsigned threads, io::Scratch& scratch) {
    Locators out;
    {
        const io::Scratch::Frame frame(scratch);
        std::vector<std::uint32_t> local_of;
        for (const auto& [tag, tets] : tets_by_region(mesh, scratch))
            out.emplace(tag, TetLocator(mesh, tets, local_of, threads, scratch));
    }
    run_both(
        thread_count(threads), [&] { for (auto& [tag, locator] : out) locator.build_tree(); },
        [&] { for (auto& [tag, locator] : out) locator.link(scratch); });
    return out;
}

namespace {

bool is_integer_field(const MeshField& f) {
    bool any = false;
    for (double v : f.values) {
        if (std::isnan(v)) continue;
        if (!std::isfinite(v) || v != std::round(v)) return false;
        any = true;
    }
    return any;
}

void check_size(const std::string& name, const char* kind, const MeshField& f, std::size_t count) {
    if (f.components < 1 || f.values.size() != std::size_t(f.components) * count)
        throw InvalidInput(std::string(kind) + " field '" + name + "' has " + std::to_string(f.values.size()) +
                           " values, not " + std::to_string(f.components) + " x " + std::to_string(count));
}

double diagonal(const VolumeMesh& mesh) {
    if (mesh.points.size() == 0) return 0;
    Point lo = mesh.points[MeshVertexId(0)], hi = lo;
    for (const Point& p : mesh.points)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
    return std::sqrt(d2);
}

}  // namespace

TransferReport transfer_fields(const VolumeMesh& old_mesh, VolumeMesh& new_mesh, const TransferOptions& options) {
    const Stopwatch watch;
    TransferReport report;
    std::set<std::string> wanted(options.fields.begin(), options.fields.end());
    for (const std::string& name : wanted)
        if (!old_mesh.node_fields.count(name) && !old_mesh.cell_fields.count(name))
            throw InvalidInput("no field '" + name + "' in the old mesh");
    auto chosen = [&](const std::string& name) { return wanted.empty() || wanted.count(name); };
    bool nodes = false, cells = false;
    for (const auto& [name, f] : old_mesh.node_fields)
        if (chosen(name)) check_size(name, "node", f, old_mesh.points.size()), nodes = true;
    for (const auto& [name, f] : old_mesh.cell_fields)
        if (chosen(name)) check_size(name, "cell", f, old_mesh.num_cells()), cells = true;
    if (!nodes && !cells) return report;

    const unsigned threads = detail::thread_count(options.threads);
    io::Scratch scratch;  // every stage's temporary tables
    const detail::Locators old_tets = detail::build_locators(old_mesh, threads, scratch);
    std::vector<double> old_volume, new_volume;  // of every tet, for the report and the correction
    detail::run_both(
        threads, [&] { old_volume = detail::tet_volumes(old_mesh); }, [&] { new_volume = detail::tet_volumes(new_mesh); });
    for (CellId c : new_mesh.cell_ids())
        if (!old_tets.count(new_mesh.cell_tag[c]))
            throw InvalidInput("the new mesh has region tag " + std::to_string(new_mesh.cell_tag[c]) +
                               " (cell " + std::to_string(c.value) + "), which the old mesh does not have");

    if (nodes) {
        const std::vector<detail::NodeSite> sites = detail::locate_nodes(old_tets, new_mesh, threads, scratch);
        const double limit = options.max_outside * diagonal(old_mesh);
        std::string far;
        std::size_t far_count = 0;
        for (std::size_t v = 0; v < sites.size(); ++v) {
            const double d = sites[v].at.distance;
            if (d > 0) ++report.nodes_outside, report.max_outside_distance = std::max(report.max_outside_distance, d);
            if (d > limit && far_count++ < 3) far += (far.empty() ? "" : ", ") + ("node " + std::to_string(v) + " at " + fmt(d));
        }
        if (far_count)
            throw InvalidInput("the new mesh is not of the old mesh's body: " + std::to_string(far_count) +
                               " nodes lie farther than " + fmt(limit) + " (" + fmt(100 * options.max_outside) +
                               "% of the old mesh's diagonal) outside the old cells of their regions (" + far + ")");
        for (const auto& [name, f] : old_mesh.node_fields) {
            if (!chosen(name)) continue;
            const bool integer = is_integer_field(f);
            MeshField now = detail::interpolate_nodes(old_tets, sites, f, integer, threads);
            detail::report_field(name, false, integer, old_mesh, old_volume, f, new_mesh, new_volume, now, threads, report.rows);
            new_mesh.node_fields[name] = std::move(now);
        }
    }
    if (cells) {
        const detail::CellSamples samples = detail::sample_cells(old_tets, new_mesh, options.cell_mode, threads, scratch);
        for (const auto& [name, f] : old_mesh.cell_fields) {
            if (!chosen(name)) continue;
            const bool integer = is_integer_field(f);
            MeshField now = detail::average_cells(samples, f, integer, threads, scratch);
            if (!integer && options.cell_mode == CellTransfer::conservative)
                detail::correct_integrals(old_mesh, old_volume, f, new_mesh, new_volume, now);
            detail::report_field(name, true, integer, old_mesh, old_volume, f, new_mesh, new_volume, now, threads, report.rows);
            new_mesh.cell_fields[name] = std::move(now);
        }
    }
    std::stable_sort(report.rows.begin(), report.rows.end(), [](const FieldRegionReport& a, const FieldRegionReport& b) {
        return a.field < b.field;
    });
    report.seconds = watch.seconds();
    return report;
}

}  // namespace meshbrep
