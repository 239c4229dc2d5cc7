// The pictures' options and remesh's report (pictures.hpp).
#include "cli/pictures.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "meshbrep/api.hpp"

namespace meshbrep::cli {

void add_png_options(CLI::App* cmd, std::string& png, std::string& view, const std::string& what) {
    cmd->add_option("--png", png, "write a shaded picture of " + what + " (PNG, 800x600): each TF in its palette "
                                  "colour, TEs as dark lines, TVs as dots, drawn by meshbrep itself");
    cmd->add_option("--view", view, "with --png: look from iso (default: +x+y+z), x, y, z, -x, -y or -z")
        ->check(CLI::IsMember({"iso", "x", "y", "z", "-x", "-y", "-z"}));
}

std::string file_title(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

HtmlReport remesh_html_report(const VolumeMesh* input, const RemeshResult& result, std::size_t worst) {
    HtmlReport rep;
    std::map<Tag, HtmlReport::Region> regions;
    if (input) {
        TetMeasures before = tet_measures(*input);
        rep.dihedral_before = std::move(before.min_dihedral);
        rep.radius_edge_before = std::move(before.radius_edge);
        for (const auto& [tag, volume] : tag_volumes(*input)) {
            if (tag == kNoTag) continue;
            auto& g = regions[tag];
            g.before = true;
            g.volume_before = volume;
        }
        for (CellId c : input->cell_ids())
            if (const auto it = regions.find(input->cell_tag[c]); it != regions.end()) ++it->second.tets_before;
    }
    for (const RegionReport& r : result.report.regions) {
        auto& g = regions[Tag(r.attribute)];
        g.after = true;
        g.tets_after += r.tets;
        g.volume_after += r.volume;
    }
    for (auto& [tag, g] : regions) {
        g.tag = double(tag);
        rep.regions.push_back(g);
    }
    TetMeasures after = tet_measures(result.mesh);
    rep.dihedral_after = std::move(after.min_dihedral);
    rep.radius_edge_after = std::move(after.radius_edge);
    rep.checks = result.report.checks;
    rep.problems = result.report.problems;

    // The output's tets in the order tet_measures gives their values.
    std::vector<CellId> tets;
    for (CellId c : result.mesh.cell_ids())
        if (result.mesh.cell_type[c] == CellType::tet) tets.push_back(c);
    std::vector<std::size_t> order(tets.size());
    std::iota(order.begin(), order.end(), 0);
    const std::size_t n = std::min(worst, order.size());
    const auto& d = rep.dihedral_after;
    std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(n), order.end(),
                      [&](std::size_t a, std::size_t b) { return d[a] < d[b] || (d[a] == d[b] && a < b); });
    for (std::size_t k = 0; k < n; ++k) {
        HtmlReport::Tet t;
        t.min_dihedral = d[order[k]];
        const auto nodes = result.mesh.cell_nodes[tets[order[k]]];
        for (std::size_t i = 0; i < 4; ++i) t.corners[i] = result.mesh.points[nodes[i]];
        rep.worst.push_back(t);
    }
    return rep;
}

}  // namespace meshbrep::cli
