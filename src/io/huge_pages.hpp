// Large buffers on transparent huge pages (madvise): first-touch page faults dominate the cost of
// reading big meshes on virtual machines; 2 MiB pages cut their number by 512. No-op when unsupported.
#pragma once

#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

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

// A vector of N copies of X on huge pages where they help (for tables filled once, then used).
template <class T>
std::vector<T> big_vector(std::size_t n, const T& x = T()) {
    std::vector<T> out;
    reserve_huge(out, n);
    out.assign(n, x);
    return out;
}

// An uninitialised array of N trivial T on huge pages (when big): for tables that are filled
// before they are read, so that neither vector's zero fill nor 4 KiB page faults are paid.
struct FreeDeleter {
    void operator()(void* p) const { std::free(p); }
};
template <class T>
std::unique_ptr<T[], FreeDeleter> uninitialized_huge(std::size_t n) {
    static_assert(std::is_trivial_v<T>);
    constexpr std::size_t huge = std::size_t(2) << 20;
    const std::size_t bytes = std::max<std::size_t>(n * sizeof(T), 1);
    void* p = bytes >= 2 * huge ? std::aligned_alloc(huge, (bytes + huge - 1) / huge * huge) : std::malloc(bytes);
    if (!p) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    if (bytes >= 2 * huge) ::madvise(p, (bytes + huge - 1) / huge * huge, MADV_HUGEPAGE);
#endif
    return std::unique_ptr<T[], FreeDeleter>(static_cast<T*>(p));
}

}  // namespace meshbrep::io
