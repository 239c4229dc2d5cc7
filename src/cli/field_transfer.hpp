// The field-transfer options of `transfer` and `remesh` (--fields, --transfer) and the report
// lines both print: per field component and region, range and integral before and after.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "meshbrep/transfer.hpp"

namespace meshbrep::cli {

struct FieldTransferArgs {
    std::string fields;          // A,B,... (empty: every field)
    std::string mode = "average";
};

void add_field_transfer_options(CLI::App* cmd, FieldTransferArgs& args);

// The options the arguments ask for (names split at commas).
TransferOptions field_transfer_options(const FieldTransferArgs& args, unsigned threads);

// The "fields: ..." summary line, then a table with a row per field component and region.
void print_transfer(const TransferReport& report, const TransferOptions& options);

}  // namespace meshbrep::cli
