// `meshbrep transfer OLD NEW -o OUT`: the fields of the volume mesh OLD carried onto the volume
// mesh NEW region by region (meshbrep/transfer.hpp), NEW written to OUT with them; prints the report.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/field_transfer.hpp"
#include "cli/memory.hpp"
#include "cli/usage.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/write.hpp"

namespace meshbrep::cli {
namespace {

VolumeMesh read_volume(const std::string& path, const ReadOptions& options) {
    MeshInput in = read_input(path, options);
    if (!in.is_volume()) throw InvalidInput(path + ": not a volume mesh (transfer needs cells with region tags)");
    std::printf("input: %s (%s): %zu nodes, %zu cells, %zu node fields, %zu cell fields\n", path.c_str(),
                in.report.format.c_str(), std::get<VolumeMesh>(in.mesh).points.size(),
                std::get<VolumeMesh>(in.mesh).num_cells(), std::get<VolumeMesh>(in.mesh).node_fields.size(),
                std::get<VolumeMesh>(in.mesh).cell_fields.size());
    return std::move(std::get<VolumeMesh>(in.mesh));
}

}  // namespace

void add_transfer_command(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "transfer", "Carry the node and cell fields of the volume mesh OLD onto the volume mesh NEW of the same "
                    "body, region by region (a value never crosses an interface), and write NEW with them");
    struct Args {
        std::string old_path, new_path, output, msh_version = "4.1";
        FieldTransferArgs fields;
        double max_outside = 0.02;
        unsigned threads = 0;
        ReadOptions read;
    };
    auto args = std::make_shared<Args>();
    cmd->footer("Examples:\n"
                "  meshbrep transfer solver_state.msh remeshed.msh -o remeshed_with_fields.msh\n"
                "  meshbrep transfer old.vtu new.msh -o new.vtu --fields T,eps --transfer conservative");
    cmd->add_option("OLD", args->old_path, "the volume mesh with the fields")->required();
    cmd->add_option("NEW", args->new_path, "the volume mesh to carry them onto (its region tags must be OLD's)")->required();
    cmd->add_option("-o,--output", args->output, "output volume mesh (.msh .mesh .vtu .inp .node/.ele/.face)")->required();
    cmd->add_option("--msh-version", args->msh_version, "MSH version of a .msh output: 4.1 (default) or 2.2")
        ->check(CLI::IsMember({"4.1", "2.2"}));
    add_field_transfer_options(cmd, args->fields);
    cmd->add_option("--max-outside", args->max_outside,
                    "a new node farther than this share of OLD's bounding-box diagonal outside OLD's cells of "
                    "its regions is an error (the meshes are of different bodies; default 0.02)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--threads", args->threads, "threads for reading and the transfer (default 0: every core); the result is the same for any count")
        ->check(CLI::Range(0u, 1024u));
    cmd->callback([args] {
        const Args& a = *args;
        if (!is_volume_output(a.output))
            throw CLI::ValidationError("-o", a.output + ": unknown output format (use .msh, .mesh, .vtu, .inp or .node/.ele/.face)");
        quiet_stdout();
        ReadOptions read = a.read;
        read.threads = a.threads;
        progress("reading " + a.old_path);
        const VolumeMesh old_mesh = read_volume(a.old_path, read);
        progress("reading " + a.new_path);
        VolumeMesh new_mesh = read_volume(a.new_path, read);
        progress("carrying the fields");
        TransferOptions o = field_transfer_options(a.fields, a.threads);
        o.max_outside = a.max_outside;
        TransferReport report;
        try {
            report = transfer_fields(old_mesh, new_mesh, o);
        } catch (const InvalidInput& e) {
            throw InvalidInput(a.old_path + " -> " + a.new_path + ": " + e.what());
        }
        progress("writing " + a.output);
        WriteOptions w;
        w.msh_version = a.msh_version;
        const std::vector<std::string> notes = write_volume_mesh(a.output, new_mesh, w);
        progress_done();
        print_transfer(report, o);
        std::printf("output: %s\n", a.output.c_str());
        print_notes(notes, a.output + ": ");
    });
}

}  // namespace meshbrep::cli
