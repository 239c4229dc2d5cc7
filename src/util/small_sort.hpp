// Short sorts: one bucket of a counting sort (insertion sort for the usual few dozen items,
// std::stable_sort beyond: a vertex with a large fan, say), and the corners of a triangle.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

namespace meshbrep::detail {

template <class T, class Less>
void small_stable_sort(T* begin, T* end, Less less) {
    if (end - begin > 32) {
        std::stable_sort(begin, end, less);
        return;
    }
    for (T* i = begin + 1; i < end; ++i) {
        const T x = *i;
        T* j = i;
        for (; j > begin && less(x, j[-1]); --j) *j = j[-1];
        *j = x;
    }
}

// The corners of a triangle in increasing order: the key of a face whatever its orientation.
inline std::array<std::uint32_t, 3> sorted3(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a > b) std::swap(a, b);
    if (b > c) std::swap(b, c);
    if (a > b) std::swap(a, b);
    return {a, b, c};
}

}  // namespace meshbrep::detail
