// What memory new to a process costs on this machine (why time per element is not flat at the
// small and the largest sizes). Maps MB mebibytes of anonymous memory, 2 MiB-aligned, and
// touches one byte per 4 KiB page, ROUNDS times in fresh mappings, as 4 KiB pages
// (MADV_NOHUGEPAGE) and as transparent huge pages (MADV_HUGEPAGE; 512 pages per fault); then once
// more over the touched memory (warm). Prints microseconds per 4 KiB and per 2 MiB for each round.
// Usage: meshbrep_bench_first_touch [MB (default 64)] [ROUNDS (default 3)]
#include <sys/mman.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "util/stopwatch.hpp"

using meshbrep::Stopwatch;

namespace {

constexpr std::size_t kHuge = std::size_t(2) << 20;

// Touches BYTES at P one byte per 4 KiB page; returns the seconds taken.
double touch(volatile char* p, std::size_t bytes) {
    const Stopwatch watch;
    for (std::size_t i = 0; i < bytes; i += 4096) p[i] = 1;
    return watch.seconds();
}

void report(const char* what, double s, std::size_t bytes) {
    std::printf("%-28s %9.3f ms  %8.2f us per 4 KiB  %9.1f us per 2 MiB\n", what, s * 1e3, s * 1e6 / double(bytes / 4096),
                s * 1e6 / double(bytes / kHuge));
}

}  // namespace

int main(int argc, char** argv) {
    const long mb = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 64;
    const long rounds = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 3;
    if (mb < 2 || mb > 65536 || rounds < 1 || rounds > 100) {
        std::fprintf(stderr, "usage: meshbrep_bench_first_touch [MB 2..65536] [ROUNDS 1..100]\n");
        return 2;
    }
    const std::size_t bytes = std::size_t(mb) << 20 & ~(kHuge - 1);
    for (long r = 0; r < rounds; ++r) {
        for (int huge = 0; huge < 2; ++huge) {
            void* m = ::mmap(nullptr, bytes + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
            if (m == MAP_FAILED) {
                std::perror("mmap");
                return 1;
            }
            char* p = reinterpret_cast<char*>((reinterpret_cast<std::uintptr_t>(m) + kHuge - 1) & ~(kHuge - 1));
#ifdef MADV_HUGEPAGE
            ::madvise(p, bytes, huge ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
#endif
            char what[64];
            std::snprintf(what, sizeof what, "round %ld %s", r + 1, huge ? "2 MiB pages" : "4 KiB pages");
            report(what, touch(p, bytes), bytes);
            if (r + 1 == rounds && huge) report("warm (touched again)", touch(p, bytes), bytes);
            ::munmap(m, bytes + kHuge);
        }
    }
    return 0;
}
