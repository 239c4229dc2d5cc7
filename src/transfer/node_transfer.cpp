// Node fields: every new node located once in an old tet of its own regions, then each field
// interpolated there (P1, exact for a field linear in space, extrapolated just outside).
// The nodes in Morton order, each found by a walk from the tet of the last one in the region, else
// the tree; nodes split over the threads.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "transfer/transfer_stages.hpp"
#include "util/huge_pages.hpp"
#include "util/parallel.hpp"

namespace meshbrep::detail {

std::vector<NodeSite> locate_nodes(const Locators& old_tets, const VolumeMesh& new_mesh, unsigned threads,
                                   io::Scratch& scratch) {
    // The region tags of the cells around each node: the one tag of a node inside a region (most of
    // them), and (node, tag) pairs, sorted, for the nodes of several.
    const std::size_t n = new_mesh.points.size();
    std::vector<Tag> only(n, kNoTag);
    std::vector<std::uint8_t> tags(n, 0);  // how many: 0, 1 or 2 (two or more)
    for (CellId c : new_mesh.cell_ids()) {
        const Tag t = new_mesh.cell_tag[c];
        for (MeshVertexId v : new_mesh.cell_nodes[c])
            if (tags[v.value] == 0) tags[v.value] = 1, only[v.value] = t;
            else if (tags[v.value] == 1 && only[v.value] != t) tags[v.value] = 2;
    }
    std::vector<std::pair<std::uint32_t, Tag>> several;
    for (CellId c : new_mesh.cell_ids())
        for (MeshVertexId v : new_mesh.cell_nodes[c])
            if (tags[v.value] == 2) several.emplace_back(v.value, new_mesh.cell_tag[c]);
    std::sort(several.begin(), several.end());
    several.erase(std::unique(several.begin(), several.end()), several.end());
    std::vector<Tag> every;
    for (const auto& [tag, locator] : old_tets) every.push_back(tag);

    std::vector<NodeSite> sites;
    io::resize_whole_huge(sites, n);  // on huge pages: most of this stage's fresh memory
    const std::vector<std::uint32_t> order =
        morton_order(n, [&](std::size_t v) { return new_mesh.points[MeshVertexId(std::uint32_t(v))]; }, threads, scratch);
    for_chunks(thread_count(threads), n, 1024, [&](unsigned, std::size_t begin, std::size_t end) {
        std::vector<Tag> mine;
        std::map<Tag, std::uint32_t> last;  // per region, the tet the last node was found in: a walk's start
        for (std::size_t pos = begin; pos < end; ++pos) {
            const std::size_t v = order[pos];
            if (tags[v] == 0) {
                mine = every;
            } else if (tags[v] == 1) {
                mine.assign(1, only[v]);
            } else {
                mine.clear();
                for (auto i = std::lower_bound(several.begin(), several.end(), std::pair{std::uint32_t(v), kNoTag});
                     i != several.end() && i->first == v; ++i)
                    mine.push_back(i->second);
            }
            NodeSite best;
            best.at.distance = std::numeric_limits<double>::infinity();
            for (Tag t : mine) {
                const auto it = old_tets.find(t);
                if (it == old_tets.end()) continue;  // checked by the caller
                const auto hint = last.try_emplace(t, UINT32_MAX).first;
                const Located at = it->second.locate(new_mesh.points[MeshVertexId(std::uint32_t(v))], hint->second);
                if (at.distance == 0) hint->second = at.tet;
                if (at.tet != UINT32_MAX && at.distance < best.at.distance) best = {t, at};
                if (best.at.distance == 0) break;
            }
            sites[v] = best;
        }
    });
    return sites;
}

MeshField interpolate_nodes(const Locators& old_tets, const std::vector<NodeSite>& sites, const MeshField& old,
                            bool integer, unsigned threads) {
    const int k = old.components;
    MeshField out{k, io::big_vector(sites.size() * std::size_t(k), std::numeric_limits<double>::quiet_NaN())};
    for_chunks(threads, sites.size(), 4096, [&](unsigned, std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) {
            const NodeSite& s = sites[v];
            if (s.at.tet == UINT32_MAX) continue;
            const TetLocator& loc = old_tets.at(s.region);
            const std::array<MeshVertexId, 4> corners{loc.node(s.at.tet, 0), loc.node(s.at.tet, 1), loc.node(s.at.tet, 2),
                                                      loc.node(s.at.tet, 3)};
            if (integer) {
                const int i = int(std::max_element(s.at.bary.begin(), s.at.bary.end()) - s.at.bary.begin());
                for (int c = 0; c < k; ++c) out.values[v * k + c] = old.values[std::size_t(corners[i].value) * k + c];
                continue;
            }
            for (int c = 0; c < k; ++c) {
                double sum = 0;
                for (int i = 0; i < 4; ++i) sum += s.at.bary[i] * old.values[std::size_t(corners[i].value) * k + c];
                out.values[v * k + c] = sum;  // NaN when a corner has none
            }
        }
    });
    return out;
}

}  // namespace meshbrep::detail
