// `meshbrep info INPUT`: what was read (format, counts per element type, regions and surface tags
// with names, fields, bounding box), for surfaces what welding/triangulation dropped and why, and timings.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <string>

#include "cli/brep_report.hpp"
#include "cli/commands.hpp"
#include "cli/features.hpp"
#include "cli/memory.hpp"
#include "util/parallel.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/surface_from_soup.hpp"
#include "util/stopwatch.hpp"

namespace meshbrep::cli {

namespace {

std::string tag_label(Tag t, const std::map<Tag, std::string>& names) {
    if (t == kNoTag) return "(none)";
    std::string s = std::to_string(t);
    auto it = names.find(t);
    if (it != names.end() && !it->second.empty())
        s += " \"" + (it->second.size() > 60 ? it->second.substr(0, 60) + "..." : it->second) + "\"";
    return s;
}

// Prints "TITLE" and one line per tag with its count.
void print_tag_counts(const char* title, const std::map<Tag, std::uint64_t>& counts,
                      const std::map<Tag, std::string>& names) {
    std::cout << title << ":\n";
    for (const auto& [t, n] : counts) std::cout << "  " << tag_label(t, names) << ": " << n << "\n";
}

template <class Points>
void print_bounding_box(const Points& points) {
    if (points.empty()) return;
    Point lo = *points.begin(), hi = lo;
    for (const auto& p : points)
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    std::printf("bounding box: [%.9g, %.9g, %.9g] - [%.9g, %.9g, %.9g] (diagonal %.9g)\n", lo[0], lo[1], lo[2],
                hi[0], hi[1], hi[2], std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
}

void print_read_report(const ReadReport& r) {
    std::cout << "file: " << r.path << "\nformat: " << r.format << " (" << r.bytes << " bytes)\n";
    std::cout << "elements as read:\n";
    for (const auto& [type, n] : r.elements) std::cout << "  " << type << ": " << n << "\n";
    for (const auto& note : r.notes) std::cout << "note: " << note << "\n";
    std::printf("read: %.3f s (%.1f MB/s)\n", r.seconds, r.seconds > 0 ? r.bytes / r.seconds / 1e6 : 0.0);
}

void print_soup_report(const SoupResult& s, double seconds) {
    const SoupReport& r = s.report;
    std::cout << "surface: " << s.mesh.num_vertices() << " vertices, " << s.mesh.num_triangles() << " triangles\n";
    std::cout << "polygon soup -> surface:\n"
              << "  input: " << r.input_points << " points, " << r.input_polygons << " polygons\n"
              << "  welded (merged into an equal point): " << r.welded_points << " points\n"
              << "  unused (referenced by no triangle, removed): " << r.unused_points << " points\n"
              << "  degenerate (repeated corner or zero area, dropped): " << r.degenerate_dropped << " triangles\n"
              << "  duplicate (same three vertices as an earlier one, merged): " << r.duplicate_merged
              << " triangles\n";
    if (r.nonsimple_polygons) {
        std::cout << "  not simple in their plane (triangulated as a fan): " << r.nonsimple_polygons << " polygons:";
        for (std::size_t i = 0; i < r.nonsimple_polygon_ids.size() && i < 10; ++i)
            std::cout << " " << r.nonsimple_polygon_ids[i].value;
        std::cout << (r.nonsimple_polygon_ids.size() > 10 ? " ...\n" : "\n");
    }
    std::printf("  time: %.3f s\n", seconds);
    if (s.mesh.has_surface_tags()) {
        std::map<Tag, std::uint64_t> counts;
        for (Tag t : s.mesh.surface_tag) ++counts[t];
        print_tag_counts("triangles per surface tag", counts, s.mesh.tag_names);
    }
    print_bounding_box(s.mesh.points);
}

// One line per field: name, on nodes or cells, components, the values given (not NaN) of how
// many, and their range.
void print_fields(const char* on, const std::map<std::string, MeshField>& fields) {
    for (const auto& [name, f] : fields) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        std::uint64_t given = 0;
        for (double x : f.values)
            if (!std::isnan(x)) lo = std::min(lo, x), hi = std::max(hi, x), ++given;
        std::cout << "  " << name << ": per " << on << ", " << f.components << " component" << (f.components == 1 ? "" : "s")
                  << ", " << given << " of " << f.values.size() << " values given";
        if (given) std::printf(", min %.9g, max %.9g", lo, hi);
        std::cout << "\n";
    }
}

void print_volume_summary(const VolumeMesh& v) {
    std::cout << "nodes: " << v.points.size() << "\n";
    std::map<std::string, std::uint64_t> per_type;
    for (CellType t : v.cell_type) ++per_type[cell_type_name(t)];
    std::cout << "cells: " << v.num_cells() << "\n";
    for (const auto& [t, n] : per_type) std::cout << "  " << t << ": " << n << "\n";
    std::map<Tag, std::uint64_t> regions;
    for (Tag t : v.cell_tag) ++regions[t];
    print_tag_counts("cells per region tag", regions, v.region_names);
    if (v.num_facets()) {
        std::map<Tag, std::uint64_t> facets;
        for (Tag t : v.facet_tag) ++facets[t];
        print_tag_counts("surface elements per tag", facets, v.surface_names);
    }
    if (!v.node_fields.empty() || !v.cell_fields.empty()) {
        std::cout << "fields:\n";
        print_fields("node", v.node_fields);
        print_fields("cell", v.cell_fields);
    }
    print_bounding_box(v.points);
}

}  // namespace

void add_info_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("info", "Summarise a mesh file: format, counts, bounding box, what was dropped");
    struct Args {
        std::string input, features_from;
        ReadOptions read;
        WeldOptions weld;
        ExtractOptions extract;
    };
    auto args = std::make_shared<Args>();
    cmd->footer("Examples:\n"
                "  meshbrep info part.stl               what was read, welded and dropped; the BRep summary\n"
                "  meshbrep info model.vtu --region-array material");
    cmd->add_option("INPUT", args->input, "mesh file (any supported format, optionally .gz)")->required();
    cmd->add_option("--format", args->read.format, "force the input format instead of guessing it");
    cmd->add_option("--region-array", args->read.region_array, "VTK/VTU cell-data array holding the region tag");
    cmd->add_option("--weld-tolerance", args->weld.tolerance,
                    "weld surface vertices closer than this fraction of the bounding-box diagonal (0: exact)")
        ->check(CLI::Range(0.0, 0.5));
    cmd->add_option("--crease", args->extract.crease_deg, "crease angle of the BRep summary, degrees (default 30)")
        ->check(CLI::Range(0.0, 180.0));
    cmd->add_option("--corner", args->extract.corner_deg, "corner angle of the BRep summary, degrees (default 45)")
        ->check(CLI::Range(0.0, 180.0));
    cmd->add_option("--threads", args->extract.threads,
                    "threads for reading (ASCII MSH), the weld and the BRep summary (default 0: every core); the report is the same for any count")
        ->check(CLI::Range(0u, 1024u));
    add_features_option(cmd, args->features_from);
    cmd->callback([args] {
        args->weld.threads = detail::thread_count(args->extract.threads);
        args->extract.input_name = args->input;
        args->read.threads = args->extract.threads;
        MeshInput in = read_input(args->input, args->read);
        lend_features(args->features_from, args->input, in, args->read, args->extract);
        print_read_report(in.report);
        if (const auto* soup = std::get_if<PolygonSoup>(&in.mesh)) {
            const Stopwatch watch;
            SoupResult s = surface_from_soup(*soup, args->weld);
            double dt = watch.seconds();
            print_soup_report(s, dt);
        } else {
            print_volume_summary(std::get<VolumeMesh>(in.mesh));
        }
        args->extract.weld = args->weld;
        report_brep(std::cout, in, args->extract);  // the paper's summary box (§10.4)
    });
}

}  // namespace meshbrep::cli
