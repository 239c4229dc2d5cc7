// Stable sort of a short range, such as one bucket of a counting sort: insertion sort for the
// usual few dozen items, std::stable_sort beyond (a vertex with a large fan, say).
#pragma once

#include <algorithm>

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

}  // namespace meshbrep::detail
