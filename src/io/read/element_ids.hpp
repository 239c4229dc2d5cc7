// The element tags of an MSH file and what each became, for $ElementData: the CellId of a volume
// cell, or "not a cell" (a facet, a line, a point). Stored as runs of consecutive tags, as Gmsh
// numbers its elements, so a whole file's elements usually take a few runs; O(log runs) a lookup.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "meshbrep/ids.hpp"

namespace meshbrep::io {

class ElementIds {
public:
    static constexpr std::uint32_t kNotCell = kNone - 1;

    // Element TAG became cell CELL (its position in the cells table), or kNotCell.
    void add(std::int64_t tag, std::uint32_t cell) {
        if (!runs_.empty()) {
            Run& r = runs_.back();
            const bool next_tag = tag > r.first && static_cast<std::uint64_t>(tag) - static_cast<std::uint64_t>(r.first) == r.count;
            const bool next_cell = cell == kNotCell ? r.cell == kNotCell
                                                    : r.cell != kNotCell && cell - r.cell == r.count;
            if (next_tag && next_cell) {
                ++r.count;
                return;
            }
        }
        runs_.push_back({tag, 1, cell});
    }
    // Appends the runs of a later piece of the table whose cells were numbered from 0 in it:
    // they are CELL_OFFSET and on here.
    void append(const ElementIds& later, std::uint32_t cell_offset) {
        for (Run r : later.runs_) {
            if (r.cell != kNotCell) r.cell += cell_offset;
            runs_.push_back(r);
        }
    }
    // Sorts the runs by tag; call once after the last add, before find.
    void finalize() {
        std::sort(runs_.begin(), runs_.end(), [](const Run& a, const Run& b) { return a.first < b.first; });
        sorted_ = true;
    }
    bool finalized() const { return sorted_; }
    // The cell of element TAG (runs of distinct tags do not overlap), kNotCell, or kNone for a tag the file does not have.
    std::uint32_t find(std::int64_t tag) const {
        auto it = std::upper_bound(runs_.begin(), runs_.end(), tag, [](std::int64_t t, const Run& r) { return t < r.first; });
        if (it == runs_.begin()) return kNone;
        --it;
        const auto off = static_cast<std::uint64_t>(tag) - static_cast<std::uint64_t>(it->first);
        if (off >= it->count) return kNone;
        return it->cell == kNotCell ? kNotCell : it->cell + static_cast<std::uint32_t>(off);
    }

private:
    struct Run {
        std::int64_t first;   // the first tag of the run
        std::uint64_t count;  // tags first, first + 1, ...
        std::uint32_t cell;   // the cell of the first tag (the others follow), or kNotCell for all
    };
    std::vector<Run> runs_;
    bool sorted_ = false;
};

}  // namespace meshbrep::io
