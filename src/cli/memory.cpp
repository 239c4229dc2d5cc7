#include "cli/memory.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <filesystem>

#include "util/huge_pages.hpp"
#include "util/stopwatch.hpp"

namespace meshbrep::cli {

namespace {

// On virtual machines, memory new to the process is what small and mid-size inputs mostly spend
// their time on: every 4 KiB page that faults in costs more than the reading of it, and a 2 MiB
// huge page costs far less per byte (bench/first_touch.cpp measures both), so a read with its
// memory warm is many times faster than the same read cold.
// Hence, before the read, the heap is extended (virtually: nothing is touched) by 16 times the
// file, between 64 MiB and 1 GiB, and that range asks for transparent huge pages: one fault brings
// in 2 MiB. This is glibc.malloc.hugetlb=1, which cannot be set from inside the process. Inputs
// whose big tables get huge pages anyway gain nothing; the peak memory grows a little, as huge
// pages fill 2 MiB at a time.
// Then the top of the heap is moved up to the range's first 2 MiB boundary (advise_heap_huge), so
// that the first tables do not land on the 4 KiB pages below it, whose faults would dominate
// (and vary from run to run) on small inputs. With that, filling a small file's heap ahead with
// MADV_POPULATE_WRITE gains nothing, so it is not done.
// Under a sanitizer, malloc is the sanitizer's own: none of this applies (and a 1 GiB block would
// only cost it shadow memory).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kOwnHeap = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
constexpr bool kOwnHeap = false;
#else
constexpr bool kOwnHeap = true;
#endif
#else
constexpr bool kOwnHeap = true;
#endif
constexpr std::uintmax_t kHugeHeapPerByte = 16;
constexpr std::uintmax_t kHugeHeapMin = std::uintmax_t(64) << 20;
constexpr std::uintmax_t kHugeHeapMax = (std::uintmax_t(1) << 30) - (std::uintmax_t(1) << 20);  // below the mmap threshold

#ifdef MADV_HUGEPAGE
// Takes BYTES from the heap and frees them again (they stay: configure_heap never trims), asks for
// huge pages from the block's first 2 MiB boundary on, and moves the top of the heap up to that
// boundary: the memory between the block's start and the boundary would keep 4 KiB pages, and the
// first tables that follow (the file's bytes) would land there, up to 512 page faults of 4 KiB
// in every run whatever its size. The gap goes to a block that is never freed and never touched
// past its header. (glibc carves it from the top of the heap: a chunk is a 16-byte header, then
// the memory malloc returns. Were it placed elsewhere, the tables start below the boundary, as
// without it.) The advice comes first: the first write past the boundary, the header of the
// heap's top, then faults in a huge page, where a 4 KiB page would keep its whole 2 MiB on 4 KiB.
void advise_heap_huge(std::size_t bytes) {
    constexpr std::uintptr_t huge = io::kHugePage;
    constexpr std::uintptr_t header = 2 * sizeof(std::size_t);
    void* block = std::malloc(bytes);
    if (!block) return;
    const auto at = reinterpret_cast<std::uintptr_t>(block);
    const std::uintptr_t chunk = at - header, boundary = (chunk + huge - 1) & ~(huge - 1);
    const std::uintptr_t end = (at + bytes) & ~(huge - 1);
    std::free(block);
    if (end <= boundary) return;
    ::madvise(reinterpret_cast<void*>(boundary), end - boundary, MADV_HUGEPAGE);
    static void* gap = nullptr;  // the heap below BOUNDARY, for good
    if (!gap && boundary - chunk >= 4096) gap = std::malloc(boundary - chunk - header / 2);  // a chunk of boundary - chunk bytes
}
#endif

}  // namespace

void configure_heap() {
    // The stages allocate and free tables of tens of MB one after another. glibc would mmap each
    // and unmap it when freed, so the next stage faults in (and the kernel zeroes) fresh pages:
    // a large part of the CPU time of a surface extraction on a virtual machine. Blocks up to 1 GiB
    // come from the heap instead, and freed memory stays for the next stage (at the cost of a
    // higher peak memory).
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, INT_MAX);
}

MeshInput read_input(const std::string& path, const ReadOptions& options) {
    const Stopwatch watch;
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);  // errors are read_mesh's to report
    if (kOwnHeap && !ec) {
#ifdef MADV_HUGEPAGE
        // virtual: malloc extends the heap, nothing is touched
        advise_heap_huge(static_cast<std::size_t>(std::clamp(kHugeHeapPerByte * size, kHugeHeapMin, kHugeHeapMax)));
#endif
    }
    MeshInput in = read_mesh(path, options);
    in.report.seconds = watch.seconds();
    return in;
}

}  // namespace meshbrep::cli
