// The LSD radix sort behind the Morton orders (of a polygon soup, of tets, of points): keys
// code << 32 | index, in index order, sorted stably by their code, so by (code, index). 10-bit
// digits: 1024 counters (4 KB) a pass, in L1 with their write streams. O(n) a pass.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "util/huge_pages.hpp"

namespace meshbrep::detail {

constexpr int kRadixDigitBits = 10;
constexpr std::size_t kRadixBuckets = std::size_t{1} << kRadixDigitBits;

// Counts CODE's DIGITS digits into COUNT (one table of kRadixBuckets per digit).
inline void count_digits(std::uint64_t code, int digits, std::uint32_t* count) {
    for (int d = 0; d < digits; ++d) ++count[d * kRadixBuckets + ((code >> (d * kRadixDigitBits)) & (kRadixBuckets - 1))];
}

// The order of the N KEYS by code: ORDER[i] = the index at position i, as ID. COUNT holds the
// digit counts of the codes (count_digits); a digit every key shares is skipped. TMP is scratch of
// N keys. The last pass writes the indices alone, straight into the order.
template <class Id>
std::vector<Id> radix_order(std::uint64_t* keys, std::uint64_t* tmp, std::size_t n, int digits,
                            std::vector<std::uint32_t>& count) {
    std::vector<int> moving;  // the digits that move something (not every key in one bucket)
    for (int d = 0; d < digits; ++d) {
        const std::uint32_t* c = count.data() + d * kRadixBuckets;
        if (std::find(c, c + kRadixBuckets, static_cast<std::uint32_t>(n)) == c + kRadixBuckets) moving.push_back(d);
    }
    std::vector<Id> order;
    io::resize_whole_huge(order, n);
    for (const int d : moving) {
        std::uint32_t* c = count.data() + d * kRadixBuckets;
        std::uint32_t sum = 0;
        for (std::size_t b = 0; b < kRadixBuckets; ++b) {
            const std::uint32_t x = c[b];
            c[b] = sum;
            sum += x;
        }
        const int shift = 32 + d * kRadixDigitBits;
        if (d == moving.back()) {
            for (std::size_t i = 0; i < n; ++i)
                order[c[(keys[i] >> shift) & (kRadixBuckets - 1)]++] = Id(static_cast<std::uint32_t>(keys[i]));
            return order;
        }
        for (std::size_t i = 0; i < n; ++i) tmp[c[(keys[i] >> shift) & (kRadixBuckets - 1)]++] = keys[i];
        std::swap(keys, tmp);
    }
    for (std::size_t i = 0; i < n; ++i) order[i] = Id(static_cast<std::uint32_t>(keys[i]));  // one code
    return order;
}

}  // namespace meshbrep::detail
