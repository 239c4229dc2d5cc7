// The CLI's use of the C heap: how glibc keeps memory between stages, and a heap on huge pages
// (its top on a 2 MiB boundary) before the input is read. Programs that link the library choose
// their own allocator settings.
#pragma once

#include <string>

#include "meshbrep/read.hpp"

namespace meshbrep::cli {

// Sets glibc's malloc up for a run of large tables allocated and freed one after another.
void configure_heap();

// read_mesh after the heap is prepared for a file of this size; the time of both is the read
// stage's (report.seconds).
MeshInput read_input(const std::string& path, const ReadOptions& options);

}  // namespace meshbrep::cli
