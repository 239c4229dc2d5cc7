// Large buffers on transparent huge pages (madvise): first-touch page faults dominate the cost of
// reading big meshes on virtual machines; 2 MiB pages cut their number by 512. No-op when unsupported.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>

namespace meshbrep::io {

// Reserves room for N items in V (std::vector or std::string) and asks for huge pages on it.
template <class V>
void reserve_huge(V& v, std::size_t n) {
    v.reserve(n);
    const std::size_t bytes = v.capacity() * sizeof(typename V::value_type);
    constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
    if (bytes < 2 * huge) return;
    auto p = reinterpret_cast<std::uintptr_t>(v.data());
    std::uintptr_t b = (p + huge - 1) & ~(huge - 1), e = (p + bytes) & ~(huge - 1);
#ifdef MADV_HUGEPAGE
    if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#endif
}

}  // namespace meshbrep::io
