// What every command shares about its users: how much it prints (-q / -v), the notes it prints,
// and the closest option to one mistyped (for the "did you mean" of a command-line error).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace meshbrep::cli {

enum class Verbosity { quiet, normal, verbose };

// -q/--quiet (only warnings and errors) and -v/--verbose (also the balance notes) on the app,
// accepted before or after the command.
void add_verbosity_flags(CLI::App& app);
Verbosity verbosity();

// Prints "note: PREFIX N" for each note: the balance notes (what every input element became) only
// with -v, nothing with -q.
void print_notes(const std::vector<std::string>& notes, const std::string& prefix = "");

// With -q, stdout goes to /dev/null from here on (a command's report); warnings and errors are on
// stderr and stay.
void quiet_stdout();

// On a terminal (stderr a TTY, and not -q): "meshbrep: STAGE ..." on one line of stderr, rewritten
// by the next stage, so that long work shows where it is; progress_done() clears it (before the
// report or an error). Nothing when stderr is not a terminal.
void progress(const std::string& stage);
void progress_done();

// The message for a command-line error: CLI11's, with "did you mean --X?" when an unknown option is
// within a few edits of one of the command's own.
std::string usage_error(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv);

}  // namespace meshbrep::cli
