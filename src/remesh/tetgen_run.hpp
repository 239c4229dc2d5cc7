// Internal: TetGen run in a forked child with its arrays read straight into the caller's tables
// (remesh reads them into the output mesh's tables, run_tetgen into a TetgenMesh).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "meshbrep/errors.hpp"
#include "meshbrep/remesh.hpp"

namespace meshbrep::detail {

struct TetgenCounts {
    std::size_t points = 0, tets = 0, attributes = 0, triangles = 0;  // attributes: per tet
};

// Where TetGen's arrays go, given by the caller once their sizes are known (every byte is written).
struct TetgenArrays {
    void* points = nullptr;      // 3 doubles per point
    void* tets = nullptr;        // 4 std::uint32_t per tet (TetGen's corner order)
    void* attributes = nullptr;  // `attributes` doubles per tet (unused when there are none)
    void* triangles = nullptr;   // 3 std::uint32_t per triangle on an input facet
    void* markers = nullptr;     // its facet marker (int), 0 when TetGen gives none
};

struct TetgenRun {
    TetgenCounts counts;
    std::vector<MeshVertexId> input_point;  // output point i < size: the PLC point it is
    TetgenTimings timings;
    std::string log;
    const char* transfer = "";  // how the arrays came back: "file", "memfd" or "pipe"
    // What the child added at most to its resident memory (VmHWM), in bytes, from the fork to the
    // end of TetGen.
    std::uint64_t peak_resident = 0;
};

// TetGen ran into the memory limit it was given (code 1, TetGen's own "out of memory").
class TetgenMemoryLimit : public TetgenError {
public:
    using TetgenError::TetgenError;
};

// run_tetgen's work (same errors); `place` is called once with the sizes, in this process, and the
// indices are checked (< points) in the tables it gave. The arrays come back through an unlinked
// temporary file (page-cache pages, cheaper than a memfd's), else a memfd, else the pipe; the
// environment variable MESHBREP_TETGEN_PIPE=1 forces the pipe (for its test). With a memory
// budget (bytes), the child may grow its address space by that much (RLIMIT_AS, set in the child
// only); running into it throws TetgenMemoryLimit.
TetgenRun run_tetgen_into(const Plc& plc, const std::string& switches, const std::function<void(int pid)>& started,
                          const std::function<TetgenArrays(const TetgenCounts&)>& place,
                          std::uint64_t memory_budget = 0);

}  // namespace meshbrep::detail
