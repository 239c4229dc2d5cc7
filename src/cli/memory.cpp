#include "cli/memory.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <filesystem>

namespace meshbrep::cli {

namespace {

// Heap populated before the read of a small file: four times the file (about what its first tables
// take), for files of 64 KiB to 1 MiB. On the VMs measured, memory new to the process costs far
// more when its pages fault in one at a time than when one madvise(MADV_POPULATE_WRITE) fills them:
// extract on a 9,444-triangle STL took 12.6 ms instead of 15.0 (medians of 21 runs), populating
// included. Larger files gained nothing: 4 MiB populated ahead of a 500k-tet MSH made its read
// about 25% slower, which is why the population is for small files only.
constexpr std::uintmax_t kPrefaultPerByte = 4;
constexpr std::uintmax_t kPrefaultMax = std::uintmax_t(4) << 20;
constexpr std::uintmax_t kPrefaultMin = std::uintmax_t(256) << 10;

void prefault_heap(std::size_t bytes) {
#ifdef MADV_POPULATE_WRITE
    char* block = static_cast<char*>(std::malloc(bytes));
    if (!block) return;
    constexpr std::uintptr_t page = 4096;
    const auto b = (reinterpret_cast<std::uintptr_t>(block) + page - 1) & ~(page - 1);
    const auto e = (reinterpret_cast<std::uintptr_t>(block) + bytes) & ~(page - 1);
    if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_POPULATE_WRITE);  // a hint: failure is harmless
    std::free(block);  // stays in the heap (configure_heap) for the tables that follow
#else
    (void)bytes;
#endif
}

}  // namespace

void configure_heap() {
    // The stages allocate and free tables of tens of MB one after another. glibc would mmap each
    // and unmap it when freed, so the next stage faults in (and the kernel zeroes) fresh pages:
    // a third of the CPU time of a surface extraction on this kind of VM. Blocks up to 1 GiB come
    // from the heap instead, and freed memory stays for the next stage (peak memory about +20%).
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, INT_MAX);
}

MeshInput read_input(const std::string& path, const ReadOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);  // errors are read_mesh's to report
    const std::uintmax_t heap = ec ? 0 : kPrefaultPerByte * size;
    if (heap >= kPrefaultMin && heap <= kPrefaultMax) prefault_heap(static_cast<std::size_t>(heap));
    MeshInput in = read_mesh(path, options);
    in.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return in;
}

}  // namespace meshbrep::cli
