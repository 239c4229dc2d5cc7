// How the floor programs read (scripts/bench): as the CLI does, with its heap set-up
// (src/cli/memory.cpp) and one thread; or, when their last argument is --default-heap, with
// glibc's default allocator settings: the naive floor.
#pragma once

#include <string_view>

#include "cli/memory.hpp"
#include "meshbrep/read.hpp"

namespace meshbrep::bench {

// Removes a trailing --default-heap from ARGC/ARGV; true when it was there.
inline bool take_default_heap(int& argc, char** argv) {
    if (argc < 2 || std::string_view(argv[argc - 1]) != "--default-heap") return false;
    --argc;
    return true;
}

inline MeshInput floor_read(const char* path, bool default_heap) {
    ReadOptions one_thread;
    one_thread.threads = 1;
    if (default_heap) return read_mesh(path, one_thread);
    cli::configure_heap();
    return cli::read_input(path, one_thread);
}

}  // namespace meshbrep::bench
