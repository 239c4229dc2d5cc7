// The summary box of paper §10.4 for `meshbrep info` (ids as in the BRep JSON, from 0; a TF used
// reversed by its shell is listed as -id). O(size of the BRep).
#include "cli/brep_report.hpp"

#include <cstdio>
#include <string>

#include "meshbrep/shell_checks.hpp"

namespace meshbrep::cli {
namespace {

constexpr std::size_t kMaxListed = 200;  // TFs listed per shell

std::string number(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

}  // namespace

void write_brep_report(std::ostream& out, const std::string& name, const ExtractResult& result,
                       const ExtractOptions& options) {
    const Brep& b = result.brep;
    const Summary s = summary(b);
    out << "TOPOLOGICAL DATA STRUCTURE for " << name << ":\n";
    out << "Totals: #tv " << s.tv << ", #te " << s.te << ", #tl " << s.tl << ", #tf " << s.tf << ", #ts " << s.ts
        << ", #tr " << s.tr << "\n";
    out << "Limits: crease angle = " << number(options.crease_deg) << ", corner angle = " << number(options.corner_deg)
        << "\n";
    if (result.features != "angles") out << "Features: from " << result.features << " (not from the angles)\n";
    out << (b.orientable ? "Mesh is orientable\n" : "Mesh is not orientable\n");
    out << "Mesh: " << b.mesh.num_vertices() << " MV, " << b.mesh_edges.size() << " ME, " << b.mesh.num_triangles()
        << " MF\n";
    for (std::uint32_t r = 0; r < b.num_regions(); ++r) {
        const RegionId region(r);
        out << "TR " << r << ": tag ";
        if (b.region_tag[region] == kNoTag) out << "none";
        else out << b.region_tag[region];
        if (r < b.region_volume.size()) {
            out << ", volume " << number(b.region_volume[region]);
            out << " (from its shells " << number(region_volume_from_shells(b, region)) << ")";
        }
        out << ", TS (";
        bool first = true;
        for (ShellId sh : b.region_shells[region]) {
            out << (first ? "" : " ") << sh.value;
            first = false;
        }
        out << ")\n";
    }
    for (std::uint32_t i = 0; i < b.num_shells(); ++i) {
        const ShellId sh(i);
        out << "TS " << i;
        if (b.shell_region[sh].valid()) out << " (bounds TR " << b.shell_region[sh].value << ")";
        else out << " (bounds no region)";
        out << "\n";
        if (i < b.shell_checks.size()) {
            const ShellCheck& c = b.shell_checks[sh];
            out << (c.closed ? "TS is closed.\n" : "TS is open (a TF is used by it twice).\n");
            out << "Components: " << c.components << (c.orientable ? ", orientable" : ", not orientable") << "\n";
            out << "Euler characteristic, chi: " << c.euler << " (" << c.mesh_vertices << " MV - " << c.mesh_edges
                << " ME + " << c.mesh_faces << " MF)\n";
            out << "Boundary cycles, b: " << c.boundary_loops << "\n";
            out << "Genus [= (2 - chi - b) / 2]: ";
            if (c.genus) out << *c.genus << "\n";
            else if (c.components != 1) out << "undefined (not one component)\n";
            else if (!c.orientable) out << "undefined (not orientable)\n";
            else out << "undefined (2 - chi - b = " << 2 - c.euler - c.boundary_loops
                     << " is odd or negative: not a manifold, e.g. a pinched vertex)\n";
        }
        out << "TF: (";
        auto uses = b.shell_uses[sh];
        for (std::size_t k = 0; k < uses.size() && k < kMaxListed; ++k)
            out << (k ? " " : "") << (uses[k].reversed ? "-" : "") << uses[k].face.value;
        if (uses.size() > kMaxListed) out << " ...";
        out << ")\n";
    }
    if (result.verify.ok()) out << "Verified: ok\n";
    else {
        out << "Verified: " << result.verify.problems.size() << " problems\n";
        for (const auto& p : result.verify.problems) out << "  " << p << "\n";
    }
    for (const auto& n : result.notes) out << "note: " << n << "\n";
}

}  // namespace meshbrep::cli
