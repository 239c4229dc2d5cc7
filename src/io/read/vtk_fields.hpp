// Shared by the VTK legacy and VTU readers: the grid's data arrays as fields of its VolumeMesh.
// Point arrays become node fields; cell arrays become cell fields over the volume cells, in the
// grid's order, the values of its other cells (triangles, quads, lines, ...) dropped with a note.
// The region array stays a field as well: it is data the file carried. O(values).
#pragma once

#include <string>
#include <vector>

#include "io/read/vtk_cells.hpp"

namespace meshbrep::io {

// TYPES: the VTK type of every cell of the grid, whose volume cells add_vtk_cells has added to M.
inline void add_vtk_fields(VolumeMesh& m, const std::string& file, std::vector<VtkArray>& point_arrays,
                           std::vector<VtkArray>& cell_arrays, const std::vector<std::int64_t>& types,
                           std::vector<std::string>& notes) {
    auto check_size = [&](const VtkArray& a, std::uint64_t n, const char* kind, const char* per) {
        if (a.components == 0 || a.components > 1000 || a.values.size() / a.components != n || a.values.size() % a.components)
            throw IoError(file, a.line, std::string(kind) + " array '" + a.name + "' holds " + std::to_string(a.values.size()) +
                                            " values, not " + std::to_string(a.components) + " per " + per + " for " +
                                            std::to_string(n) + " " + per + "s");
    };
    auto put = [&](std::map<std::string, MeshField>& fields, MeshField&& f, const std::string& name, const char* kind) {
        if (!fields.emplace(name, std::move(f)).second)
            notes.push_back("a second " + std::string(kind) + " array named '" + name + "': only the first is read");
    };
    for (VtkArray& a : point_arrays) {
        check_size(a, m.points.size(), "point-data", "point");
        put(m.node_fields, MeshField{static_cast<int>(a.components), std::move(a.values)}, a.name, "point-data");
    }
    if (cell_arrays.empty()) return;
    std::vector<char> is_cell(types.size());
    std::uint64_t others = 0;
    for (std::size_t c = 0; c < types.size(); ++c) {
        is_cell[c] = vtk_kind(types[c]).kind.cls == ElementClass::cell;
        others += !is_cell[c];
    }
    for (VtkArray& a : cell_arrays) {
        check_size(a, types.size(), "cell-data", "cell");
        const std::size_t w = static_cast<std::size_t>(a.components);
        MeshField f;
        f.components = static_cast<int>(a.components);
        if (others == 0) {
            f.values = std::move(a.values);
        } else {
            f.values.reserve(m.num_cells() * w);
            for (std::size_t c = 0; c < types.size(); ++c)
                if (is_cell[c]) f.values.insert(f.values.end(), a.values.begin() + c * w, a.values.begin() + (c + 1) * w);
        }
        put(m.cell_fields, std::move(f), a.name, "cell-data");
    }
    if (others)
        notes.push_back("cell data of " + std::to_string(others) + " cells that are not volume cells dropped from the fields");
}

}  // namespace meshbrep::io
