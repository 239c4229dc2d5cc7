// Shared by the VTK legacy and VTU readers: VTK cell types, cell-data arrays and the choice of the
// region array, and turning (connectivity, offsets, types) into VolumeMesh cells. O(cells + nodes).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "io/cell_kinds.hpp"

namespace meshbrep::io {

// One VTK cell type; reorder (when non-null) maps our corner i to the file's node reorder[i].
struct VtkKind {
    ElementKind kind;
    const int* reorder = nullptr;
    bool fixed = true;  // the type has exactly kind.nodes nodes
};

inline VtkKind vtk_kind(std::int64_t type) {
    static constexpr int pixel[4] = {0, 1, 3, 2};
    static constexpr int voxel[8] = {0, 1, 3, 2, 4, 5, 7, 6};
    switch (type) {
        case 1: return {skipped_kind(1, "point")};
        case 2: return {skipped_kind(0, "poly-vertex"), nullptr, false};
        case 3: return {skipped_kind(2, "line2")};
        case 4: return {skipped_kind(0, "polyline"), nullptr, false};
        case 5: return {facet_kind(3, 3, "tri3")};
        case 6: return {skipped_kind(0, "triangle-strip"), nullptr, false};
        case 7: return {skipped_kind(0, "polygon"), nullptr, false};
        case 8: return {facet_kind(4, 4, "pixel"), pixel};
        case 9: return {facet_kind(4, 4, "quad4")};
        case 10: return {cell_kind(CellType::tet, 4, "tet4")};
        case 11: return {cell_kind(CellType::hex, 8, "voxel"), voxel};
        case 12: return {cell_kind(CellType::hex, 8, "hex8")};
        case 13: return {cell_kind(CellType::wedge, 6, "wedge6"), kVtkWedgeToGmsh};
        case 14: return {cell_kind(CellType::pyramid, 5, "pyramid5")};
        case 21: return {skipped_kind(3, "line3")};
        case 22: return {facet_kind(3, 6, "tri6")};
        case 23: return {facet_kind(4, 8, "quad8")};
        case 24: return {cell_kind(CellType::tet, 10, "tet10")};
        case 25: return {cell_kind(CellType::hex, 20, "hex20")};
        case 26: return {cell_kind(CellType::wedge, 15, "wedge15"), kVtkWedgeToGmsh};
        case 27: return {cell_kind(CellType::pyramid, 13, "pyramid13")};
        case 28: return {facet_kind(4, 9, "quad9")};
        case 29: return {cell_kind(CellType::hex, 27, "hex27")};
        case 32: return {cell_kind(CellType::wedge, 18, "wedge18"), kVtkWedgeToGmsh};
        default: return {skipped_kind(0, "unsupported"), nullptr, false};
    }
}

// A cell-data array (one value per cell and component).
struct VtkArray {
    std::string name;
    std::uint64_t components = 1;
    bool integer = false;  // stored with an integer type
    std::vector<double> values;
    std::uint64_t line = 0;
};

// The index of the region array in ARRAYS, or -1 for none. Throws when REQUESTED names no array.
inline long pick_region_array(const std::vector<VtkArray>& arrays, const std::string& requested, std::uint64_t ncells,
                              const std::string& file) {
    auto usable = [&](const VtkArray& a) { return a.components == 1 && a.values.size() == ncells; };
    if (!requested.empty()) {
        for (std::size_t i = 0; i < arrays.size(); ++i)
            if (arrays[i].name == requested) {
                if (!usable(arrays[i]))
                    throw IoError(file, arrays[i].line, "cell-data array '" + requested + "' is not one value per cell");
                return static_cast<long>(i);
            }
        std::string have;
        for (const auto& a : arrays) have += (have.empty() ? "" : ", ") + a.name;
        throw IoError(file, 0, "no cell-data array named '" + requested + "' (arrays: " + (have.empty() ? "none" : have) + ")");
    }
    for (const char* name : {"region", "material", "gmsh:physical", "medit:ref"})
        for (std::size_t i = 0; i < arrays.size(); ++i)
            if (arrays[i].name == name && usable(arrays[i])) return static_cast<long>(i);
    for (std::size_t i = 0; i < arrays.size(); ++i)
        if (arrays[i].integer && usable(arrays[i])) return static_cast<long>(i);
    return -1;
}

// Adds the cells of a VTK unstructured grid. offsets has ncells+1 entries (first 0) into conn.
inline void add_vtk_cells(VolumeBuilder& b, const std::string& file, const std::vector<std::int64_t>& conn,
                          const std::vector<std::int64_t>& offsets, const std::vector<std::int64_t>& types,
                          const std::vector<VtkArray>& arrays, const std::string& requested, std::uint64_t cells_line,
                          std::vector<std::string>& notes) {
    std::uint64_t ncells = types.size();
    if (offsets.size() != ncells + 1)
        throw IoError(file, cells_line, "number of cells (" + std::to_string(offsets.size() - 1) +
                                            ") differs from the number of cell types (" + std::to_string(ncells) + ")");
    long ra = pick_region_array(arrays, requested, ncells, file);
    const VtkArray* region = ra >= 0 ? &arrays[static_cast<std::size_t>(ra)] : nullptr;
    if (region) notes.push_back("region tags from cell-data array '" + region->name + "'");
    else if (!arrays.empty()) notes.push_back("no integer cell-data array: cells have no region tag");
    std::uint64_t npoints = b.mesh.points.size();
    b.reserve_cells(ncells, ncells ? static_cast<int>(std::min<std::uint64_t>(8, conn.size() / ncells)) : 4);
    std::uint32_t nodes[27];
    for (std::uint64_t c = 0; c < ncells; ++c) {
        std::int64_t b0 = offsets[c], e0 = offsets[c + 1];
        if (b0 < 0 || e0 < b0 || static_cast<std::uint64_t>(e0) > conn.size())
            throw IoError(file, cells_line, "cell " + std::to_string(c) + ": offsets out of range");
        VtkKind vk = vtk_kind(types[c]);
        std::uint64_t n = static_cast<std::uint64_t>(e0 - b0);
        if (vk.kind.cls == ElementClass::skipped && !vk.fixed) {
            if (std::string(vk.kind.name) == "unsupported") {
                std::string name = "vtk-type-" + std::to_string(types[c]);
                b.counts[name]++;
                b.skipped[name]++;
            } else {
                b.count(vk.kind);
            }
            continue;
        }
        if (n != static_cast<std::uint64_t>(vk.kind.nodes))
            throw IoError(file, cells_line, "cell " + std::to_string(c) + " of VTK type " + std::to_string(types[c]) + " has " +
                                                std::to_string(n) + " nodes, expected " + std::to_string(vk.kind.nodes));
        for (std::uint64_t j = 0; j < n; ++j) {
            std::int64_t v = conn[static_cast<std::size_t>(b0) + j];
            if (v < 0 || static_cast<std::uint64_t>(v) >= npoints)
                throw IoError(file, cells_line, "cell " + std::to_string(c) + ": point index " + std::to_string(v) +
                                                    " out of range [0, " + std::to_string(npoints) + ")");
        }
        for (int j = 0; j < vk.kind.corners; ++j)
            nodes[j] = static_cast<std::uint32_t>(conn[static_cast<std::size_t>(b0) + (vk.reorder ? vk.reorder[j] : j)]);
        Tag tag = kNoTag;
        if (region) {
            double v = region->values[c];
            if (!(v == std::floor(v)) || v <= static_cast<double>(std::numeric_limits<Tag>::min()) ||
                v > static_cast<double>(std::numeric_limits<Tag>::max()))
                throw IoError(file, region->line, "cell-data array '" + region->name + "': value " + std::to_string(v) +
                                                      " of cell " + std::to_string(c) + " is not a 32-bit integer tag");
            tag = static_cast<Tag>(v);
        }
        b.add(vk.kind, nodes, tag);
    }
}

}  // namespace meshbrep::io
