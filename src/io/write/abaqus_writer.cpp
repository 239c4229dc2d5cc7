// Abaqus / CalculiX mesh deck: the mesh part of an analysis, to *INCLUDE in a deck that adds the
// materials, sections and steps. Node n is number n + 1, cell c element c + 1 (corner order as
// Gmsh's, which Abaqus shares for C3D4, C3D5, C3D6, C3D8). Per region tag an *ELEMENT block per
// cell type with ELSET = its name; per surface tag an *NSET of its facets' nodes and an element-face
// *SURFACE. C3D4 faces:
//
//        4            S1 = 1-2-3   S2 = 1-4-2
//       /|\ .         S3 = 2-4-3   S4 = 3-4-1
//      / | \ .
//     1--|--3     A facet between two tets: NAME holds the face of the tet it points out of
//      \ | /      (its normal is that tet's outward normal), NAME_FRONT the face of the other.
//        2        A facet with one tet: that tet's face, in NAME.
//
// O(#nodes + #cells log #cells).
#include "io/write/abaqus_writer.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <set>
#include <tuple>

#include "io/write/text_out.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {
namespace {

// C3D4 faces as corner positions (0-based), Abaqus S1..S4.
constexpr int kTetFace[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};

const char* abaqus_type(CellType t) {
    switch (t) {
        case CellType::tet: return "C3D4";
        case CellType::hex: return "C3D8";
        case CellType::wedge: return "C3D6";
        case CellType::pyramid: return "C3D5";
    }
    return "?";
}

std::string upper(std::string s) {
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string tag_text(Tag t) {
    if (t == kNoTag) return "NONE";
    return t < 0 ? std::string("M").append(std::to_string(-static_cast<long long>(t))) : std::to_string(t);
}

// Abaqus names: a letter first, then letters, digits and underscores, at most 80 characters (case
// ignored). Other characters become '_'; a name not starting with a letter gets PREFIX_ in front;
// no name: PREFIX_<tag>. A name already taken (in any case) gets _<tag> after it.
class Names {
public:
    std::string make(const std::map<Tag, std::string>& names, Tag tag, const std::string& prefix) {
        std::string n;
        if (auto it = names.find(tag); it != names.end() && !it->second.empty()) {
            for (char c : it->second) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
            if (!std::isalpha(static_cast<unsigned char>(n[0]))) n = prefix + "_" + n;
        } else {
            n = prefix + "_" + tag_text(tag);
        }
        n = n.substr(0, 80);
        if (taken_.count(upper(n))) n = n.substr(0, 79 - tag_text(tag).size()) + "_" + tag_text(tag);
        taken_.insert(upper(n));
        return n;
    }

private:
    std::set<std::string> taken_;
};

// Numbers, 16 to a line (the Abaqus limit for data lines).
void put_list(TextOut& o, const std::vector<std::uint64_t>& ids) {
    for (std::size_t i = 0; i < ids.size(); ++i) o << ids[i] << (i + 1 == ids.size() || i % 16 == 15 ? "\n" : ", ");
}

struct TetFace {
    std::array<std::uint32_t, 3> key;  // the nodes, ascending
    std::uint32_t cell;
    int face;  // 0..3: S1..S4
};

// Whether the facet's normal points out of tet CELL: its fourth corner lies behind the facet.
bool points_out_of(const VolumeMesh& m, std::span<const MeshVertexId> facet, CellId cell) {
    const Point &a = m.points[facet[0]], &b = m.points[facet[1]], &c = m.points[facet[2]];
    MeshVertexId d;
    for (MeshVertexId v : m.cell_nodes[cell])
        if (v != facet[0] && v != facet[1] && v != facet[2]) d = v;
    const Point& p = m.points[d];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    return n[0] * (p[0] - a[0]) + n[1] * (p[1] - a[1]) + n[2] * (p[2] - a[2]) < 0;
}

}  // namespace

std::vector<std::string> write_abaqus(const std::string& path, const VolumeMesh& m, const std::string& temperature) {
    const MeshField* temp = nullptr;
    if (!temperature.empty()) {
        const auto it = m.node_fields.find(temperature);
        if (it == m.node_fields.end()) {
            std::string have;
            for (const auto& [name, f] : m.node_fields) have += (have.empty() ? "" : ", ") + name;
            throw IoError(path, 0, "no node field '" + temperature + "' for the temperature (" +
                                       (have.empty() ? "the mesh has no node fields" : "node fields: " + have) + ")");
        }
        if (it->second.components != 1)
            throw IoError(path, 0, "node field '" + temperature + "' has " + std::to_string(it->second.components) +
                                       " components: a temperature has one");
        temp = &it->second;
    }
    std::vector<std::string> notes;
    Names names;
    TextOut o(path, 60 * m.points.size() + 40 * m.num_cells());
    o << "** Mesh deck written by meshbrep: " << m.points.size() << " nodes, " << m.num_cells()
      << " elements. Use it with *INCLUDE, INPUT=<this file> before the *MATERIAL and *STEP lines.\n";
    o << "*NODE\n";
    std::size_t n = 1;
    for (const Point& p : m.points) o << n++ << ", " << p[0] << ", " << p[1] << ", " << p[2] << '\n';

    // Cells by (region tag, type), each group in cell order.
    std::vector<std::uint32_t> order(m.num_cells());
    for (std::uint32_t c = 0; c < order.size(); ++c) order[c] = c;
    auto key = [&](std::uint32_t c) { return std::make_tuple(m.cell_tag[CellId(c)], int(m.cell_type[CellId(c)]), c); };
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    std::map<Tag, std::string> region_set;
    for (std::size_t i = 0; i < order.size();) {
        const CellId c0(order[i]);
        const Tag tag = m.cell_tag[c0];
        const CellType type = m.cell_type[c0];
        if (!region_set.count(tag)) region_set[tag] = names.make(m.region_names, tag, "REGION");
        o << "*ELEMENT, TYPE=" << abaqus_type(type) << ", ELSET=" << region_set[tag] << '\n';
        for (; i < order.size() && m.cell_tag[CellId(order[i])] == tag && m.cell_type[CellId(order[i])] == type; ++i) {
            o << order[i] + 1;
            for (MeshVertexId v : m.cell_nodes[CellId(order[i])]) o << ", " << v.value + 1;
            o << '\n';
        }
    }

    // The faces of the tets, sorted by their nodes: each facet finds its one or two tets.
    std::vector<TetFace> faces;
    for (CellId c : m.cell_ids()) {
        if (m.cell_type[c] != CellType::tet) continue;
        const auto nodes = m.cell_nodes[c];
        for (int f = 0; f < 4; ++f) {
            std::array<std::uint32_t, 3> k{nodes[kTetFace[f][0]].value, nodes[kTetFace[f][1]].value, nodes[kTetFace[f][2]].value};
            std::sort(k.begin(), k.end());
            faces.push_back({k, c.value, f});
        }
    }
    std::sort(faces.begin(), faces.end(), [](const TetFace& a, const TetFace& b) { return std::tie(a.key, a.cell) < std::tie(b.key, b.cell); });

    std::map<Tag, std::vector<FacetId>> by_tag;
    for (FacetId f : m.facet_ids()) by_tag[m.facet_tag[f]].push_back(f);
    std::size_t unowned = 0;
    for (const auto& [tag, list] : by_tag) {
        const std::string name = names.make(m.surface_names, tag, "SURFACE");
        std::vector<std::uint64_t> nodes;
        std::vector<std::pair<std::uint64_t, int>> back, front;  // (element, face)
        for (FacetId f : list) {
            const auto fn = m.facet_nodes[f];
            for (MeshVertexId v : fn) nodes.push_back(v.value + 1);
            if (fn.size() != 3) {
                ++unowned;
                continue;
            }
            std::array<std::uint32_t, 3> k{fn[0].value, fn[1].value, fn[2].value};
            std::sort(k.begin(), k.end());
            auto it = std::lower_bound(faces.begin(), faces.end(), k, [](const TetFace& a, const auto& b) { return a.key < b; });
            std::vector<const TetFace*> owners;
            for (; it != faces.end() && it->key == k; ++it) owners.push_back(&*it);
            if (owners.empty()) {
                ++unowned;
            } else if (owners.size() == 1) {
                back.emplace_back(owners[0]->cell + 1, owners[0]->face);
            } else {
                const bool first_behind = points_out_of(m, fn, CellId(owners[0]->cell));
                const TetFace* b = first_behind ? owners[0] : owners[1];
                const TetFace* fr = first_behind ? owners[1] : owners[0];
                back.emplace_back(b->cell + 1, b->face);
                front.emplace_back(fr->cell + 1, fr->face);
            }
        }
        std::sort(nodes.begin(), nodes.end());
        nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        o << "*NSET, NSET=" << name << '\n';
        put_list(o, nodes);
        auto surface = [&](const std::string& s, std::vector<std::pair<std::uint64_t, int>>& items) {
            if (items.empty()) return;
            std::sort(items.begin(), items.end());
            o << "*SURFACE, NAME=" << s << ", TYPE=ELEMENT\n";
            for (const auto& [e, f] : items) o << e << ", S" << f + 1 << '\n';
        };
        surface(name, back);
        surface(name + "_FRONT", front);
    }
    if (unowned)
        notes.push_back(std::to_string(unowned) + " facets are no face of a tet: in the *NSET of their tag, in no *SURFACE");

    if (temp) {
        std::size_t missing = 0;
        o << "*INITIAL CONDITIONS, TYPE=TEMPERATURE\n";
        for (std::size_t i = 0; i < m.points.size(); ++i) {
            if (std::isnan(temp->values[i])) {
                ++missing;
                continue;
            }
            o << i + 1 << ", " << temp->values[i] << '\n';
        }
        if (missing)
            notes.push_back(std::to_string(missing) + " nodes have no value of '" + temperature +
                            "': no initial temperature written for them");
    }
    o.save();
    return notes;
}

}  // namespace meshbrep::io
