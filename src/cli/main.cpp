// meshbrep command-line tool: info, extract, remesh, transfer. Every failure ends in one line
// "meshbrep: error: WHAT" on stderr and a non-zero exit status (1: bad input, 2: bad usage).
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "cli/commands.hpp"
#include "cli/memory.hpp"
#include "cli/signals.hpp"
#include "cli/usage.hpp"
#include "meshbrep/errors.hpp"

int main(int argc, char** argv) {
    meshbrep::cli::configure_heap();
    meshbrep::cli::install_mapped_file_guard();
    CLI::App app{"meshbrep: boundary representation (BRep) of meshes after Krysl & Ortiz, handed to TetGen "
                 "for remeshing"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "meshbrep 0.1.0");
    meshbrep::cli::add_verbosity_flags(app);
    meshbrep::cli::add_info_command(app);
    meshbrep::cli::add_extract_command(app);
    meshbrep::cli::add_remesh_command(app);
    meshbrep::cli::add_transfer_command(app);
    struct ClearProgress {  // an error or the end never lands after a progress line
        ~ClearProgress() { meshbrep::cli::progress_done(); }
    };
    try {
        const ClearProgress clear;
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "meshbrep: error: " << meshbrep::cli::usage_error(app, e, argc, argv) << " (see meshbrep --help)\n";
        return 2;
    } catch (const meshbrep::IoError& e) {
        std::cerr << "meshbrep: error: " << e.what() << "\n";
        return 1;
    } catch (const meshbrep::InvalidInput& e) {
        std::cerr << "meshbrep: error: " << e.what() << "\n";
        return 1;
    } catch (const meshbrep::TetgenError& e) {
        std::cerr << "meshbrep: error: TetGen: " << e.what() << "\n";
        return 1;
    } catch (const std::bad_alloc&) {
        std::cerr << "meshbrep: error: out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "meshbrep: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
