// Shared pieces of the volume readers: element kinds (corner count, name), a VolumeMesh builder that
// counts what it keeps and skips, and a file-index -> node map for sparse node tags. O(1) per item.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "util/huge_pages.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/read.hpp"

namespace meshbrep::io {

// Corner orders (mesh.hpp): tet, hex and pyramid are the same in Gmsh and VTK. The wedge is stored
// in Gmsh's orientation (triangle 0,1,2 seen from 3,4,5 is counter-clockwise: positive volume of
// the corner tet 0123), which MFEM, Medit and Abaqus share; VTK's wedge has 0,1,2 clockwise seen
// from the top, so VTK/VTU wedges are read through kVtkWedgeToGmsh.
inline constexpr int kVtkWedgeToGmsh[6] = {0, 2, 1, 3, 5, 4};

// What one element of a file becomes: a cell, a facet (tri/quad), or something skipped.
enum class ElementClass : std::uint8_t { cell, facet, skipped };

struct ElementKind {
    ElementClass cls = ElementClass::skipped;
    CellType cell = CellType::tet;  // when cls == cell
    int corners = 0;                // corner nodes kept (cells, facets)
    int nodes = 0;                  // nodes stored in the file (>= corners); 0: unknown
    const char* name = "?";         // e.g. "tet10", "tri3", "line2"
};

inline ElementKind cell_kind(CellType t, int nodes, const char* name) {
    return {ElementClass::cell, t, corner_count(t), nodes, name};
}
inline ElementKind facet_kind(int corners, int nodes, const char* name) {
    return {ElementClass::facet, CellType::tet, corners, nodes, name};
}
inline ElementKind skipped_kind(int nodes, const char* name) { return {ElementClass::skipped, CellType::tet, 0, nodes, name}; }

// Minimal bytes one record of N numbers can occupy in ASCII ("d " per number) — bounds reserves.
inline std::uint64_t bound_count(std::uint64_t count, std::uint64_t remaining_bytes, std::uint64_t min_bytes_per_record) {
    if (min_bytes_per_record == 0) min_bytes_per_record = 1;
    return std::min(count, remaining_bytes / min_bytes_per_record + 1);
}

// Builds a VolumeMesh; file nodes are addressed by their 0-based position in the points table.
class VolumeBuilder {
public:
    VolumeMesh mesh;
    std::map<std::string, std::uint64_t> counts;    // element counts per type name as read
    std::map<std::string, std::uint64_t> skipped;   // skipped element counts per type name

    void reserve_points(std::uint64_t n) { grow(mesh.points.raw(), static_cast<std::size_t>(n)); }
    void add_point(double x, double y, double z) { mesh.points.push_back({x, y, z}); }
    // Room for n more cells of `corners` corners (n must already be bounded by the file size).
    // Grows geometrically, so many small blocks stay linear; big tables go on huge pages.
    void reserve_cells(std::uint64_t n, int corners = 4) {
        grow(mesh.cell_type.raw(), static_cast<std::size_t>(n));
        grow(mesh.cell_tag.raw(), static_cast<std::size_t>(n));
        grow(mesh.cell_nodes.offsets(), static_cast<std::size_t>(n));
        grow(mesh.cell_nodes.items(), static_cast<std::size_t>(n) * static_cast<std::size_t>(corners));
    }
    template <class V>
    static void grow(V& v, std::size_t extra) {
        if (v.size() + extra > v.capacity()) reserve_huge(v, std::max(v.size() + extra, 2 * v.capacity()));
    }

    // nodes: 0-based point indices, already checked against the points table.
    void add_cell(CellType t, const std::uint32_t* nodes, Tag tag) {
        int n = corner_count(t);
        mesh.cell_type.push_back(t);
        for (int i = 0; i < n; ++i) mesh.cell_nodes.push_item(MeshVertexId(nodes[i]));
        mesh.cell_nodes.close_row();
        mesh.cell_tag.push_back(tag);
    }
    void add_facet(int corners, const std::uint32_t* nodes, Tag tag) {
        for (int i = 0; i < corners; ++i) mesh.facet_nodes.push_item(MeshVertexId(nodes[i]));
        mesh.facet_nodes.close_row();
        mesh.facet_tag.push_back(tag);
    }
    // Adds an element of the given kind (corner nodes first in `nodes`).
    void add(const ElementKind& k, const std::uint32_t* nodes, Tag tag) {
        if (k.cls == ElementClass::cell) add_cell(k.cell, nodes, tag);
        else if (k.cls == ElementClass::facet) add_facet(k.corners, nodes, tag);
        count(k);
    }
    // Counted by name pointer (kind names are string literals): no string or map work per element.
    void count(const ElementKind& k, std::uint64_t n = 1) { add_fast(k.name, k.cls == ElementClass::skipped, n); }

    // Appends O's cells, facets and counts after this builder's: O holds a later piece of a table
    // parsed on another thread (and no points).
    void append(VolumeBuilder&& o) {
        append_rows(mesh.cell_nodes, o.mesh.cell_nodes);
        append_all(mesh.cell_type.raw(), o.mesh.cell_type.raw());
        append_all(mesh.cell_tag.raw(), o.mesh.cell_tag.raw());
        append_rows(mesh.facet_nodes, o.mesh.facet_nodes);
        append_all(mesh.facet_tag.raw(), o.mesh.facet_tag.raw());
        for (const auto& [name, n] : o.counts) counts[name] += n;
        for (const auto& [name, n] : o.skipped) skipped[name] += n;
        for (const auto& f : o.fast_) add_fast(f.name, f.skipped, f.n);
    }

    // Moves the mesh and counts into a MeshInput; notes the skipped element kinds.
    MeshInput finish(std::string format, std::vector<std::string> notes = {}) {
        for (const auto& f : fast_) {
            counts[f.name] += f.n;
            if (f.skipped) skipped[f.name] += f.n;
        }
        fast_.clear();
        MeshInput in;
        in.report.format = std::move(format);
        in.report.elements = std::move(counts);
        in.report.notes = std::move(notes);
        for (const auto& [name, n] : skipped)
            in.report.notes.push_back("skipped " + std::to_string(n) + " " + name + " element" + (n == 1 ? "" : "s") +
                                      " (not a volume cell or surface facet)");
        in.mesh = std::move(mesh);
        return in;
    }

private:
    struct FastCount {
        const char* name;
        bool skipped;
        std::uint64_t n;
    };
    void add_fast(const char* name, bool is_skipped, std::uint64_t n) {
        for (auto& f : fast_)
            if (f.name == name) { f.n += n; return; }
        fast_.push_back({name, is_skipped, n});
    }
    template <class V>
    static void append_all(V& to, const V& from) {
        grow(to, from.size());
        to.insert(to.end(), from.begin(), from.end());
    }
    template <class Csr>
    static void append_rows(Csr& to, const Csr& from) {
        const auto base = static_cast<std::uint32_t>(to.items().size());
        append_all(to.items(), from.items());
        grow(to.offsets(), from.size());
        for (std::size_t r = 1; r < from.offsets().size(); ++r) to.offsets().push_back(base + from.offsets()[r]);
    }
    std::vector<FastCount> fast_;
};

// Maps the node numbers used in a file (any int64, possibly sparse) to 0-based point positions.
// Dense table when the numbers are compact, else a sorted table searched by bisection.
class NodeMap {
public:
    void add(std::int64_t file_id, std::uint32_t index) { pairs_.emplace_back(file_id, index); }
    // Room for N more (file id, index) pairs, to be filled in place (readers parsing on threads).
    std::pair<std::int64_t, std::uint32_t>* append(std::size_t n) {
        reserve(pairs_.size() + n);
        pairs_.resize(pairs_.size() + n);
        return pairs_.data() + (pairs_.size() - n);
    }
    // Drops the last N pairs (a parallel parse that gave up).
    void drop_last(std::size_t n) { pairs_.resize(pairs_.size() - n); }
    void reserve(std::size_t n) {  // geometric, so many small blocks stay linear
        if (n > pairs_.capacity()) reserve_huge(pairs_, std::max(n, 2 * pairs_.capacity()));
    }
    std::size_t size() const { return pairs_.size(); }

    // Returns false (and the duplicated id) when a node number occurs twice.
    bool finalize(std::int64_t& duplicate) {
        if (pairs_.empty()) return true;
        std::int64_t lo = pairs_[0].first, hi = pairs_[0].first;
        bool sorted = true;
        for (std::size_t i = 1; i < pairs_.size(); ++i) {
            lo = std::min(lo, pairs_[i].first);
            hi = std::max(hi, pairs_[i].first);
            if (pairs_[i].first <= pairs_[i - 1].first) sorted = false;
        }
        std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
        if (span < 4 * static_cast<std::uint64_t>(pairs_.size()) + 1024) {
            base_ = lo;
            dense_.assign(static_cast<std::size_t>(span + 1), kNone);
            for (auto [id, ix] : pairs_) {
                auto& slot = dense_[static_cast<std::size_t>(id - lo)];
                if (slot != kNone) { duplicate = id; return false; }
                slot = ix;
            }
            pairs_.clear();
            pairs_.shrink_to_fit();
            is_dense_ = true;
            return true;
        }
        if (!sorted) std::sort(pairs_.begin(), pairs_.end());
        for (std::size_t i = 1; i < pairs_.size(); ++i)
            if (pairs_[i].first == pairs_[i - 1].first) { duplicate = pairs_[i].first; return false; }
        return true;
    }
    // The 0-based point of a file node number, or kNone.
    std::uint32_t find(std::int64_t id) const {
        if (is_dense_) {
            if (id < base_) return kNone;
            std::uint64_t off = static_cast<std::uint64_t>(id) - static_cast<std::uint64_t>(base_);
            return off < dense_.size() ? dense_[static_cast<std::size_t>(off)] : kNone;
        }
        auto it = std::lower_bound(pairs_.begin(), pairs_.end(), std::pair<std::int64_t, std::uint32_t>(id, 0));
        return it != pairs_.end() && it->first == id ? it->second : kNone;
    }

private:
    std::vector<std::pair<std::int64_t, std::uint32_t>> pairs_;
    std::vector<std::uint32_t> dense_;
    std::int64_t base_ = 0;
    bool is_dense_ = false;
};

// Largest number of points/cells a table may hold (ids are 32-bit, one value is "invalid").
inline constexpr std::uint64_t kMaxTableSize = 0xfffffffeull;

// Element type numbers of the writers: Gmsh MSH element types and VTK cell types of each cell kind.
inline constexpr int gmsh_cell_type(CellType t) {
    switch (t) {
        case CellType::tet: return 4;
        case CellType::hex: return 5;
        case CellType::wedge: return 6;
        case CellType::pyramid: return 7;
    }
    return 0;
}
inline constexpr std::uint8_t vtk_cell_type(CellType t) {
    switch (t) {
        case CellType::tet: return 10;
        case CellType::hex: return 12;
        case CellType::wedge: return 13;
        case CellType::pyramid: return 14;
    }
    return 0;
}

}  // namespace meshbrep::io
