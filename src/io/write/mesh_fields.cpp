// The fields of a volume mesh in MSH ($NodeData / $ElementData) and VTU (PointData / CellData).
// Values go out in shortest round-trip form (MSH) or as raw doubles (VTU): read back bit for bit.
#include "io/write/mesh_fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/write/base64.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {
namespace {

void msh_section(TextOut& o, const char* section, const std::string& name, const MeshField& f, std::size_t count,
                 auto&& tag_of) {
    const auto k = static_cast<std::size_t>(std::max(f.components, 1));
    o << '$' << section << "\n1\n" << msh_quoted(name) << "\n1\n0\n3\n0\n" << f.components << '\n' << count << '\n';
    for (std::size_t i = 0; i < count; ++i) {
        o << tag_of(i);
        for (std::size_t c = 0; c < k; ++c) o << ' ' << f.values[i * k + c];
        o << '\n';
    }
    o << "$End" << section << '\n';
}

// A field whose size does not match the mesh is a caller's mistake: refuse it before writing.
bool fits(const MeshField& f, std::size_t count) {
    return f.components >= 1 && f.values.size() == count * static_cast<std::size_t>(f.components);
}

void vtu_array(TextOut& o, const std::string& name, int components, const std::vector<double>& values) {
    // One component: no NumberOfComponents, which meshio would read as an (n, 1) array.
    o << "<DataArray type=\"Float64\" Name=\"" << name << '"';
    if (components > 1) o << " NumberOfComponents=\"" << components << '"';
    o << " format=\"binary\">\n";
    std::string body;
    append_vtk_block(body, values.data(), values.size() * sizeof(double));
    o << body << "\n</DataArray>\n";
}

std::string xml_name(std::string name) {
    std::string out;
    for (char c : name) {
        if (c == '"') out += "&quot;";
        else if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else out += c;
    }
    return out;
}

}  // namespace

std::string msh_quoted(std::string name) {
    std::replace(name.begin(), name.end(), '"', '\'');
    std::replace(name.begin(), name.end(), '\n', ' ');
    return "\"" + name + "\"";
}

void write_msh_fields(TextOut& o, const VolumeMesh& m, std::span<const std::uint64_t> cell_element, std::uint64_t num_elements) {
    for (const auto& [name, f] : m.node_fields)
        if (fits(f, m.points.size())) msh_section(o, "NodeData", name, f, m.points.size(), [](std::size_t i) { return i + 1; });
    if (m.cell_fields.empty() || cell_element.size() != m.num_cells()) return;
    std::vector<std::int64_t> cell_of(num_elements, -1);  // element tag - 1 -> cell
    for (std::size_t c = 0; c < cell_element.size(); ++c)
        if (cell_element[c] >= 1 && cell_element[c] <= num_elements) cell_of[cell_element[c] - 1] = std::int64_t(c);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [name, f] : m.cell_fields) {
        if (!fits(f, m.num_cells())) continue;
        const auto k = static_cast<std::size_t>(f.components);
        o << "$ElementData\n1\n" << msh_quoted(name) << "\n1\n0\n3\n0\n" << f.components << '\n' << num_elements << '\n';
        for (std::uint64_t e = 0; e < num_elements; ++e) {
            o << e + 1;
            for (std::size_t j = 0; j < k; ++j) o << ' ' << (cell_of[e] >= 0 ? f.values[std::size_t(cell_of[e]) * k + j] : nan);
            o << '\n';
        }
        o << "$EndElementData\n";
    }
}

void write_vtu_point_fields(TextOut& o, const VolumeMesh& m) {
    if (m.node_fields.empty()) return;
    o << "<PointData>\n";
    for (const auto& [name, f] : m.node_fields)
        if (fits(f, m.points.size())) vtu_array(o, xml_name(name), f.components, f.values);
    o << "</PointData>\n";
}

std::vector<std::string> write_vtu_cell_fields(TextOut& o, const VolumeMesh& m, std::size_t extra,
                                               const std::vector<std::string>& taken) {
    std::vector<std::string> skipped;
    for (const auto& [name, f] : m.cell_fields) {
        if (!fits(f, m.num_cells())) continue;
        if (std::find(taken.begin(), taken.end(), name) != taken.end()) {
            skipped.push_back(name);
            continue;
        }
        if (!extra) {
            vtu_array(o, xml_name(name), f.components, f.values);
            continue;
        }
        std::vector<double> v(f.values);
        v.resize(v.size() + extra * static_cast<std::size_t>(f.components), std::numeric_limits<double>::quiet_NaN());
        vtu_array(o, xml_name(name), f.components, v);
    }
    return skipped;
}

void check_fields(const std::string& path, const VolumeMesh& m) {
    auto check = [&](const std::map<std::string, MeshField>& fields, std::size_t count, const char* kind) {
        for (const auto& [name, f] : fields)
            if (!fits(f, count))
                throw IoError(path, 0, std::string("cannot write ") + kind + " field '" + name + "': " +
                                           std::to_string(f.values.size()) + " values, not " + std::to_string(f.components) +
                                           " per " + kind + " for " + std::to_string(count));
    };
    check(m.node_fields, m.points.size(), "node");
    check(m.cell_fields, m.num_cells(), "cell");
}

std::string fields_not_written(const std::string& why, const VolumeMesh& m,
                               const std::vector<std::string>& written) {
    auto list = [&](const std::map<std::string, MeshField>& fields, const char* kind) {
        std::string names;
        std::size_t n = 0;
        for (const auto& [name, f] : fields)
            if (std::find(written.begin(), written.end(), name) == written.end())
                names += (n++ ? ", " : " ") + name;
        return n ? std::string(kind) + (n > 1 ? "s" : "") + names : std::string();
    };
    const std::string nodes = list(m.node_fields, "node field"), cells = list(m.cell_fields, "cell field");
    if (nodes.empty() && cells.empty()) return {};
    return nodes + (nodes.empty() || cells.empty() ? "" : " and ") + cells + " not written (" + why + ")";
}

}  // namespace meshbrep::io
