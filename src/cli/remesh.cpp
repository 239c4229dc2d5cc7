// `meshbrep remesh INPUT -o OUTPUT`: read, extract the BRep, hand it to TetGen, verify, write;
// prints a report (regions, quality, checks, timings). Fails (exit 1) when a check fails.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/memory.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/remesh.hpp"
#include "meshbrep/write.hpp"
#include "util/stopwatch.hpp"

namespace meshbrep::cli {
namespace {

std::vector<Tag> parse_tags(const std::string& what, const std::string& list) {
    std::vector<Tag> out;
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ',')) {
        if (item.empty()) continue;
        try {
            std::size_t used = 0;
            const long v = std::stol(item, &used);
            if (used != item.size()) throw std::invalid_argument(item);
            out.push_back(Tag(v));
        } catch (const std::exception&) {
            throw InvalidInput(what + ": not a region tag: '" + item + "'");
        }
    }
    return out;
}

std::pair<Tag, double> parse_region_volume(const std::string& s) {
    const auto eq = s.find('=');
    try {
        if (eq == std::string::npos) throw std::invalid_argument(s);
        std::size_t u1 = 0, u2 = 0;
        const long tag = std::stol(s.substr(0, eq), &u1);
        const double v = std::stod(s.substr(eq + 1), &u2);
        if (u1 != eq || u2 != s.size() - eq - 1 || !(v > 0)) throw std::invalid_argument(s);
        return {Tag(tag), v};
    } catch (const std::exception&) {
        throw InvalidInput("--region-max-volume: expected TAG=VOLUME with VOLUME > 0, got '" + s + "'");
    }
}

}  // namespace

void add_remesh_command(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "remesh", "Extract the BRep and hand it to TetGen: tets with the region tags, boundary and interface "
                  "triangles marked with their TF (physical surface = TF id + 1)");
    struct Args {
        std::string input, output, poly, only, skip, tetgen, msh_version = "4.1";
        std::vector<std::string> region_volumes;
        bool refine_surface = false, no_check = false;
        double quality = 0, max_volume = 0;
        ExtractOptions extract;
        ReadOptions read;
        std::string order = "auto";
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("INPUT", args->input, "volume mesh with region tags, or a closed surface")->required();
    cmd->add_option("-o,--output", args->output,
                    "output mesh: .msh (MSH 4.1, or --msh-version 2.2), .mesh (Medit), .vtu, .node/.ele/.face (TetGen)");
    cmd->add_option("--msh-version", args->msh_version, "MSH version of a .msh output: 4.1 (default) or 2.2")
        ->check(CLI::IsMember({"4.1", "2.2"}));
    cmd->add_flag("--refine-surface", args->refine_surface,
                  "let TetGen refine the boundary triangulation (default: keep it exactly, TetGen -Y)");
    cmd->add_option("--quality", args->quality, "radius-edge ratio bound for the tets (TetGen -q), e.g. 1.5");
    cmd->add_option("--max-volume", args->max_volume, "maximum tet volume (TetGen -a)");
    cmd->add_option("--region-max-volume", args->region_volumes, "TAG=V: maximum tet volume in the regions with this tag");
    cmd->add_option("--only-regions", args->only, "mesh only the regions with these tags (T,T,...)");
    cmd->add_option("--skip-regions", args->skip, "leave the regions with these tags out (T,T,...)");
    cmd->add_option("--tetgen", args->tetgen, "extra raw TetGen switches, e.g. O3T1e-10");
    cmd->add_option("--crease", args->extract.crease_deg, "crease angle in degrees (default 30)");
    cmd->add_option("--corner", args->extract.corner_deg, "corner angle in degrees (default 45)");
    cmd->add_option("--poly", args->poly, "also write the PLC handed to TetGen (.poly or .smesh)");
    cmd->add_option("--threads", args->extract.threads,
                    "threads for reading (ASCII MSH) and the BRep stages (default 0: every core); the result is the same for any count")
        ->check(CLI::Range(0u, 1024u));
    cmd->add_option("--format", args->read.format, "force the input format instead of guessing it");
    add_order_option(cmd, args->order);
    cmd->add_flag("--no-check", args->no_check, "skip the PLC checks before TetGen (self-intersections, ...)");
    cmd->callback([args] {
        args->extract.order = triangle_order(args->order);
        const Args& a = *args;
        if (a.output.empty() && a.poly.empty()) throw InvalidInput("remesh: give -o OUTPUT (or --poly F)");
        if (!a.output.empty() && !is_volume_output(a.output))
            throw InvalidInput(a.output + ": unknown output format (use .msh, .mesh, .vtu or .node/.ele/.face)");
        RemeshOptions o;
        o.refine_surface = a.refine_surface;
        o.quality = a.quality;
        o.tetgen = a.tetgen;
        o.check = !a.no_check;
        o.plc.max_volume = a.max_volume;
        o.plc.only_regions = parse_tags("--only-regions", a.only);
        o.plc.skip_regions = parse_tags("--skip-regions", a.skip);
        for (const auto& s : a.region_volumes) o.plc.region_max_volume.push_back(parse_region_volume(s));
        if (a.max_volume < 0) throw InvalidInput("--max-volume must be positive");

        Stopwatch watch;
        ReadOptions read = a.read;
        read.threads = a.extract.threads;
        MeshInput in = read_input(a.input, read);
        const double t_read = watch.lap();
        std::map<Tag, std::string> region_names;
        ExtractResult ex;
        if (in.is_volume()) {
            const auto& vm = std::get<VolumeMesh>(in.mesh);
            region_names = vm.region_names;
            ex = extract_volume(vm, a.extract);
        } else {
            ex = extract_soup(std::get<PolygonSoup>(in.mesh), a.extract);
        }
        const double t_extract = watch.lap();
        const Brep& b = ex.brep;
        std::printf("input: %s (%s), read %.3f s\n", in.report.path.c_str(), in.report.format.c_str(), t_read);
        std::printf("brep: %zu TV, %zu TE, %zu TL, %zu TF, %zu TS, %zu TR (extract %.3f s)\n", b.num_vertices(),
                    b.num_edges(), b.num_loops(), b.num_faces(), b.num_shells(), b.num_regions(), t_extract);
        for (const auto& n : ex.notes) std::printf("note: %s\n", n.c_str());
        if (!ex.verify.ok())
            throw InvalidInput(a.input + ": the BRep fails verification: " + ex.verify.problems.front());

        RemeshResult r;
        try {
            if (!a.poly.empty()) {
                write_poly(a.poly, build_plc(b, o.plc));
                std::printf("poly: %s\n", a.poly.c_str());
                if (a.output.empty()) return;
            }
            // The output is written while remesh verifies the mesh (on a second thread).
            o.with_mesh = [&](VolumeMesh& m) {
                m.region_names = region_names;
                WriteOptions w;
                w.msh_version = a.msh_version;
                write_volume_mesh(a.output, m, w);
            };
            r = remesh(b, o);
        } catch (const InvalidInput& e) {
            throw InvalidInput(a.input + ": " + e.what());
        }
        const RemeshReport& rep = r.report;
        const double t_write = rep.timings.seconds_with_mesh, cpu_write = rep.timings.cpu_with_mesh;

        std::printf("plc: %zu facets, %zu regions\n", rep.plc_facets, rep.regions.size());
        std::printf("tetgen: -%s, %.3f s in TetGen (%.3f s with the child process and transfer)\n",
                    rep.switches.c_str(), rep.timings.seconds_tetgen, rep.timings.seconds_tetgen_total);
        std::printf("output: %s: %zu points, %zu tets, %zu triangles (write %.3f s)\n", a.output.c_str(), rep.points,
                    rep.tets, rep.triangles, t_write);
        std::printf("%8s %10s %10s %16s %16s\n", "region", "tag", "tets", "volume", "brep volume");
        for (const auto& rr : rep.regions)
            std::printf("%8u %10g %10zu %16.10g %16.10g\n", rr.region.value, rr.attribute, rr.tets, rr.volume,
                        rr.brep_volume);
        std::printf("quality: radius-edge min %.3f median %.3f max %.3f; dihedral min %.2f max %.2f deg\n",
                    rep.min_radius_edge, rep.median_radius_edge, rep.max_radius_edge, rep.min_dihedral,
                    rep.max_dihedral);
        for (const auto& c : rep.checks) std::printf("check: %s: ok\n", c.c_str());
        // The write runs beside the verification: "verify" is their joint wall time.
        const double around = rep.timings.seconds_plc + rep.timings.seconds_check + (rep.timings.seconds_tetgen_total - rep.timings.seconds_tetgen) +
                              rep.timings.seconds_verify;
        std::printf("time: plc %.3f s, checks %.3f s (and %.3f s beside TetGen), transfer %.3f s, verify %.3f s, "
                    "write %.3f s (beside verify): %.3f s around TetGen's %.3f s (%.1f%%); read %.3f s, extract %.3f s\n",
                    rep.timings.seconds_plc, rep.timings.seconds_check, rep.timings.seconds_check_beside, rep.timings.seconds_tetgen_total - rep.timings.seconds_tetgen,
                    rep.timings.seconds_verify, t_write, around, rep.timings.seconds_tetgen,
                    rep.timings.seconds_tetgen > 0 ? 100 * around / rep.timings.seconds_tetgen : 0.0, t_read, t_extract);
        const double cpu_around = rep.timings.cpu_around;  // includes the write's thread
        std::printf("cpu: TetGen %.3f s; meshbrep around it %.3f s (%.1f%%: plc %.3f, checks %.3f, transfer %.3f, "
                    "verify %.3f, write %.3f)\n",
                    rep.timings.cpu_tetgen, cpu_around, rep.timings.cpu_tetgen > 0 ? 100 * cpu_around / rep.timings.cpu_tetgen : 0.0,
                    rep.timings.cpu_plc, rep.timings.cpu_check, rep.timings.cpu_transfer, rep.timings.cpu_verify - cpu_write, cpu_write);
        for (const auto& n : rep.notes) std::printf("note: %s\n", n.c_str());
        if (!rep.ok()) {
            std::string all;
            for (const auto& p : rep.problems) all += (all.empty() ? "" : "; ") + p;
            throw InvalidInput(a.output + ": remesh verification failed: " + all);
        }
    });
}

}  // namespace meshbrep::cli
