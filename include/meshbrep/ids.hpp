// Typed dense ids, id-indexed vectors and CSR lists: the table vocabulary of the whole library.
// A TE id cannot be passed where a TF id is expected; ids are positions in their tables.
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace meshbrep {

// The one "no such entity" value of every 32-bit index: an invalid Id, an unset slot of a table.
inline constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

template <class Kind>
struct Id {
    std::uint32_t value = kNone;
    constexpr Id() = default;
    constexpr explicit Id(std::uint32_t v) : value(v) {}
    constexpr bool valid() const { return value != kNone; }
    friend constexpr auto operator<=>(Id, Id) = default;
};

using MeshVertexId = Id<struct MeshVertexTag>;  // MV
using MeshEdgeId = Id<struct MeshEdgeTag>;      // ME
using MeshFaceId = Id<struct MeshFaceTag>;      // MF (triangle)
using CellId = Id<struct CellTag>;              // volume cell
using VertexId = Id<struct VertexTag>;          // TV
using EdgeId = Id<struct EdgeTag>;              // TE
using LoopId = Id<struct LoopTag>;              // TL
using FaceId = Id<struct FaceTag>;              // TF
using ShellId = Id<struct ShellTag>;            // TS
using RegionId = Id<struct RegionTag>;          // TR

// The ids first .. last-1 of one kind, for range-for: `for (FaceId f : brep.face_loops.ids())`.
template <class I>
class IdRange {
public:
    class iterator {
    public:
        using value_type = I;
        using difference_type = std::ptrdiff_t;
        constexpr iterator() = default;
        constexpr explicit iterator(std::uint32_t v) : v_(v) {}
        constexpr I operator*() const { return I(v_); }
        constexpr iterator& operator++() { ++v_; return *this; }
        constexpr iterator operator++(int) { iterator t = *this; ++v_; return t; }
        friend constexpr bool operator==(iterator, iterator) = default;

    private:
        std::uint32_t v_ = 0;
    };
    constexpr IdRange(std::uint32_t first, std::uint32_t last) : first_(first), last_(last) {}
    constexpr explicit IdRange(std::size_t n) : first_(0), last_(static_cast<std::uint32_t>(n)) {}
    constexpr iterator begin() const { return iterator(first_); }
    constexpr iterator end() const { return iterator(last_); }
    constexpr std::size_t size() const { return last_ - first_; }

private:
    std::uint32_t first_, last_;
};

// A std::vector indexed by one kind of id.
template <class I, class T>
class IdVector {
public:
    IdVector() = default;
    explicit IdVector(std::size_t n, const T& v = T()) : items_(n, v) {}
    T& operator[](I i) { return items_[i.value]; }
    const T& operator[](I i) const { return items_[i.value]; }
    std::size_t size() const { return items_.size(); }
    bool empty() const { return items_.empty(); }
    void push_back(const T& v) { items_.push_back(v); }
    void resize(std::size_t n, const T& v = T()) { items_.resize(n, v); }
    void reserve(std::size_t n) { items_.reserve(n); }
    void clear() { items_.clear(); }
    I next_id() const { return I(static_cast<std::uint32_t>(items_.size())); }
    IdRange<I> ids() const { return IdRange<I>(items_.size()); }
    auto begin() { return items_.begin(); }
    auto end() { return items_.end(); }
    auto begin() const { return items_.begin(); }
    auto end() const { return items_.end(); }
    std::vector<T>& raw() { return items_; }
    const std::vector<T>& raw() const { return items_; }
    friend bool operator==(const IdVector&, const IdVector&) = default;

private:
    std::vector<T> items_;
};

// Variable-length rows: row r holds items[offsets[r] .. offsets[r+1]).
template <class I, class T>
class CsrList {
public:
    CsrList() : offsets_{0} {}
    std::size_t size() const { return offsets_.size() - 1; }
    bool empty() const { return size() == 0; }
    std::span<const T> operator[](I i) const {
        return {items_.data() + offsets_[i.value], items_.data() + offsets_[i.value + 1]};
    }
    std::span<T> operator[](I i) {
        return {items_.data() + offsets_[i.value], items_.data() + offsets_[i.value + 1]};
    }
    std::size_t row_size(I i) const { return offsets_[i.value + 1] - offsets_[i.value]; }
    IdRange<I> ids() const { return IdRange<I>(size()); }
    // Appends one row; returns its id.
    template <class Range>
    I push_row(const Range& row) {
        for (const auto& x : row) items_.push_back(x);
        offsets_.push_back(static_cast<std::uint32_t>(items_.size()));
        return I(static_cast<std::uint32_t>(offsets_.size() - 2));
    }
    // Incremental building: push items, then close the row.
    void push_item(const T& x) { items_.push_back(x); }
    I close_row() {
        offsets_.push_back(static_cast<std::uint32_t>(items_.size()));
        return I(static_cast<std::uint32_t>(offsets_.size() - 2));
    }
    void clear() { offsets_.assign(1, 0); items_.clear(); }
    const std::vector<std::uint32_t>& offsets() const { return offsets_; }
    const std::vector<T>& items() const { return items_; }
    std::vector<std::uint32_t>& offsets() { return offsets_; }
    std::vector<T>& items() { return items_; }
    friend bool operator==(const CsrList&, const CsrList&) = default;

private:
    std::vector<std::uint32_t> offsets_;
    std::vector<T> items_;
};

}  // namespace meshbrep
