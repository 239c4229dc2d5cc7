// -q / -v, notes, and the "did you mean" of command-line errors (usage.hpp).
#include "cli/usage.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include <unistd.h>

namespace meshbrep::cli {
namespace {

bool quiet_flag = false, verbose_flag = false;
bool progress_shown = false;  // a progress line is on the terminal

// Edit distance (insertions, deletions, substitutions, adjacent swaps), small strings only.
std::size_t distance(std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

// The long option names of APP and of the app above it (the flags every command takes).
std::vector<std::string> option_names(const CLI::App* app) {
    std::vector<std::string> names;
    for (; app; app = app->get_parent())
        for (const CLI::Option* o : app->get_options())
            for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    return names;
}

}  // namespace

void add_verbosity_flags(CLI::App& app) {
    app.add_flag("-q,--quiet", quiet_flag, "print only warnings and errors");
    app.add_flag("-v,--verbose", verbose_flag, "print every note, the balance of what each input element became too");
    app.fallthrough();  // the flags may follow the command
}

Verbosity verbosity() { return quiet_flag ? Verbosity::quiet : verbose_flag ? Verbosity::verbose : Verbosity::normal; }

void print_notes(const std::vector<std::string>& notes, const std::string& prefix) {
    if (verbosity() == Verbosity::quiet) return;
    for (const std::string& n : notes)
        if (verbosity() == Verbosity::verbose || n.rfind("balance:", 0) != 0) std::printf("note: %s%s\n", prefix.c_str(), n.c_str());
}

void quiet_stdout() {
    if (verbosity() != Verbosity::quiet) return;
    std::fflush(stdout);
    if (!std::freopen("/dev/null", "w", stdout)) return;  // keep printing rather than fail
}

void progress(const std::string& stage) {
    if (verbosity() == Verbosity::quiet || !::isatty(STDERR_FILENO)) return;
    std::fflush(stdout);
    std::fprintf(stderr, "\r\033[Kmeshbrep: %s ...", stage.c_str());
    std::fflush(stderr);
    progress_shown = true;
}

void progress_done() {
    if (!progress_shown) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    progress_shown = false;
}

std::string usage_error(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
    std::string msg = e.what();
    const CLI::App* cmd = &app;
    for (const CLI::App* sub : app.get_subcommands()) cmd = sub;
    if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr) return msg;
    const std::vector<std::string> names = option_names(cmd);
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg.rfind("--", 0) != 0 || arg.size() < 3) continue;
        arg = arg.substr(0, arg.find('='));
        if (std::find(names.begin(), names.end(), arg) != names.end()) continue;
        std::string best;
        std::size_t best_d = 4;  // at most 3 edits away
        for (const std::string& n : names) {
            const std::size_t d = distance(arg, n);
            if (d < best_d) best_d = d, best = n;
        }
        msg = "unknown option " + arg + (best.empty() ? std::string() : " (did you mean " + best + "?)");
        return msg;
    }
    return msg;
}

}  // namespace meshbrep::cli
