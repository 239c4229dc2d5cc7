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
// their time on: a 4 KiB page that faults in costs 13-17 us, a 2 MiB huge page 140-200 us
// (bench/first_touch.cpp), so reading a 50k-tet MSH took 19 ms cold and 2 ms with its memory warm.
// Hence, before the read, the heap is extended (virtually: nothing is touched) by 16 times the
// file, between 64 MiB and 1 GiB, and that range asks for transparent huge pages: one fault brings
// in 2 MiB. This is glibc.malloc.hugetlb=1, which cannot be set from inside the process. Medians of
// 5 runs, extract on one thread, before and after: 50k-tet MSH 4.1 42 -> 21 ms, 85k-triangle STL
// 68 -> 48 ms, 500k-tet MSH 2.2 214 -> 181 ms, 827k-triangle STL 605 -> 530 ms, 1.36M-tet MSH 4.1
// 730 -> 635 ms; the 3.3M-triangle STL unchanged (its big tables were on huge pages already).
// Peak memory grows by a few MB (huge pages fill 2 MiB at a time): 85 -> 92 MB on the 500k-tet MSH.
// Then the top of the heap is moved up to the range's first 2 MiB boundary (advise_heap_huge), so
// that the first tables do not land on the 4 KiB pages below it: medians of 6 alternating runs,
// 9,444-triangle STL 8.2 -> 5.5 ms (read 3.3 -> 0.7 ms), 50k-tet MSH 4.1 24.4 -> 18.3 ms,
// 500k-tet MSH 4.1 203 -> 164 ms, with the run-to-run spread gone. (With that, filling a small
// file's heap ahead with MADV_POPULATE_WRITE, as before, no longer gains anything: 5.3 against
// 5.2 ms on the 9,444-triangle STL; it was dropped.)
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
// first tables that follow (the file's bytes) would land there, up to 512 page faults of ~15 us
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
        advise_heap_huge(static_cast<std::size_t>(std::clamp(kHugeHeapPerByte * size, kHugeHeapMin, kHugeHeapMax)));
#endif
    }
    MeshInput in = read_mesh(path, options);
    in.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return in;
}

}  // namespace meshbrep::cli
