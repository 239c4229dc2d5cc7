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
#include <utility>
#include <vector>

namespace meshbrep::io {

constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;

// madvise(ADVICE) on the whole ALIGN-aligned pages inside [P, P + BYTES). A hint: failure is harmless.
inline void advise_inside(const void* p, std::size_t bytes, std::uintptr_t align, int advice) {
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t b = (a + align - 1) & ~(align - 1), e = (a + bytes) & ~(align - 1);
    if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, advice);
}

// Reserves room for N items in V (std::vector or std::string) and asks for huge pages on it.
template <class V>
void reserve_huge(V& v, std::size_t n) {
    v.reserve(n);
    const std::size_t bytes = v.capacity() * sizeof(typename V::value_type);
    if (bytes < 2 * kHugePage) return;
#ifdef MADV_HUGEPAGE
    advise_inside(v.data(), bytes, kHugePage, MADV_HUGEPAGE);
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
    constexpr std::size_t huge = kHugePage;
    const std::size_t bytes = std::max<std::size_t>(n * sizeof(T), 1);
    void* p = bytes >= 2 * huge ? std::aligned_alloc(huge, (bytes + huge - 1) / huge * huge) : std::malloc(bytes);
    if (!p) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    if (bytes >= 2 * huge) ::madvise(p, (bytes + huge - 1) / huge * huge, MADV_HUGEPAGE);
#endif
    return std::unique_ptr<T[], FreeDeleter>(static_cast<T*>(p));
}

// Like reserve_huge, for a table that is big and filled at once: the capacity is rounded up so that
// the allocation spans whole 2 MiB pages (k * 2 MiB - 4 KiB asked of malloc maps k * 2 MiB, which
// the kernel aligns), and the advice covers the pages the data touch at both ends too, so that no
// part of it is first touched 4 KiB at a time (such faults cost far more per byte than huge-page
// ones, above all on a virtual machine).
template <class V>
void reserve_whole_huge(V& v, std::size_t n) {
    using T = typename V::value_type;
    constexpr std::size_t huge = kHugePage;
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge / 2) return v.reserve(n);
    v.reserve(((bytes + 4096 + huge - 1) / huge * huge - 4096) / sizeof(T));
#ifdef MADV_HUGEPAGE
    const auto p = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t b = p & ~(huge - 1), e = (p + v.capacity() * sizeof(T) + huge - 1) & ~(huge - 1);
    ::madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#endif
}

// V resized to N value-initialised items in room reserved by reserve_whole_huge.
template <class V>
void resize_whole_huge(V& v, std::size_t n) {
    reserve_whole_huge(v, n);
    v.resize(n);
}

// N uninitialised trivial T on pages fresh from the kernel (mmap), huge pages when big. Unlike
// malloc's recycled pages, they are never shared with a forked child (where every first write would
// copy a page) and they are returned at once when freed.
template <class T>
class MappedArray {
public:
    MappedArray() = default;
    explicit MappedArray(std::size_t n) : n_(n) {
        static_assert(std::is_trivial_v<T>);
        constexpr std::size_t huge = kHugePage;
        const std::size_t bytes = std::max<std::size_t>(n * sizeof(T), 1);
        if (bytes < huge / 2) {
            p_ = static_cast<T*>(std::malloc(bytes));
            if (!p_) throw std::bad_alloc();
            return;
        }
        len_ = (bytes + huge - 1) / huge * huge + huge;  // room to align to a huge page
        void* m = ::mmap(nullptr, len_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (m == MAP_FAILED) throw std::bad_alloc();
        map_ = m;
        const auto a = (reinterpret_cast<std::uintptr_t>(m) + huge - 1) & ~(huge - 1);
#ifdef MADV_HUGEPAGE
        ::madvise(reinterpret_cast<void*>(a), (bytes + huge - 1) / huge * huge, MADV_HUGEPAGE);
#endif
        p_ = reinterpret_cast<T*>(a);
    }
    MappedArray(MappedArray&& o) noexcept { swap(o); }
    MappedArray& operator=(MappedArray&& o) noexcept {
        MappedArray t(std::move(o));
        swap(t);
        return *this;
    }
    ~MappedArray() {
        if (map_) ::munmap(map_, len_);
        else std::free(p_);
    }
    T* data() const { return p_; }
    std::size_t size() const { return n_; }
    T* begin() const { return p_; }
    T* end() const { return p_ + n_; }
    T& operator[](std::size_t i) const { return p_[i]; }

private:
    void swap(MappedArray& o) noexcept {
        std::swap(p_, o.p_), std::swap(n_, o.n_), std::swap(map_, o.map_), std::swap(len_, o.len_);
    }
    T* p_ = nullptr;
    std::size_t n_ = 0;
    void* map_ = nullptr;
    std::size_t len_ = 0;
};

}  // namespace meshbrep::io
