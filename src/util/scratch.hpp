// Scratch memory for the temporary tables of a computation in stages: blocks of pages mapped once
// (MappedArray) and handed out again after each stage, so that a later stage's tables reuse the
// pages an earlier one touched. Freed and allocated again, a big table costs its first-touch page
// faults again (glibc returns large blocks to the kernel on free), and on a virtual machine those
// cost about as much as filling the table.
#pragma once

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "util/huge_pages.hpp"

namespace meshbrep::io {

class Scratch {
public:
    // The tables taken while a Frame lives are given back when it ends; frames nest.
    class Frame {
    public:
        explicit Frame(Scratch& s) : s_(s), block_(s.block_), used_(s.used_) {}
        Frame(const Frame&) = delete;
        Frame& operator=(const Frame&) = delete;
        ~Frame() { s_.block_ = block_, s_.used_ = used_; }

    private:
        Scratch& s_;
        std::size_t block_, used_;
    };

    // Room for N T (64-byte aligned), uninitialised (T trivially copyable: items are written by
    // assignment before they are read), valid until the innermost Frame ends. From one thread at a
    // time; the memory may be used by any.
    template <class T>
    T* take(std::size_t n) {
        static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
        const std::size_t bytes = (std::max<std::size_t>(n * sizeof(T), 1) + 63) & ~std::size_t(63);
        while (block_ < blocks_.size() && used_ + bytes > blocks_[block_].size()) ++block_, used_ = 0;
        if (block_ == blocks_.size()) {
            // Only the pages written are ever touched, so a block is made roomy (address space is
            // cheap): room for the tables that come with this one and for later, bigger stages;
            // just this table's when that much cannot be mapped.
            std::size_t total = 0;
            for (const auto& b : blocks_) total += b.size();
            try {
                blocks_.emplace_back(std::max({4 * bytes, 2 * total, std::size_t(kHugePage)}));
            } catch (const std::bad_alloc&) {
                blocks_.emplace_back(bytes);
            }
            used_ = 0;
        }
        T* p = reinterpret_cast<T*>(blocks_[block_].data() + used_);
        used_ += bytes;
        return p;
    }

private:
    std::vector<MappedArray<std::byte>> blocks_;
    std::size_t block_ = 0, used_ = 0;  // the next free byte: in blocks_[block_], at used_
};

}  // namespace meshbrep::io
