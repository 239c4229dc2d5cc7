// TetGen PLC files from a Plc: `.poly` (nodes inline) or `.smesh` + `.node`, with facet markers
// (TF + 1), holes and the region list (seed, attribute, max volume) as TetGen's reader expects. O(PLC).
#include <string>
#include <vector>

#include "io/read/file_bytes.hpp"
#include "io/write/text_out.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/write.hpp"

namespace meshbrep {

void write_poly(const std::string& path, const Plc& plc) {
    const std::string ext = io::extension_of(path);
    if (ext != "poly" && ext != "smesh") throw IoError(path, 0, "a TetGen PLC file ends in .poly or .smesh");
    // Only the points the facets use, in first-use order (as remesh hands them to TetGen).
    std::vector<std::uint32_t> local(plc.points.size(), UINT32_MAX);
    std::vector<MeshVertexId> used;
    for (const auto& f : plc.facets)
        for (MeshVertexId v : f)
            if (local[v.value] == UINT32_MAX) local[v.value] = std::uint32_t(used.size()), used.push_back(v);
    auto write_nodes = [&](io::TextOut& o) {
        o << used.size() << " 3 0 0\n";
        for (std::size_t i = 0; i < used.size(); ++i) {
            const Point& p = plc.points[used[i]];
            o << i + 1 << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
        }
    };
    io::TextOut o(path);
    o << "# TetGen PLC written by meshbrep: facet marker = TF index + 1, region attribute = region tag\n";
    o << "# Part 1 - nodes\n";
    if (ext == "poly") {
        write_nodes(o);
    } else {
        o << "0 3 0 0\n";
        const std::string node = path.substr(0, path.size() - ext.size()) + "node";
        io::TextOut n(node);
        write_nodes(n);
        n.save();
    }
    o << "# Part 2 - facets\n" << plc.facets.size() << " 1\n";
    for (std::size_t i = 0; i < plc.facets.size(); ++i) {
        const auto& f = plc.facets[i];
        if (ext == "poly") {
            o << "1 0 " << plc.facet_marker[i] << "\n3 " << local[f[0].value] + 1 << ' ' << local[f[1].value] + 1
              << ' ' << local[f[2].value] + 1 << '\n';
        } else {
            o << "3 " << local[f[0].value] + 1 << ' ' << local[f[1].value] + 1 << ' ' << local[f[2].value] + 1 << ' '
              << plc.facet_marker[i] << '\n';
        }
    }
    o << "# Part 3 - holes\n" << plc.holes.size() << '\n';
    for (std::size_t i = 0; i < plc.holes.size(); ++i)
        o << i + 1 << ' ' << plc.holes[i][0] << ' ' << plc.holes[i][1] << ' ' << plc.holes[i][2] << '\n';
    o << "# Part 4 - regions: seed x y z, attribute, max volume (-1: none)\n" << plc.regions.size() << '\n';
    for (std::size_t i = 0; i < plc.regions.size(); ++i) {
        const auto& r = plc.regions[i];
        o << i + 1 << ' ' << r.seed[0] << ' ' << r.seed[1] << ' ' << r.seed[2] << ' ' << r.attribute << ' '
          << (r.max_volume > 0 ? r.max_volume : -1.0) << '\n';
    }
    o.save();
}

}  // namespace meshbrep
