#include "cli/memory.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <filesystem>

#include "io/huge_pages.hpp"

namespace meshbrep::cli {

namespace {

// On the VMs measured, memory new to the process is what small and mid-size inputs mostly spend
// their time on: a 4 KiB page that faults in costs about 15 us, so reading a 50k-tet MSH took 19 ms
// cold and 2 ms with its memory warm. Two remedies, both before the read:
//
// - The heap is extended (virtually: nothing is touched) by 16 times the file, between 64 MiB and
//   1 GiB, and that range asks for transparent huge pages: then one fault brings in 2 MiB. This is
//   glibc.malloc.hugetlb=1, which cannot be set from inside the process. Medians of 5 runs, extract
//   on one thread, before and after: 50k-tet MSH 4.1 42 -> 21 ms, 85k-triangle STL 68 -> 48 ms,
//   500k-tet MSH 2.2 214 -> 181 ms, 827k-triangle STL 605 -> 530 ms, 1.36M-tet MSH 4.1 730 -> 635 ms;
//   the 3.3M-triangle STL unchanged (its big tables were on huge pages already). Peak memory grows
//   by a few MB (huge pages fill 2 MiB at a time): 85 -> 92 MB on the 500k-tet MSH.
// - A small file (64 KiB to 1 MiB) also gets four times its size of heap filled at once with
//   madvise(MADV_POPULATE_WRITE): extract on a 9,444-triangle STL 7.6 -> 7.1 ms (8.6 without
//   either). (4 MiB filled ahead of a 500k-tet MSH made its read slower, hence small files only.)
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
constexpr std::uintmax_t kPrefaultPerByte = 4;
constexpr std::uintmax_t kPrefaultMax = std::uintmax_t(4) << 20;
constexpr std::uintmax_t kPrefaultMin = std::uintmax_t(256) << 10;

// Takes BYTES from the heap, gives the ALIGN-aligned inside of the block ADVICE, and frees it again:
// the block stays in the heap (configure_heap: never trimmed) for the tables that follow.
void advise_heap(std::size_t bytes, std::uintptr_t align, int advice) {
    void* block = std::malloc(bytes);
    if (!block) return;
    io::advise_inside(block, bytes, align, advice);
    std::free(block);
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
    if (kOwnHeap && !ec) {
#ifdef MADV_HUGEPAGE
        // virtual: malloc extends the heap, nothing is touched
        advise_heap(static_cast<std::size_t>(std::clamp(kHugeHeapPerByte * size, kHugeHeapMin, kHugeHeapMax)),
                    io::kHugePage, MADV_HUGEPAGE);
#endif
#ifdef MADV_POPULATE_WRITE
        const std::uintmax_t heap = kPrefaultPerByte * size;
        if (heap >= kPrefaultMin && heap <= kPrefaultMax) advise_heap(static_cast<std::size_t>(heap), 4096, MADV_POPULATE_WRITE);
#endif
    }
    MeshInput in = read_mesh(path, options);
    in.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return in;
}

}  // namespace meshbrep::cli
