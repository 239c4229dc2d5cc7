// Open addressing with linear probing over 64-bit hashes, for the flat hash tables of the soup
// stage (the exact welds, one thread and several): each distinct key is one 32-bit value (an index into
// the caller's keys, which the caller compares). A slot also keeps 32 high hash bits, so that a
// probe reads a key only on a likely hit. The table doubles when half full, re-placing its values
// by HASH_OF(value); the value found for a key does not depend on the capacity.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "util/huge_pages.hpp"

namespace meshbrep::detail {

// The power of two at least 2N (and 64): open-addressing tables kept at most half full.
inline std::size_t hash_capacity_for(std::size_t n) { return std::bit_ceil(std::max<std::size_t>(2 * n, 64)); }

template <class HashOf>
class TaggedHashTable {
public:
    static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();

    // Room for EXPECTED values before the first doubling.
    TaggedHashTable(std::size_t expected, HashOf hash_of)
        : cap_(hash_capacity_for(expected)), slots_(io::big_vector(cap_, Slot{kEmpty, 0})), hash_of_(std::move(hash_of)) {}

    // A hint that the key with hash H is looked up soon (its slot is fetched meanwhile).
    void prefetch(std::uint64_t h) const { __builtin_prefetch(&slots_[h & (cap_ - 1)]); }

    // The value of the key with hash H for which SAME(value) holds; when there is none, VALUE,
    // which is recorded for that key.
    template <class Same>
    std::uint32_t find_or_insert(std::uint64_t h, std::uint32_t value, Same&& same) {
        if (2 * size_ >= cap_) grow();
        const auto tag = static_cast<std::uint32_t>(h >> 32);
        for (std::size_t s = h & (cap_ - 1);; s = (s + 1) & (cap_ - 1)) {
            Slot& slot = slots_[s];
            if (slot.value == kEmpty) {
                slot = {value, tag};
                ++size_;
                return value;
            }
            if (slot.tag == tag && same(slot.value)) return slot.value;
        }
    }

    void release() {
        std::vector<Slot>().swap(slots_);
        cap_ = size_ = 0;
    }

private:
    struct Slot {
        std::uint32_t value;  // kEmpty: free
        std::uint32_t tag;    // high hash bits
    };

    void grow() {
        std::vector<Slot> old = io::big_vector(2 * cap_, Slot{kEmpty, 0});
        old.swap(slots_);
        cap_ *= 2;
        for (const Slot& o : old) {
            if (o.value == kEmpty) continue;
            std::size_t s = hash_of_(o.value) & (cap_ - 1);
            while (slots_[s].value != kEmpty) s = (s + 1) & (cap_ - 1);
            slots_[s] = o;
        }
    }

    std::size_t cap_;
    std::size_t size_ = 0;
    std::vector<Slot> slots_;
    HashOf hash_of_;
};

}  // namespace meshbrep::detail
