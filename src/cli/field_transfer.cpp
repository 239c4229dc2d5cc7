// --fields / --transfer and the transfer report of `transfer` and `remesh`.
#include "cli/field_transfer.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace meshbrep::cli {

void add_field_transfer_options(CLI::App* cmd, FieldTransferArgs& args) {
    cmd->add_option("--fields", args.fields,
                    "carry only these node or cell fields (A,B,...; default: every field); a name the input "
                    "does not have is an error");
    cmd->add_option("--transfer", args.mode,
                    "how cell fields are carried, region by region: average (default: the mean of the old "
                    "field over each new tet, at a 5-point rule) or conservative (exact overlap volumes, "
                    "then each region's integral kept exactly); integer fields take the value of the old "
                    "cell holding the new cell's centroid either way")
        ->check(CLI::IsMember({"average", "conservative"}));
}

TransferOptions field_transfer_options(const FieldTransferArgs& args, unsigned threads) {
    TransferOptions o;
    std::stringstream ss(args.fields);
    std::string name;
    while (std::getline(ss, name, ','))
        if (!name.empty()) o.fields.push_back(name);
    o.cell_mode = args.mode == "conservative" ? CellTransfer::conservative : CellTransfer::average;
    o.threads = threads;
    return o;
}

void print_transfer(const TransferReport& report, const TransferOptions& options) {
    std::printf("fields: carried region by region (%s cell fields); %zu new nodes extrapolated from just "
                "outside the old cells (at most %.3g away); %.3f s\n",
                options.cell_mode == CellTransfer::conservative ? "conservative" : "average", report.nodes_outside,
                report.max_outside_distance, report.seconds);
    if (report.rows.empty()) return;
    std::printf("%-24s %-8s %5s %10s %14s %14s %14s %14s %18s %18s %8s %8s\n", "field", "kind", "comp", "region",
                "min before", "max before", "min after", "max after", "integral before", "integral after",
                "nan bef", "nan aft");
    for (const FieldRegionReport& r : report.rows)
        std::printf("%-24s %-8s %5d %10d %14.8g %14.8g %14.8g %14.8g %18.12g %18.12g %8zu %8zu\n", r.field.c_str(),
                    r.cell ? (r.integer ? "cell int" : "cell") : (r.integer ? "node int" : "node"), r.component, r.region, r.min_before,
                    r.max_before, r.min_after, r.max_after, r.integral_before, r.integral_after, r.nan_before,
                    r.nan_after);
}

}  // namespace meshbrep::cli
