// meshbrep command-line tool: info, extract, remesh. Every failure ends in one line
// "meshbrep: error: WHAT" on stderr and a non-zero exit status (1: bad input, 2: bad usage).
#include <malloc.h>

#include <climits>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "cli/commands.hpp"
#include "meshbrep/errors.hpp"

int main(int argc, char** argv) {
    // The stages allocate and free tables of tens of MB one after another. glibc would mmap each
    // and unmap it when freed, so the next stage faults in (and the kernel zeroes) fresh pages:
    // a third of the CPU time of a surface extraction on this kind of VM. Blocks up to 1 GiB come
    // from the heap instead, and freed memory stays for the next stage (peak memory about +20%).
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, INT_MAX);
    CLI::App app{"meshbrep: boundary representation (BRep) of meshes after Krysl & Ortiz, handed to TetGen "
                 "for remeshing"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "meshbrep 0.1.0");
    meshbrep::cli::add_info_command(app);
    meshbrep::cli::add_extract_command(app);
    meshbrep::cli::add_remesh_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "meshbrep: error: " << e.what() << " (see meshbrep --help)\n";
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
