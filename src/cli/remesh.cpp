// `meshbrep remesh INPUT -o OUTPUT`: read, extract the BRep, hand it to TetGen, verify, carry the
// input's fields over, write; prints a report (regions, quality, fields, checks, timings). Fails
// (exit 1) when a check fails, and then leaves no output: the files are written under temporary
// names and renamed once verified.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/features.hpp"
#include "cli/field_transfer.hpp"
#include "cli/memory.hpp"
#include "cli/pictures.hpp"
#include "cli/sizing.hpp"
#include "cli/usage.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/api.hpp"
#include "meshbrep/remesh.hpp"
#include "meshbrep/resurface.hpp"
#include "util/number_text.hpp"
#include "meshbrep/surface_remesh.hpp"
#include "meshbrep/transfer.hpp"
#include "meshbrep/view.hpp"
#include "meshbrep/write.hpp"
#include "util/stopwatch.hpp"
#include "io/read/file_bytes.hpp"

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
            throw CLI::ValidationError(what, "not a region tag: '" + item + "'");
        }
    }
    return out;
}

// The outputs, written under temporary names beside their own (so that the rename stays in one
// file system) and renamed to theirs only once the mesh has passed its verification (commit).
// Whatever is not committed is removed, so a failed run leaves nothing under the output names. A
// path that exists and is not a regular file (a FIFO, /dev/stdout) is written directly.
class StagedOutputs {
public:
    StagedOutputs() = default;
    StagedOutputs(const StagedOutputs&) = delete;
    StagedOutputs& operator=(const StagedOutputs&) = delete;
    ~StagedOutputs() {
        for (const auto& f : files_) ::unlink(f.first.c_str());
    }

    // The name to write PATH under. TetGen's .node/.ele/.face (one name writes all three) and a
    // .smesh (with its .node) stage their companions too.
    std::string stage(const std::string& path) {
        struct stat st;
        if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return path;
        const std::size_t slash = path.find_last_of('/');
        const std::size_t start = slash == std::string::npos ? 0 : slash + 1;
        const std::size_t dot = path.find_last_of('.');
        if (dot == std::string::npos || dot <= start) return path;  // no extension: the writer refuses it
        const std::string dir = path.substr(0, start), stem = path.substr(start, dot - start), ext = path.substr(dot + 1);
        const std::string temp_base = dir + "." + stem + ".meshbrep-" + std::to_string(::getpid());
        const std::string base = dir + stem;
        std::vector<std::string> exts{ext};
        if (ext == "node" || ext == "ele" || ext == "face") exts = {"node", "ele", "face"};
        else if (ext == "smesh") exts = {"smesh", "node"};
        for (const auto& e : exts) files_.emplace_back(temp_base + "." + e, base + "." + e);
        return temp_base + "." + ext;
    }

    // Renames every staged file to its own name.
    void commit() {
        for (const auto& [temp, final_name] : files_)
            if (::rename(temp.c_str(), final_name.c_str()) != 0 && errno != ENOENT)
                throw IoError(final_name, 0, std::string("cannot rename the finished output to it: ") + std::strerror(errno));
        files_.clear();
    }

private:
    std::vector<std::pair<std::string, std::string>> files_;  // (temporary, final)
};

// --temperature NAME must name a one-component node field of the input (status 2 otherwise).
void check_temperature(const std::string& name, const MeshInput& in) {
    const VolumeMesh* vm = in.is_volume() ? &std::get<VolumeMesh>(in.mesh) : nullptr;
    const auto it = vm ? vm->node_fields.find(name) : std::map<std::string, MeshField>::const_iterator();
    if (!vm || it == vm->node_fields.end()) {
        std::string have;
        if (vm)
            for (const auto& [n, f] : vm->node_fields) have += (have.empty() ? "" : ", ") + n;
        throw CLI::ValidationError("--temperature", in.report.path + " has no node field '" + name + "'" +
                                                        (have.empty() ? "" : " (it has " + have + ")"));
    }
    if (it->second.components != 1)
        throw CLI::ValidationError("--temperature", "node field '" + name + "' has " + std::to_string(it->second.components) +
                                                        " components, a temperature one");
}

// The improvement after TetGen, one line.
void print_improvement(const RemeshReport& rep, const RemeshTimings& t) {
    const ImprovementReport& im = rep.improvement;
    if (!(im.bound > 0)) return;
    auto deg = [](double sine) { return sine > 0 ? std::asin(std::min(sine, 1.0)) * 180 / M_PI : 0.0; };
    std::printf("improve: %zu tets outside [%g, %g] deg -> %zu (smallest sine %.3f -> %.3f, i.e. %.2f -> %.2f deg): "
                "%zu edge removals, %zu face flips, %zu points moved, %zu inserted, %zu removed, %d passes, %.3f s\n",
                im.bad_before, im.bound, 180 - im.bound, im.bad_after, im.min_sine_before, im.min_sine_after,
                deg(im.min_sine_before), deg(im.min_sine_after), im.edge_removals, im.face_flips, im.smoothed,
                im.inserted, im.collapsed, im.passes, t.seconds_improve);
}

// Whether the --min-dihedral bound holds, and if not, why (a warning; the mesh is still written).
void print_bound(const RemeshReport& rep) {
    const ImprovementReport& im = rep.improvement;
    if (!(im.bound > 0) || im.bad_after == 0) return;
    std::string why;
    if (im.bad_at_wedges)
        why += std::to_string(im.bad_at_wedges) + " lie on an edge where the body's own angle is under the bound "
               "(smallest " + fmt(im.smallest_wedge) + " deg), which no tet mesh of it can avoid; ";
    why += std::to_string(im.bad_fixed_corners) + " have all four corners on the boundary or interface triangles, "
           "which the improvement keeps as they are (a finer --size gives it more room)";
    std::fprintf(stderr,
                 "meshbrep: warning: --min-dihedral %g not met: %zu of %zu tets have a dihedral angle outside "
                 "[%g, %g] deg (smallest dihedral %.2f deg): %s\n",
                 im.bound, im.bad_after, rep.tets, im.bound, 180 - im.bound, rep.min_dihedral, why.c_str());
}

}  // namespace

void add_remesh_command(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "remesh", "Extract the BRep and hand it to TetGen: tets with the region tags, boundary and interface "
                  "triangles with the input's surface tags (a TF without one: a tag per region pair, named "
                  "'A|B' or 'A|outside'); the MSH 4.1 output carries the BRep as its entities; the input's node and "
                  "cell fields are carried onto the tets region by region");
    cmd->footer("Examples:\n"
                "  meshbrep remesh model.msh -o tets.msh --quality 1.5          boundary kept, tets improved\n"
                "  meshbrep remesh deformed.msh -o cycle1.msh --features-from undeformed.msh --size auto\n"
                "  meshbrep remesh cycle1.msh -o cycle2.msh --size auto --hausdorff 0.01   the next cycle\n"
                "  meshbrep remesh bar.msh -o bar.inp --size 0.2 --temperature T         a CalculiX deck");
    struct Args {
        std::string input, output, poly, only, skip, tetgen, msh_version = "4.1", features_from, surface;
        std::string temperature;  // .inp: the node field written as the initial temperature
        std::string png, view = "iso", report;  // pictures of the result
        SizingArgs sizing;
        std::vector<std::string> region_volumes;
        bool refine_surface = false, no_check = false, no_fields = false;
        FieldTransferArgs fields;
        double quality = 0, max_volume = 0, min_dihedral = 10;
        std::size_t max_tets = 0;
        ExtractOptions extract;
        ReadOptions read;
        std::string order = "auto";
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("INPUT", args->input, "volume mesh with region tags, or a closed surface")->required();
    cmd->add_option("-o,--output", args->output,
                    "output mesh: .msh (MSH 4.1, or --msh-version 2.2), .mesh (Medit), .vtu, .inp (Abaqus/CalculiX), "
                    ".node/.ele/.face (TetGen)");
    cmd->add_option("--msh-version", args->msh_version, "MSH version of a .msh output: 4.1 (default) or 2.2")
        ->check(CLI::IsMember({"4.1", "2.2"}));
    cmd->add_option("--temperature", args->temperature,
                    "NAME: with an .inp output, the node field written as *INITIAL CONDITIONS, TYPE=TEMPERATURE");
    cmd->add_flag("--refine-surface", args->refine_surface, "the same as --surface refine");
    add_sizing_options(cmd, args->sizing);
    cmd->add_option("--surface", args->surface,
                    "what happens to the boundary and interface triangles: keep (exactly, TetGen -Y; the default "
                    "without --size, --region-size or --hausdorff), remesh (to the sizes; the default with them), "
                    "refine (TetGen may split them)")
        ->check(CLI::IsMember({"keep", "remesh", "refine"}));
    cmd->add_option("--quality", args->quality,
                    "radius-edge ratio bound for the tets (TetGen -q), e.g. 1.5: 0 (none, the default) or at least 1.0, "
                    "below which TetGen does not terminate reliably");
    cmd->add_option("--min-dihedral", args->min_dihedral,
                    "smallest dihedral angle in degrees the tets should have (default 10; 0: leave TetGen's tets "
                    "as they are): after TetGen, flips, smoothing and new inside points raise every tet outside "
                    "[DEG, 180 - DEG] as far as they can without touching the boundary; the report says if it was met");
    cmd->add_option("--max-volume", args->max_volume, "maximum tet volume (TetGen -a), > 0 (default 0: none)");
    cmd->add_option("--max-tets", args->max_tets,
                    "the most tets the output may have (default: what fits in half the available memory at " +
                        std::to_string(kTetgenBytesPerTet) + " bytes a tet, " + std::to_string(default_max_tets()) +
                        " now). Refused before TetGen when the volume bounds need more; TetGen runs with the memory "
                        "that many tets take and is stopped when it needs more")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--region-max-volume", args->region_volumes, "TAG=V: maximum tet volume in the regions with this tag");
    cmd->add_option("--only-regions", args->only, "mesh only the regions with these tags (T,T,...)");
    cmd->add_option("--skip-regions", args->skip, "leave the regions with these tags out (T,T,...)");
    cmd->add_option("--tetgen", args->tetgen, "extra raw TetGen switches, e.g. O3T1e-10");
    cmd->add_option("--crease", args->extract.crease_deg, "crease angle in degrees (default 30)");
    cmd->add_option("--corner", args->extract.corner_deg, "corner angle in degrees (default 45)");
    add_png_options(cmd, args->png, args->view, "the output's boundary (the BRep the tets were made on)");
    cmd->add_option("--report", args->report,
                    "write one self-contained HTML page (no network): the 3D view of the BRep as extract --html "
                    "writes it, with the 50 tets of the smallest dihedral angle in red; histograms of the tets' "
                    "smallest dihedral angle and radius-edge ratio before (a volume input's tets) and after; the "
                    "regions' tets and volumes before and after; the checks and notes");
    cmd->add_option("--poly", args->poly, "also write the PLC handed to TetGen (.poly or .smesh)");
    cmd->add_option("--threads", args->extract.threads,
                    "threads for reading (ASCII MSH) and the BRep stages (default 0: every core); the result is the same for any count")
        ->check(CLI::Range(0u, 1024u));
    cmd->add_option("--format", args->read.format, "force the input format instead of guessing it");
    add_order_option(cmd, args->order);
    add_features_option(cmd, args->features_from);
    add_field_transfer_options(cmd, args->fields);
    cmd->add_flag("--no-fields", args->no_fields,
                  "write the output without the input's fields (by default every node and cell field of a volume "
                  "input is carried onto the new tets, region by region, see --fields and --transfer)");
    cmd->add_flag("--no-check", args->no_check, "skip the PLC checks before TetGen (self-intersections, ...)");
    cmd->callback([args] {
        args->extract.order = triangle_order(args->order);
        args->extract.input_name = args->input;
        const Args& a = *args;
        if (a.output.empty() && a.poly.empty()) throw CLI::ValidationError("remesh: give -o OUTPUT (or --poly F)");
        if (a.output.empty() && !(a.png.empty() && a.report.empty()))
            throw CLI::ValidationError(a.png.empty() ? "--report" : "--png", "needs -o OUTPUT");
        quiet_stdout();
        if (!a.output.empty() && !is_volume_output(a.output))
            throw CLI::ValidationError("-o", a.output + ": unknown output format (use .msh, .mesh, .vtu, .inp or .node/.ele/.face)");
        if (!a.temperature.empty() && io::extension_of(a.output) != "inp")
            throw CLI::ValidationError("--temperature", "applies to an .inp output only");
        if (!(a.extract.crease_deg >= 0 && a.extract.crease_deg <= 180))
            throw CLI::ValidationError("--crease", "must be an angle in degrees from 0 to 180, got " + std::to_string(a.extract.crease_deg));
        if (!(a.extract.corner_deg >= 0 && a.extract.corner_deg <= 180))
            throw CLI::ValidationError("--corner", "must be an angle in degrees from 0 to 180, got " + std::to_string(a.extract.corner_deg));
        const Sizing sizing = parse_sizing(a.sizing);
        std::string surface = a.surface.empty() ? (a.refine_surface ? "refine" : sizing.remesh ? "remesh" : "keep") : a.surface;
        if (a.refine_surface && surface != "refine")
            throw CLI::ValidationError("--refine-surface", "contradicts --surface " + surface);
        if (surface == "remesh" && !sizing.remesh)
            throw CLI::ValidationError("--surface remesh", "needs --size H (or auto), --region-size or --hausdorff");
        if (surface != "remesh" && !sizing.only_remesh.empty())
            throw CLI::ValidationError(sizing.only_remesh, "applies only when the surface is remeshed, not with --surface " + surface);
        RemeshOptions o;
        o.refine_surface = surface == "refine";
        o.quality = a.quality;
        o.min_dihedral = a.min_dihedral;
        o.tetgen = a.tetgen;
        o.check = !a.no_check;
        o.plc.max_volume = a.max_volume;
        o.plc.only_regions = parse_tags("--only-regions", a.only);
        o.plc.skip_regions = parse_tags("--skip-regions", a.skip);
        for (const auto& s : a.region_volumes) o.plc.region_max_volume.push_back(parse_tag_value("--region-max-volume", "VOLUME", s));
        o.max_tets = a.max_tets;
        if (const std::string problem = remesh_options_problem(o); !problem.empty()) throw CLI::ValidationError(problem);

        Stopwatch watch;
        ReadOptions read = a.read;
        read.threads = a.extract.threads;
        progress("reading " + a.input);
        MeshInput in = read_input(a.input, read);
        lend_features(a.features_from, a.input, in, read, a.extract);
        const double t_read = watch.lap();
        if (!a.temperature.empty()) {
            check_temperature(a.temperature, in);
            if (a.no_fields) throw CLI::ValidationError("--temperature", "needs the fields carried (drop --no-fields)");
            const std::vector<std::string> chosen = field_transfer_options(a.fields, 0).fields;
            if (!chosen.empty() && std::find(chosen.begin(), chosen.end(), a.temperature) == chosen.end())
                throw CLI::ValidationError("--temperature", "'" + a.temperature + "' must be one of --fields");
        }
        if (a.no_fields && !a.fields.fields.empty()) throw CLI::ValidationError("--no-fields", "contradicts --fields");
        const TransferOptions transfer = field_transfer_options(a.fields, a.extract.threads);
        const VolumeMesh* fields_from = nullptr;  // the mesh whose fields the output carries
        if (in.is_volume() && !a.no_fields) {
            const VolumeMesh& vm = std::get<VolumeMesh>(in.mesh);
            for (const std::string& name : transfer.fields)
                if (!vm.node_fields.count(name) && !vm.cell_fields.count(name))
                    throw InvalidInput(a.input + ": --fields: no field '" + name + "' in the input");
            if (!vm.node_fields.empty() || !vm.cell_fields.empty()) fields_from = &vm;
        } else if (!transfer.fields.empty()) {
            throw InvalidInput(a.input + ": --fields: a surface input has no fields");
        }
        std::map<Tag, std::string> region_names;
        ExtractResult ex;
        if (in.is_volume()) {
            const auto& vm = std::get<VolumeMesh>(in.mesh);
            region_names = vm.region_names;
            progress("building the BRep");
            ex = extract_volume(vm, a.extract);
        } else {
            progress("building the BRep");
            ex = extract_soup(std::get<PolygonSoup>(in.mesh), a.extract);
        }
        const double t_extract = watch.lap();
        const Brep& b = ex.brep;
        // Untagged cells: the output's tags are their TRs' (TR id + 1), so the fields come from a
        // copy of the input tagged the same way.
        VolumeMesh tagged;
        if (fields_from && std::count(fields_from->cell_tag.begin(), fields_from->cell_tag.end(), kNoTag)) {
            tagged = *fields_from;
            for (CellId c : tagged.cell_ids())
                tagged.cell_tag[c] = ex.cell_region[c].valid() ? Tag(region_attribute(b, ex.cell_region[c])) : kNoTag;
            fields_from = &tagged;
        }
        progress_done();
        std::printf("input: %s (%s), read %.3f s\n", in.report.path.c_str(), in.report.format.c_str(), t_read);
        std::printf("brep: %zu TV, %zu TE, %zu TL, %zu TF, %zu TS, %zu TR (extract %.3f s)\n", b.num_vertices(),
                    b.num_edges(), b.num_loops(), b.num_faces(), b.num_shells(), b.num_regions(), t_extract);
        std::printf("%s\n", features_line(ex, a.extract).c_str());
        if (in.is_volume()) {
            // The input's tets, to compare with the output's quality line.
            const Quality q = tet_quality(std::get<VolumeMesh>(in.mesh));
            if (q.tets)
                std::printf("input quality: %zu tets; dihedral min %.2f deg (median of the tets' smallest %.2f); "
                            "radius-edge median %.3f max %.3g%s\n",
                            q.tets, q.min_dihedral, q.median_min_dihedral, q.median_radius_edge, q.max_radius_edge,
                            q.inverted ? (", " + std::to_string(q.inverted) + " inverted").c_str() : "");
        }
        print_notes(ex.notes);
        if (!ex.verify.ok())
            throw InvalidInput(a.input + ": the BRep fails verification: " + ex.verify.problems.front());
        Resurfaced re;  // with --size: its distance check runs beside TetGen (beside_tetgen, finish_distance)
        std::vector<std::string> old_region_tags;  // the TRs' tags, for the volume lines after TetGen
        if (surface == "remesh") {
            // Every TF remeshed to the size on the same BRep; TetGen then keeps the new triangles.
            const Stopwatch surface_watch;
            SurfaceSizingOptions so = sizing.options;
            so.size = sizing.size > 0 ? sizing.size : median_edge_length(b);
            if (!sizing.size_field.empty()) {
                if (!in.is_volume())
                    throw InvalidInput(a.input + ": --size-field needs a volume mesh with node data, not a surface");
                std::printf("%s\n", apply_size_field(a.input, std::get<VolumeMesh>(in.mesh), sizing.size_field,
                                                      ex.mesh_vertex_node, so, o.plc).c_str());
            }
            if (const std::string problem = surface_sizing_problem(b, so); !problem.empty())
                throw CLI::ValidationError(a.input + ": " + problem);
            try {
                progress("remeshing the surface");
                re = resurface(b, so, a.extract, sizing.keep_volumes, /*defer_distance=*/true);
                progress_done();
            } catch (const InvalidInput& e) {
                throw InvalidInput(a.input + ": " + e.what());
            }
            if (!so.region_size.empty() || so.hausdorff > 0) std::printf("%s\n", sizes_line(b, so, re.sizes).c_str());
            print_notes(re.notes, "surface: ");
            const auto [hmin, hmax] = std::minmax_element(re.sizes.face_size.begin(), re.sizes.face_size.end());
            const std::string lengths =
                hmin == re.sizes.face_size.end() || *hmin == *hmax ? "edge length " + fmt(hmin == re.sizes.face_size.end() ? so.size : *hmin)
                                                                   : "edge lengths " + fmt(*hmin) + " to " + fmt(*hmax);
            for (RegionId r : b.region_ids()) old_region_tags.push_back(fmt(region_attribute(b, r)));
            ex.brep = std::move(re.result.brep);
            std::printf("surface: remeshed to %s (%zu -> %zu triangles, same BRep) in %.3f s\n", lengths.c_str(),
                        re.old_triangles, b.mesh.num_triangles(), surface_watch.seconds());
            if (!re.volumes.kept_volume.empty()) {
                double worst = 0, moved = 0;
                for (std::size_t r = 0; r < re.volumes.old_volume.size(); ++r)
                    if (re.volumes.old_volume[r] != 0)
                        worst = std::max(worst, std::abs(re.volumes.remeshed_volume[r] / re.volumes.old_volume[r] - 1));
                for (double d : re.volumes.face_offset) moved = std::max(moved, std::abs(d));
                std::printf("surface: volumes kept (--keep-volumes): the chords changed a region's volume by up to %.3g%%; "
                            "curved TFs moved by at most %.3g along their normals\n", 100 * worst, moved);
            }
            if (sizing.volumes && b.num_regions() > 0) std::printf("%s\n", add_region_volumes(b, so, o.plc).c_str());
        }
        // A tag the input does not have is a mistake on the command line (status 2).
        if (b.num_regions() > 0)
            if (const std::string problem = region_tags_problem(b, o.plc); !problem.empty())
                throw CLI::ValidationError(a.input + ": " + problem);

        // The distance of the remeshed surface and the region volumes it bounds (measured by
        // finish_distance: beside TetGen when it ran, or here).
        auto print_distance = [&] {
            if (surface != "remesh") return;
            std::printf("surface: distance to the old surface at most %.3g (TF %u; measured in %.3f s%s)\n", re.max_distance,
                        re.max_distance_face.value, re.distance_seconds, re.distance_beside ? " beside TetGen" : "");
            for (std::size_t r = 0; r < re.region_change.size(); ++r) {
                const Resurfaced::RegionChange& c = re.region_change[r];
                std::printf("surface: region %zu (tag %s): volume %.10g -> %.10g (%+.3g%%, tolerance %.3g%%)\n", r,
                            r < old_region_tags.size() ? old_region_tags[r].c_str() : "?", c.old_volume, c.new_volume,
                            c.old_volume != 0 ? 100 * (c.new_volume / c.old_volume - 1) : 0.0,
                            c.old_volume != 0 ? 100 * c.bound / std::abs(c.old_volume) : 0.0);
            }
        };
        RemeshResult r;
        TransferReport transfer_report;
        StagedOutputs staged;
        std::vector<std::string> write_notes;
        try {
            if (!a.poly.empty()) {
                if (a.output.empty()) {  // no TetGen to measure beside: the distance first
                    finish_distance(re);
                    print_distance();
                }
                write_poly(a.output.empty() ? a.poly : staged.stage(a.poly), build_plc(b, o.plc));
                std::printf("poly: %s\n", a.poly.c_str());
                if (a.output.empty()) return;
            }
            // The output is written while remesh verifies the mesh (on a second thread).
            o.region_names = region_names;
            const std::string output = staged.stage(a.output);
            // The fields go onto a copy of the mesh: with_mesh must leave the result as it is.
            o.with_mesh = [&](const RemeshResult& res) {
                WriteOptions w;
                w.msh_version = a.msh_version;
                w.temperature_field = a.temperature;
                if (!fields_from) {
                    write_notes = write_remesh(output, b, res, w);
                    return;
                }
                // Not the report: the verification beside this thread writes into it.
                RemeshResult with_fields;
                with_fields.mesh = res.mesh;
                with_fields.cell_region = res.cell_region;
                with_fields.facet_face = res.facet_face;
                with_fields.face_tag = res.face_tag;
                with_fields.vertex_node = res.vertex_node;
                with_fields.edge_nodes = res.edge_nodes;
                transfer_report = transfer_fields(*fields_from, with_fields.mesh, transfer);
                write_notes = write_remesh(output, b, with_fields, w);
            };
            // The distance check starts once TetGen's child has forked (never a thread across it).
            o.beside_tetgen = [&re] {
                if (re.deferred) re.deferred->start();
            };
            progress(std::string("TetGen, improvement, verification") + (fields_from ? ", fields" : "") + ", writing");
            r = remesh(b, o);
            progress_done();
            finish_distance(re);  // measured beside TetGen; throws before anything is committed
        } catch (const InvalidInput& e) {
            throw InvalidInput(a.input + ": " + e.what());
        } catch (const TetgenError& e) {
            if (e.code() != 1) throw;
            throw InvalidInput(a.input + ": " + e.what());  // out of memory: the limit --max-tets gave
        }
        const RemeshReport& rep = r.report;
        const double t_write = rep.timings.seconds_with_mesh, cpu_write = rep.timings.cpu_with_mesh;
        print_distance();
        std::printf("plc: %zu facets, %zu regions\n", rep.plc_facets, rep.regions.size());
        std::printf("tetgen: -%s, %.3f s in TetGen (%.3f s with the child process and transfer)\n",
                    rep.switches.c_str(), rep.timings.seconds_tetgen, rep.timings.seconds_tetgen_total);
        std::printf("memory: TetGen %.1f MB (at most %.2f GB for --max-tets %zu)\n", double(rep.tetgen_resident) / (1 << 20),
                    double(tetgen_memory_budget(rep.max_tets, rep.plc_facets)) / (1 << 30), rep.max_tets);
        std::printf("output: %s: %zu points, %zu tets, %zu triangles (write %.3f s)\n", a.output.c_str(), rep.points,
                    rep.tets, rep.triangles, t_write);
        std::printf("%8s %10s %10s %16s %16s\n", "region", "tag", "tets", "volume", "brep volume");
        for (const auto& rr : rep.regions)
            std::printf("%8u %10g %10zu %16.10g %16.10g\n", rr.region.value, rr.attribute, rr.tets, rr.volume,
                        rr.brep_volume);
        if (fields_from) print_transfer(transfer_report, transfer);
        print_improvement(rep, rep.timings);
        std::printf("quality: radius-edge min %.3f median %.3f max %.3f; dihedral min %.2f max %.2f deg; %zu tets "
                    "(%.3g%%) under 10 deg\n",
                    rep.min_radius_edge, rep.median_radius_edge, rep.max_radius_edge, rep.min_dihedral,
                    rep.max_dihedral, rep.tets_under_10, rep.tets ? 100.0 * double(rep.tets_under_10) / double(rep.tets) : 0.0);
        print_bound(rep);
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
        print_notes(rep.notes);
        print_notes(write_notes, a.output + ": ");
        if (!rep.ok()) {
            std::string all;
            for (const auto& p : rep.problems) all += (all.empty() ? "" : "; ") + p;
            throw InvalidInput(a.output + ": remesh verification failed (nothing written): " + all);
        }
        // The pictures of the result, renamed with the mesh.
        if (!a.png.empty()) {
            write_png(staged.stage(a.png), render_brep(b, {.view = a.view}));
            std::printf("png: %s\n", a.png.c_str());
        }
        if (!a.report.empty()) {
            const HtmlReport report = remesh_html_report(in.is_volume() ? &std::get<VolumeMesh>(in.mesh) : nullptr, r);
            std::vector<std::string> notes = ex.notes;
            notes.insert(notes.end(), rep.notes.begin(), rep.notes.end());
            for (const auto& n : write_notes) notes.push_back(a.output + ": " + n);
            write_brep_html(staged.stage(a.report), b, {.title = file_title(a.output), .notes = notes, .report = &report});
            std::printf("report: %s\n", a.report.c_str());
        }
        staged.commit();
    });
}

}  // namespace meshbrep::cli
