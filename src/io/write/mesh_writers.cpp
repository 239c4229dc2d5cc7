// Volume-mesh writers for remesh output: Gmsh MSH 4.1 / 2.2 (physical volume = cell tag, physical
// surface = facet tag), Medit .mesh (refs), VTU (cell data region / surface_tag, and face with the
// BRep), TetGen .node/.ele/.face; write_remesh adds the BRep (MSH 4.1 $Entities: msh_remesh_writer).
// Fields go out with them (mesh_fields), and .inp is an Abaqus deck (abaqus_writer).
// One pass over the tables, streamed to the file through a small buffer; O(size of the mesh).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <span>

#include "io/cell_kinds.hpp"
#include "io/read/file_bytes.hpp"
#include "util/huge_pages.hpp"
#include "io/write/abaqus_writer.hpp"
#include "io/write/mesh_fields.hpp"
#include "io/write/msh_remesh_writer.hpp"
#include "io/write/text_out.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/remesh.hpp"
#include "meshbrep/write.hpp"

namespace meshbrep {
namespace {

using io::TextOut;

// About the bytes of a text mesh file (coordinates in shortest round-trip form, ids, tags): the
// writers' buffer is reserved once instead of regrown.
std::size_t text_bytes(const VolumeMesh& m) {
    return 80 * m.points.size() + 10 * (m.cell_nodes.items().size() + m.facet_nodes.items().size()) +
           16 * (m.num_cells() + m.num_facets());
}

int msh_facet_type(std::size_t n) { return n == 3 ? 2 : 3; }

std::string base_of(const std::string& path) {
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path;
    return path.substr(0, dot);
}

std::string format_of(const std::string& path, const WriteOptions& o) {
    if (o.format == "abaqus") return "inp";
    if (!o.format.empty()) return o.format;
    std::string ext = io::extension_of(path);
    if (ext == "ele" || ext == "face") ext = "node";
    return ext;
}

void check_mesh(const std::string& path, const VolumeMesh& m) {
    for (const auto& p : m.points)
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            throw IoError(path, 0, "cannot write non-finite coordinates");
}

// Elements grouped by (tag, type): MSH entity blocks, volumes first, else in order of first use;
// each group's elements (cell or facet indices) in order, all in one table (counted, then filled).
struct Group {
    Tag tag;
    int type;
    int dim;
    std::span<const std::uint32_t> items;
};
struct Groups {
    std::vector<Group> list;
    io::MappedArray<std::uint32_t> items;
    auto begin() const { return list.begin(); }
    auto end() const { return list.end(); }
    std::size_t size() const { return list.size(); }
};

Groups groups(const VolumeMesh& m) {
    std::map<std::pair<Tag, int>, std::size_t> idx;
    Groups out;
    std::vector<std::size_t> count;
    std::pair<Tag, int> last_key{};
    std::size_t last = SIZE_MAX;  // the group of the previous element: runs of one tag skip the map
    auto group_of = [&](int dim, Tag tag, int type) {
        const std::pair<Tag, int> key{tag, dim * 100 + type};
        if (last == SIZE_MAX || key != last_key) {
            auto [it, fresh] = idx.try_emplace(key, out.list.size());
            if (fresh) out.list.push_back({tag, type, dim, {}}), count.push_back(0);
            last = it->second, last_key = key;
        }
        return last;
    };
    // use(group, first, end) for each run of elements of one (tag, type).
    auto each = [&](auto&& use) {
        last = SIZE_MAX;
        const auto nc = std::uint32_t(m.num_cells()), nf = std::uint32_t(m.num_facets());
        for (std::uint32_t c = 0, e; c < nc; c = e) {
            const Tag tag = m.cell_tag[CellId(c)];
            const CellType type = m.cell_type[CellId(c)];
            for (e = c + 1; e < nc && m.cell_tag[CellId(e)] == tag && m.cell_type[CellId(e)] == type;) ++e;
            use(group_of(3, tag, io::gmsh_cell_type(type)), c, e);
        }
        for (std::uint32_t f = 0, e; f < nf; f = e) {
            const Tag tag = m.facet_tag[FacetId(f)];
            const std::size_t n = m.facet_nodes.row_size(FacetId(f));
            for (e = f + 1; e < nf && m.facet_tag[FacetId(e)] == tag && m.facet_nodes.row_size(FacetId(e)) == n;) ++e;
            use(group_of(2, tag, msh_facet_type(n)), f, e);
        }
    };
    each([&](std::size_t g, std::uint32_t first, std::uint32_t end) { count[g] += end - first; });
    std::vector<std::size_t> order(out.list.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return out.list[a].dim > out.list[b].dim; });
    std::vector<std::size_t> fill(out.list.size());
    std::size_t total = 0;
    for (std::size_t g : order) fill[g] = total, total += count[g];
    out.items = io::MappedArray<std::uint32_t>(total);
    for (std::size_t g = 0; g < out.list.size(); ++g) out.list[g].items = {out.items.data() + fill[g], count[g]};
    each([&](std::size_t g, std::uint32_t first, std::uint32_t end) {
        for (std::uint32_t i = first; i < end; ++i) out.items[fill[g]++] = i;
    });
    std::vector<Group> sorted;
    for (std::size_t g : order) sorted.push_back(out.list[g]);
    out.list = std::move(sorted);
    return out;
}

// One entity per distinct tag and dimension: entity tag = position + 1, physical = the tag.
void number_entities(const Groups& gs, std::map<Tag, int>& vol, std::map<Tag, int>& surf) {
    for (const auto& g : gs) {
        auto& e = g.dim == 3 ? vol : surf;
        e.try_emplace(g.tag, int(e.size()) + 1);
    }
}

// $PhysicalNames for the tags in use that have a name.
void write_physical_names(TextOut& o, const VolumeMesh& m, const std::map<Tag, int>& vol,
                          const std::map<Tag, int>& surf) {
    std::size_t names = 0;
    for (const auto& [t, n] : m.region_names) names += vol.count(t);
    for (const auto& [t, n] : m.surface_names) names += surf.count(t);
    if (!names) return;
    o << "$PhysicalNames\n" << names << '\n';
    for (const auto& [t, n] : m.surface_names)
        if (surf.count(t)) o << "2 " << t << " \"" << n << "\"\n";
    for (const auto& [t, n] : m.region_names)
        if (vol.count(t)) o << "3 " << t << " \"" << n << "\"\n";
    o << "$EndPhysicalNames\n";
}

void write_msh4(const std::string& path, const VolumeMesh& m) {
    TextOut o(path, text_bytes(m));
    o << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    const auto gs = groups(m);
    std::map<Tag, int> vol_entity, surf_entity;
    number_entities(gs, vol_entity, surf_entity);
    write_physical_names(o, m, vol_entity, surf_entity);
    // Entity bounding boxes.
    // Each node once per box (stamped with the box's number): its corners are read once, not
    // once per element around it.
    std::vector<std::uint32_t> stamp(m.points.size(), UINT32_MAX);
    auto bbox = [&](const Group& g, std::array<double, 6>& bb, std::uint32_t box) {
        for (std::uint32_t i : g.items) {
            auto nodes = g.dim == 3 ? m.cell_nodes[CellId(i)] : m.facet_nodes[FacetId(i)];
            for (MeshVertexId v : nodes) {
                if (stamp[v.value] == box) continue;
                stamp[v.value] = box;
                for (int k = 0; k < 3; ++k) bb[k] = std::min(bb[k], m.points[v][k]), bb[3 + k] = std::max(bb[3 + k], m.points[v][k]);
            }
        }
    };
    std::map<Tag, std::array<double, 6>> vb, sb;
    std::map<std::pair<int, Tag>, std::uint32_t> box_of;
    for (const auto& g : gs) {
        auto& mp = g.dim == 3 ? vb : sb;
        auto [it, fresh] = mp.try_emplace(g.tag, std::array<double, 6>{HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL});
        const std::uint32_t box = box_of.try_emplace({g.dim, g.tag}, std::uint32_t(box_of.size())).first->second;
        bbox(g, it->second, box);
    }
    o << "$Entities\n0 0 " << surf_entity.size() << ' ' << vol_entity.size() << '\n';
    for (const auto& [t, e] : surf_entity) {
        const auto& bb = sb[t];
        o << e;
        for (double x : bb) o << ' ' << x;
        o << " 1 " << t << " 0\n";
    }
    for (const auto& [t, e] : vol_entity) {
        const auto& bb = vb[t];
        o << e;
        for (double x : bb) o << ' ' << x;
        o << " 1 " << t << " 0\n";
    }
    o << "$EndEntities\n";
    const std::size_t np = m.points.size();
    // All nodes in one block, on the first volume (or surface) entity.
    const int node_dim = vol_entity.empty() ? 2 : 3;
    o << "$Nodes\n1 " << np << " 1 " << np << '\n' << node_dim << " 1 0 " << np << '\n';
    for (std::size_t i = 1; i <= np; ++i) o << i << '\n';
    for (const auto& p : m.points) o << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    o << "$EndNodes\n";
    const std::size_t ne = m.num_cells() + m.num_facets();
    o << "$Elements\n" << gs.size() << ' ' << ne << " 1 " << ne << '\n';
    std::size_t id = 1;
    std::vector<std::uint64_t> cell_element(m.num_cells());  // the element tag of each cell
    for (const auto& g : gs) {
        o << g.dim << ' ' << (g.dim == 3 ? vol_entity[g.tag] : surf_entity[g.tag]) << ' ' << g.type << ' '
          << g.items.size() << '\n';
        for (std::uint32_t i : g.items) {
            if (g.dim == 3) cell_element[i] = id;
            o << id++;
            auto nodes = g.dim == 3 ? m.cell_nodes[CellId(i)] : m.facet_nodes[FacetId(i)];
            for (MeshVertexId v : nodes) o << ' ' << v.value + 1;
            o << '\n';
        }
    }
    o << "$EndElements\n";
    io::write_msh_fields(o, m, cell_element, id - 1);
    o.save();
}

void write_msh2(const std::string& path, const VolumeMesh& m) {
    TextOut o(path, text_bytes(m));
    o << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
    const auto gs = groups(m);
    std::map<Tag, int> vol_entity, surf_entity;
    number_entities(gs, vol_entity, surf_entity);
    write_physical_names(o, m, vol_entity, surf_entity);
    o << "$Nodes\n" << m.points.size() << '\n';
    std::size_t i = 1;
    for (const auto& p : m.points) o << i++ << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    o << "$EndNodes\n$Elements\n" << m.num_cells() + m.num_facets() << '\n';
    std::size_t id = 1;
    std::vector<std::uint64_t> cell_element(m.num_cells());
    for (const auto& g : gs) {
        const int ent = g.dim == 3 ? vol_entity[g.tag] : surf_entity[g.tag];
        for (std::uint32_t e : g.items) {
            if (g.dim == 3) cell_element[e] = id;
            o << id++ << ' ' << g.type << " 2 " << g.tag << ' ' << ent;
            auto nodes = g.dim == 3 ? m.cell_nodes[CellId(e)] : m.facet_nodes[FacetId(e)];
            for (MeshVertexId v : nodes) o << ' ' << v.value + 1;
            o << '\n';
        }
    }
    o << "$EndElements\n";
    io::write_msh_fields(o, m, cell_element, m.num_cells() + m.num_facets());
    o.save();
}

void write_medit(const std::string& path, const VolumeMesh& m) {
    TextOut o(path, text_bytes(m));
    o << "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n" << m.points.size() << '\n';
    for (const auto& p : m.points) o << p[0] << ' ' << p[1] << ' ' << p[2] << " 0\n";
    auto facets = [&](std::size_t n, const char* kw) {
        std::size_t count = 0;
        for (std::uint32_t f = 0; f < m.num_facets(); ++f) count += m.facet_nodes.row_size(FacetId(f)) == n;
        if (!count) return;
        o << '\n' << kw << '\n' << count << '\n';
        for (std::uint32_t f = 0; f < m.num_facets(); ++f) {
            if (m.facet_nodes.row_size(FacetId(f)) != n) continue;
            for (MeshVertexId v : m.facet_nodes[FacetId(f)]) o << v.value + 1 << ' ';
            o << m.facet_tag[FacetId(f)] << '\n';
        }
    };
    facets(3, "Triangles");
    facets(4, "Quadrilaterals");
    auto cells = [&](CellType t, const char* kw) {
        std::size_t count = 0;
        for (std::uint32_t c = 0; c < m.num_cells(); ++c) count += m.cell_type[CellId(c)] == t;
        if (!count) return;
        o << '\n' << kw << '\n' << count << '\n';
        for (std::uint32_t c = 0; c < m.num_cells(); ++c) {
            if (m.cell_type[CellId(c)] != t) continue;
            for (MeshVertexId v : m.cell_nodes[CellId(c)]) o << v.value + 1 << ' ';
            o << m.cell_tag[CellId(c)] << '\n';
        }
    };
    cells(CellType::tet, "Tetrahedra");
    cells(CellType::hex, "Hexahedra");
    cells(CellType::wedge, "Prisms");
    cells(CellType::pyramid, "Pyramids");
    o << "\nEnd\n";
    o.save();
}

// facet_face, when given: the TF of each facet, as cell data `face`. Returns the notes.
std::vector<std::string> write_vtu(const std::string& path, const VolumeMesh& m,
                                   const IdVector<FacetId, FaceId>* facet_face = nullptr) {
    TextOut o(path, text_bytes(m));
    const std::size_t nc = m.num_cells(), nf = m.num_facets();
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
      << m.points.size() << "\" NumberOfCells=\"" << nc + nf << "\">\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const auto& p : m.points) o << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    o << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::uint32_t c = 0; c < nc; ++c) {
        for (MeshVertexId v : m.cell_nodes[CellId(c)]) o << v.value << ' ';
        o << '\n';
    }
    for (std::uint32_t f = 0; f < nf; ++f) {
        for (MeshVertexId v : m.facet_nodes[FacetId(f)]) o << v.value << ' ';
        o << '\n';
    }
    o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    std::uint64_t off = 0;
    for (std::uint32_t c = 0; c < nc; ++c) o << (off += m.cell_nodes.row_size(CellId(c))) << '\n';
    for (std::uint32_t f = 0; f < nf; ++f) o << (off += m.facet_nodes.row_size(FacetId(f))) << '\n';
    o << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::uint32_t c = 0; c < nc; ++c) o << int(io::vtk_cell_type(m.cell_type[CellId(c)])) << '\n';
    for (std::uint32_t f = 0; f < nf; ++f) o << (m.facet_nodes.row_size(FacetId(f)) == 3 ? 5 : 9) << '\n';
    o << "</DataArray>\n</Cells>\n";
    io::write_vtu_point_fields(o, m);
    o << "<CellData Scalars=\"region\">\n"
      << "<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n";
    for (std::uint32_t c = 0; c < nc; ++c) o << m.cell_tag[CellId(c)] << '\n';
    for (std::uint32_t f = 0; f < nf; ++f) o << "0\n";
    o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"surface_tag\" format=\"ascii\">\n";
    for (std::uint32_t c = 0; c < nc; ++c) o << "0\n";
    for (std::uint32_t f = 0; f < nf; ++f) o << m.facet_tag[FacetId(f)] << '\n';
    if (facet_face) {
        o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"face\" format=\"ascii\">\n";
        for (std::uint32_t c = 0; c < nc; ++c) o << "-1\n";
        for (std::uint32_t f = 0; f < nf; ++f) {
            const FaceId tf = f < facet_face->size() ? (*facet_face)[FacetId(f)] : FaceId();
            o << (tf.valid() ? long(tf.value) : -1L) << '\n';
        }
    }
    o << "</DataArray>\n";
    std::vector<std::string> taken{"region", "surface_tag"};
    if (facet_face) taken.push_back("face");
    const auto skipped = io::write_vtu_cell_fields(o, m, nf, taken);
    o << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    o.save();
    std::vector<std::string> notes;
    for (const auto& name : skipped)
        notes.push_back("cell field " + name + " not written (the VTU has its own array of that name)");
    return notes;
}

void write_tetgen(const std::string& path, const VolumeMesh& m) {
    const std::string base = base_of(path);
    for (std::uint32_t c = 0; c < m.num_cells(); ++c)
        if (m.cell_type[CellId(c)] != CellType::tet)
            throw IoError(path, 0, "TetGen .ele holds tets only (cell " + std::to_string(c) + " is a " +
                                       cell_type_name(m.cell_type[CellId(c)]) + ")");
    {
        TextOut o(base + ".node", text_bytes(m));
        o << m.points.size() << " 3 0 0\n";
        std::size_t i = 1;
        for (const auto& p : m.points) o << i++ << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
        o.save();
    }
    {
        // TetGen's corner order is the VTK/Gmsh one (positive right-handed volume).
        TextOut o(base + ".ele", text_bytes(m));
        o << m.num_cells() << " 4 1\n";
        for (std::uint32_t c = 0; c < m.num_cells(); ++c) {
            const auto n = m.cell_nodes[CellId(c)];
            o << c + 1 << ' ' << n[0].value + 1 << ' ' << n[1].value + 1 << ' ' << n[2].value + 1 << ' '
              << n[3].value + 1 << ' ' << m.cell_tag[CellId(c)] << '\n';
        }
        o.save();
    }
    {
        TextOut o(base + ".face", text_bytes(m));
        std::size_t tri = 0;
        for (std::uint32_t f = 0; f < m.num_facets(); ++f) tri += m.facet_nodes.row_size(FacetId(f)) == 3;
        o << tri << " 1\n";
        std::size_t i = 1;
        for (std::uint32_t f = 0; f < m.num_facets(); ++f) {
            const auto n = m.facet_nodes[FacetId(f)];
            if (n.size() != 3) continue;
            o << i++ << ' ' << n[0].value + 1 << ' ' << n[1].value + 1 << ' ' << n[2].value + 1 << ' '
              << m.facet_tag[FacetId(f)] << '\n';
        }
        o.save();
    }
}

}  // namespace

std::vector<std::string> write_remesh(const std::string& path, const Brep& brep, const RemeshResult& result,
                                      const WriteOptions& options) {
    const VolumeMesh& m = result.mesh;
    const std::string f = format_of(path, options);
    const bool msh4 = f == "msh" && (options.msh_version == "4.1" || options.msh_version == "4");
    if (msh4 || f == "vtu") {
        check_mesh(path, m);
        io::check_fields(path, m);
    }
    if (msh4 && io::write_msh4_remesh(path, brep, result)) return {};
    if (f == "vtu") return write_vtu(path, m, &result.facet_face);
    return write_volume_mesh(path, m, options);
}

bool is_volume_output(const std::string& path) {
    const std::string f = format_of(path, {});
    return f == "msh" || f == "mesh" || f == "vtu" || f == "node" || f == "inp";
}

std::vector<std::string> write_volume_mesh(const std::string& path, const VolumeMesh& mesh, const WriteOptions& options) {
    check_mesh(path, mesh);
    io::check_fields(path, mesh);
    const std::string f = format_of(path, options);
    std::vector<std::string> notes;
    auto note = [&](std::string n) {
        if (!n.empty()) notes.push_back(std::move(n));
    };
    if (f == "msh") {
        if (options.msh_version == "4.1" || options.msh_version == "4") write_msh4(path, mesh);
        else if (options.msh_version == "2.2" || options.msh_version == "2") write_msh2(path, mesh);
        else throw IoError(path, 0, "unknown MSH version '" + options.msh_version + "' (4.1 or 2.2)");
    } else if (f == "mesh") {
        write_medit(path, mesh);
        note(io::fields_not_written("Medit holds no fields", mesh));
    } else if (f == "vtu") {
        notes = write_vtu(path, mesh);
    } else if (f == "node") {
        write_tetgen(path, mesh);
        note(io::fields_not_written("TetGen files hold no fields", mesh));
    } else if (f == "inp") {
        for (auto& n : io::write_abaqus(path, mesh, options.temperature_field)) note(std::move(n));
        std::vector<std::string> kept;
        if (!options.temperature_field.empty()) kept.push_back(options.temperature_field);
        note(io::fields_not_written("an Abaqus deck holds only the --temperature field", mesh, kept));
    } else {
        throw IoError(path, 0, "unknown output format '" + f + "' (use .msh, .mesh, .vtu, .inp or .node/.ele/.face)");
    }
    return notes;
}

}  // namespace meshbrep
