// `meshbrep extract INPUT`: reads any supported mesh, builds and verifies its BRep (paper §3-9),
// writes the BRep JSON and prints a short summary; a verifier failure is an error.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/features.hpp"
#include "cli/pictures.hpp"
#include "cli/memory.hpp"
#include "cli/usage.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/interfaces.hpp"
#include "meshbrep/json.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/view.hpp"
#include "meshbrep/write_brep.hpp"
#include "util/stopwatch.hpp"

namespace meshbrep::cli {

void add_extract_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("extract", "Build the BRep of a mesh (TV, TE, TL, TF, TS, TR), verify it and write it");
    struct Args {
        std::string input, json, msh, vtu, interfaces, features_from, png, html, view = "iso";
        bool binary = false, vtu_volume = false;
        ReadOptions read;
        ExtractOptions extract;
        bool timings = false;
        std::string order = "auto";
    };
    auto args = std::make_shared<Args>();
    cmd->footer("Examples:\n"
                "  meshbrep extract part.stl --json part.json --vtu part.vtu   BRep for programs and ParaView\n"
                "  meshbrep extract model.msh --interfaces contact.stl         the surfaces between materials\n"
                "  meshbrep extract model.msh --png model.png --html model.html   a picture and a 3D viewer\n"
                "  meshbrep extract deformed.msh --features-from undeformed.msh --msh brep.msh");
    cmd->add_option("INPUT", args->input, "mesh file (any supported format, optionally .gz)")->required();
    cmd->add_option("--json", args->json, "write the BRep as JSON to this file");
    cmd->add_option("--msh", args->msh, "write Gmsh MSH 4.1 whose entities are the BRep (points = TV, curves = TE, "
                                        "surfaces = TF, volumes = TR), the mesh classified on them");
    cmd->add_flag("--binary", args->binary, "with --msh: binary MSH instead of ASCII");
    cmd->add_option("--vtu", args->vtu, "write VTU for ParaView: triangles with face/front_region/back_region/shell, "
                                        "TEs as lines with edge, point data vertex");
    cmd->add_flag("--vtu-volume", args->vtu_volume, "with --vtu: also the volume cells with their region");
    cmd->add_option("--interfaces", args->interfaces,
                    "write only the surfaces between regions, a group per pair of region tags named 'A|B' (A < B), "
                    "each triangle's normal pointing into B: .stl (a solid per pair), .obj (a group per pair), .vtu "
                    "(cell data pair, face, back_tag, front_tag) or .msh (MSH 2.2, a physical surface per pair)")
        ->check([](const std::string& path) {
            return is_interfaces_output(path) ? std::string()
                                              : "no surface writer for '" + path + "' (use .stl, .obj, .vtu or .msh)";
        });
    add_png_options(cmd, args->png, args->view, "the BRep");
    cmd->add_option("--html", args->html, "write one self-contained HTML page (no network) with a WebGL viewer of the "
                                          "BRep: orbit, pan, zoom, toggles per region/shell/surface tag, click a face "
                                          "for its TF, tags, area and loops; the summary box and the shell checks");
    cmd->add_option("--crease", args->extract.crease_deg,
                    "a manifold mesh edge is a crease (bounds faces) when its triangles' normals differ by more "
                    "than this angle, degrees 0..180 (default 30)");
    cmd->add_option("--corner", args->extract.corner_deg,
                    "where two feature edges meet, a corner (TV) when the turning angle exceeds this, degrees "
                    "0..180 (default 45)");
    cmd->add_option("--threads", args->extract.threads,
                    "threads for reading (ASCII MSH) and the BRep stages (default 0: every core); the result is the same for any count")
        ->check(CLI::Range(0u, 1024u));
    cmd->add_option("--format", args->read.format, "force the input format instead of guessing it");
    cmd->add_option("--weld-tolerance", args->extract.weld.tolerance,
                    "polygon input: merge vertices closer than this fraction of the bounding-box diagonal (default 0: exact)");
    add_order_option(cmd, args->order);
    cmd->add_flag("--timings", args->timings, "print the time of each stage");
    add_features_option(cmd, args->features_from);
    cmd->callback([args] {
        args->extract.order = triangle_order(args->order);
        const auto& o = args->extract;
        if (!(o.crease_deg >= 0 && o.crease_deg <= 180))
            throw CLI::ValidationError("--crease", "must be an angle in degrees from 0 to 180, got " + std::to_string(o.crease_deg));
        if (!(o.corner_deg >= 0 && o.corner_deg <= 180))
            throw CLI::ValidationError("--corner", "must be an angle in degrees from 0 to 180, got " + std::to_string(o.corner_deg));
        if (!(o.weld.tolerance >= 0))
            throw CLI::ValidationError("--weld-tolerance", "must be a non-negative fraction of the bounding-box diagonal");

        args->read.threads = args->extract.threads;
        progress("reading " + args->input);
        MeshInput in = read_input(args->input, args->read);
        progress("building the BRep");
        lend_features(args->features_from, args->input, in, args->read, o);
        ExtractResult result;
        try {
            result = in.is_volume() ? extract_volume(std::get<VolumeMesh>(in.mesh), o)
                                    : extract_soup(std::move(std::get<PolygonSoup>(in.mesh)), o);  // frees its points
        } catch (const InvalidInput& e) {
            throw InvalidInput(args->input + ": " + e.what());  // name the file (DESIGN.md)
        }
        progress("writing");
        result.timings.insert(result.timings.begin(), StageTime{"read", in.report.seconds});
        std::vector<std::string> notes = in.report.notes;
        notes.insert(notes.end(), result.notes.begin(), result.notes.end());
        if (!args->json.empty()) {
            const Stopwatch watch;
            write_brep_json(args->json, result.brep,
                            {.crease_deg = o.crease_deg, .corner_deg = o.corner_deg, .notes = notes,
                             .triangle_polygon = in.is_volume() ? nullptr : &result.triangle_polygon, .order = result.order,
                             .features = result.features});
            result.timings.push_back({"write", watch.seconds()});
        }
        if (!args->msh.empty() || !args->vtu.empty()) {
            const Stopwatch watch;
            VolumeCells cells;
            if (in.is_volume() && (!args->msh.empty() || args->vtu_volume)) {
                cells.mesh = &std::get<VolumeMesh>(in.mesh);
                cells.cell_region = result.cell_region;
            }
            const VolumeCells* volume = cells.mesh ? &cells : nullptr;
            if (!args->msh.empty()) {
                MshOptions msh_options;
                msh_options.binary = args->binary;
                msh_options.volume = volume;
                for (auto& n : write_msh(args->msh, result.brep, msh_options)) notes.push_back(n);
            }
            if (args->vtu_volume && !volume) notes.push_back("--vtu-volume: the input has no volume cells");
            if (!args->vtu.empty()) write_vtu(args->vtu, result.brep, {.volume = args->vtu_volume ? volume : nullptr});
            result.timings.push_back({"outputs", watch.seconds()});
        }

        if (!args->png.empty()) {
            const Stopwatch watch;
            write_png(args->png, render_brep(result.brep, {.view = args->view}));
            result.timings.push_back({"png", watch.seconds()});
        }
        if (!args->html.empty()) {
            const Stopwatch watch;
            write_brep_html(args->html, result.brep, {.title = file_title(args->input), .notes = notes});
            result.timings.push_back({"html", watch.seconds()});
        }
        const Brep& b = result.brep;
        const std::vector<InterfacePair> pairs = interface_pairs(b);
        if (!args->interfaces.empty()) {
            const Stopwatch watch;
            write_interfaces(args->interfaces, b, pairs);
            if (pairs.empty()) notes.push_back("--interfaces: no TF has a region on both sides; " + args->interfaces + " holds none");
            result.timings.push_back({"interfaces", watch.seconds()});
        }
        progress_done();
        const Summary s = summary(b);
        const bool quiet = verbosity() == Verbosity::quiet;
        if (!quiet) {
            std::cout << "file: " << in.report.path << " (" << in.report.format << ")\n";
            std::cout << "mesh: " << b.mesh.num_vertices() << " vertices, " << b.mesh_edges.size() << " edges, "
                      << b.mesh.num_triangles() << " triangles\n";
            std::cout << "brep: " << s.tv << " TV, " << s.te << " TE, " << s.tl << " TL, " << s.tf << " TF, " << s.ts
                      << " TS, " << s.tr << " TR\n";
            std::cout << features_line(result, o) << "\n";
            std::cout << "orientable: " << (b.orientable ? "yes" : "no") << "\n";
            std::cout << "verify: " << (result.verify.ok() ? "ok" : std::to_string(result.verify.problems.size()) + " problems") << "\n";
            constexpr std::size_t kListed = 20;
            for (std::size_t k = 0; k < pairs.size() && k < kListed; ++k)
                std::printf("interface %s: %zu TF, %zu triangles, area %.10g\n", pairs[k].name.c_str(), pairs[k].faces.size(),
                            pairs[k].triangles, pairs[k].area);
            if (pairs.size() > kListed) std::printf("interface ...: %zu pairs more (all of them in --interfaces)\n", pairs.size() - kListed);
        }
        std::cout.flush();
        print_notes(notes);
        if (!quiet && args->json.empty() && args->msh.empty() && args->vtu.empty() && args->interfaces.empty() &&
            args->png.empty() && args->html.empty())
            std::cout << "wrote nothing: give --json F, --msh F, --vtu F, --interfaces F, --png F or --html F to write the BRep\n";
        if (args->timings) {
            double total = 0;
            for (const auto& t : result.timings) {
                std::printf("time %-10s %10.6f s\n", t.stage.c_str(), t.seconds);
                total += t.seconds;
            }
            std::printf("time %-10s %10.6f s\n", "total", total);
        }
        std::cout.flush();
        if (!result.verify.ok()) {
            for (const auto& p : result.verify.problems) std::cerr << "verify: " << p << "\n";
            throw InvalidInput(args->input + ": the BRep fails verification (" + std::to_string(result.verify.problems.size()) +
                               " problems): " + result.verify.problems.front());
        }
    });
}

}  // namespace meshbrep::cli
