// Gmsh MSH 4.1 (ASCII or binary) whose $Entities are the BRep (paper §1 model as Gmsh's discrete
// entities) with nodes and elements classified on them. O(#MV + #MF + #cells), two passes.
#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>

#include "io/cell_kinds.hpp"
#include "io/write/brep_output_common.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/write_brep.hpp"

namespace meshbrep {
namespace {

// Writes MSH 4.1 records: numbers separated by spaces in ASCII, raw little-endian values in
// binary (size_t as 8 bytes, int as 4, double as 8, as Gmsh reads them on this platform).
class Sink {
public:
    Sink(std::ostream& out, bool binary) : out_(out), binary_(binary) { buf_.reserve(1 << 16); }
    ~Sink() { flush(); }
    void text(std::string_view s) {
        buf_.append(s);
        maybe_flush();
    }
    void size(std::uint64_t v) {
        if (binary_) raw(&v, sizeof v);
        else number(v);
    }
    void tag(std::int64_t v) {
        if (binary_) {
            auto i = static_cast<std::int32_t>(v);
            raw(&i, sizeof i);
        } else {
            number(v);
        }
    }
    void real(double v) {
        if (binary_) raw(&v, sizeof v);
        else number(v);
    }
    // End of a record: a newline in ASCII, nothing in binary.
    void end_record() {
        if (!binary_) {
            if (!buf_.empty() && buf_.back() == ' ') buf_.back() = '\n';
            else buf_.push_back('\n');
        }
    }
    // End of a section's data: binary data is followed by a newline before the $End line.
    void end_section(std::string_view name) {
        if (binary_) buf_.push_back('\n');
        buf_.append("$End").append(name).push_back('\n');
        maybe_flush();
    }
    void flush() {
        out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
        buf_.clear();
    }

private:
    template <class T>
    void number(T v) {
        const std::size_t at = buf_.size();
        buf_.resize(at + 32);  // formatted in place: no copy
        auto r = std::to_chars(buf_.data() + at, buf_.data() + buf_.size(), v);
        buf_.resize(static_cast<std::size_t>(r.ptr - buf_.data()));
        buf_.push_back(' ');
        maybe_flush();
    }
    void raw(const void* p, std::size_t n) {
        buf_.append(static_cast<const char*>(p), n);
        maybe_flush();
    }
    void maybe_flush() {
        if (buf_.size() > (1 << 20)) flush();
    }
    std::ostream& out_;
    bool binary_;
    std::string buf_;
};

using Box = std::array<double, 6>;

Box empty_box() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {inf, inf, inf, -inf, -inf, -inf};
}

void grow(Box& b, const Point& p) {
    for (int k = 0; k < 3; ++k) {
        b[k] = std::min(b[k], p[k]);
        b[k + 3] = std::max(b[k + 3], p[k]);
    }
}

void grow(Box& b, const Box& o) {
    for (int k = 0; k < 3; ++k) {
        b[k] = std::min(b[k], o[k]);
        b[k + 3] = std::max(b[k + 3], o[k + 3]);
    }
}

// An entity with nothing in it (a TR of the surface path without faces) gets a zero box.
Box finished(Box b) {
    if (b[0] > b[3]) return {0, 0, 0, 0, 0, 0};
    return b;
}


// Physical tag of each TR (0: none) and of each TF, with the notes on tags Gmsh cannot hold.
struct Physicals {
    std::vector<std::int64_t> region;  // per TR
    std::vector<std::int64_t> face;    // per TF
    std::vector<std::string> notes;
};

Physicals physical_tags(const Brep& brep) {
    Physicals p;
    const std::size_t nr = brep.num_regions(), nf = brep.num_faces();
    p.region.assign(nr, 0);
    p.face.assign(nf, 0);
    bool any_tag = false;
    for (std::size_t r = 0; r < nr; ++r) any_tag |= brep.region_tag[RegionId(r)] != kNoTag;
    std::set<Tag> skipped;
    for (std::size_t r = 0; r < nr; ++r) {
        const Tag t = brep.region_tag[RegionId(r)];
        if (!any_tag) p.region[r] = static_cast<std::int64_t>(r) + 1;
        else if (t != kNoTag && t > 0) p.region[r] = t;
        else if (skipped.insert(t).second)
            p.notes.push_back(t == kNoTag ? "msh: regions without an input tag get no physical volume"
                                          : "msh: region tag " + std::to_string(t) +
                                                " is not positive: no physical volume for it");
    }
    skipped.clear();
    if (brep.face_surface_tag.size() == nf) {
        for (std::size_t f = 0; f < nf; ++f) {
            const Tag t = brep.face_surface_tag[FaceId(f)];
            if (t == kNoTag) continue;
            if (t > 0) p.face[f] = t;
            else if (skipped.insert(t).second)
                p.notes.push_back("msh: surface tag " + std::to_string(t) +
                                  " is not positive: no physical surface for it");
        }
    }
    return p;
}

void write_physical_list(Sink& s, std::int64_t phys) {
    if (phys) {
        s.size(1);
        s.tag(phys);
    } else {
        s.size(0);
    }
}

void write_box(Sink& s, const Box& b) {
    for (double v : b) s.real(v);
}

std::int64_t signed_tag(const EdgeUse& u) {
    const std::int64_t t = static_cast<std::int64_t>(u.edge.value) + 1;
    return u.reversed ? -t : t;
}

std::int64_t signed_tag(const FaceUse& u) {
    const std::int64_t t = static_cast<std::int64_t>(u.face.value) + 1;
    return u.reversed ? -t : t;
}

// A surface (rows = its loops, uses = TEUs) or a volume (rows = its shells, uses = TFUs): tag,
// box, physical tags, then the uses of all rows with their signs.
template <class Rows, class Uses>
void write_bounded(Sink& s, std::size_t id, const Box& box, std::int64_t phys, Rows rows, const Uses& uses) {
    s.tag(static_cast<std::int64_t>(id) + 1);
    write_box(s, finished(box));
    write_physical_list(s, phys);
    std::size_t n = 0;
    for (auto row : rows) n += uses.row_size(row);
    s.size(n);
    for (auto row : rows)
        for (const auto& u : uses[row]) s.tag(signed_tag(u));
    s.end_record();
}

// The first pass: the entity each output node is written in, and the entity boxes.
struct Layout {
    std::vector<std::int8_t> node_dim;  // -1: in no entity
    std::vector<std::uint32_t> node_entity;
    std::vector<Box> region_box, face_box, edge_box;
};

// Entity of each node: the lowest dimension holding it (dim -1: in no entity, not written). Boxes:
// a TE's and a TF's of their MVs, a TR's of its cells and of the boxes of its TFs.
Layout lay_out(const Brep& brep, const io::OutputNodes& nodes, const VolumeCells* volume) {
    const VolumeMesh* vol = nodes.volume;
    const SurfaceMesh& mesh = brep.mesh;
    const std::size_t nv = brep.num_vertices(), ne = brep.num_edges(), nf = brep.num_faces(),
                      nr = brep.num_regions();
    auto node_of = [&](MeshVertexId m) { return nodes.surface_node[m.value]; };
    const std::size_t num_nodes = nodes.count;
    std::vector<std::int8_t> node_dim(num_nodes, -1);
    std::vector<std::uint32_t> node_entity(num_nodes, 0);
    auto place = [&](std::uint32_t node, int dim, std::uint32_t entity) {
        if (node_dim[node] < 0 || node_dim[node] > dim) {
            node_dim[node] = static_cast<std::int8_t>(dim);
            node_entity[node] = entity;
        }
    };
    std::vector<Box> region_box(nr, empty_box()), face_box(nf, empty_box()), edge_box(ne, empty_box());
    if (vol) {
        for (std::size_t c = 0; c < vol->num_cells(); ++c) {
            const RegionId r = volume->cell_region[CellId(c)];
            for (MeshVertexId n : vol->cell_nodes[CellId(c)]) {
                place(n.value, 3, r.value);
                grow(region_box[r.value], vol->points[n]);
            }
        }
    }
    for (std::size_t f = 0; f < nf; ++f)
        for (MeshFaceId t : brep.face_mesh_faces[FaceId(f)])
            for (MeshVertexId m : mesh.triangles[t]) {
                place(node_of(m), 2, static_cast<std::uint32_t>(f));
                grow(face_box[f], mesh.points[m]);
            }
    for (std::size_t e = 0; e < ne; ++e)
        for (MeshVertexId m : brep.edge_chain[EdgeId(e)]) {
            place(node_of(m), 1, static_cast<std::uint32_t>(e));
            grow(edge_box[e], mesh.points[m]);
        }
    for (std::size_t v = 0; v < nv; ++v)
        place(node_of(brep.vertex_mesh_vertex[VertexId(v)]), 0, static_cast<std::uint32_t>(v));
    for (std::size_t r = 0; r < nr; ++r)
        for (ShellId s : brep.region_shells[RegionId(r)])
            for (const FaceUse& u : brep.shell_uses[s]) grow(region_box[r], face_box[u.face.value]);
    return {std::move(node_dim), std::move(node_entity), std::move(region_box), std::move(face_box), std::move(edge_box)};
}

// Names of the physical volumes (by region tag) and surfaces (by surface tag).
struct Names {
    std::map<Tag, std::string> region, surface;
};

// The options' names, else the meshes': regions from the volume mesh, surfaces from the surface
// mesh, then from the volume mesh.
Names physical_names(const MshOptions& options, const VolumeMesh* vol, const SurfaceMesh& mesh) {
    Names names{options.region_names, options.surface_names};
    if (names.region.empty() && vol) names.region = vol->region_names;
    if (names.surface.empty()) names.surface = mesh.tag_names;
    if (names.surface.empty() && vol) names.surface = vol->surface_names;
    return names;
}

void write_mesh_format(Sink& s, bool binary) {
    if (binary) {
        s.text("$MeshFormat\n4.1 1 8\n");
        const std::int32_t one = 1;
        s.text(std::string_view(reinterpret_cast<const char*>(&one), sizeof one));
        s.end_section("MeshFormat");
    } else {
        s.text("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
    }
}

// $PhysicalNames (always ASCII): the physical tags in use that have a name, volumes first; no
// section when none has.
void write_physical_names(Sink& s, const Physicals& phys, Names& names) {
    std::vector<std::pair<int, std::int64_t>> named;  // (dim, tag)
    std::set<std::int64_t> seen;
    for (std::int64_t t : phys.region)
        if (t && seen.insert(t).second && names.region.count(static_cast<Tag>(t))) named.push_back({3, t});
    seen.clear();
    for (std::int64_t t : phys.face)
        if (t && seen.insert(t).second && names.surface.count(static_cast<Tag>(t))) named.push_back({2, t});
    if (!named.empty()) {
        std::string text = "$PhysicalNames\n" + std::to_string(named.size()) + "\n";
        for (auto [dim, t] : named) {
            std::string name = dim == 3 ? names.region[static_cast<Tag>(t)] : names.surface[static_cast<Tag>(t)];
            std::replace(name.begin(), name.end(), '"', '\'');
            std::replace(name.begin(), name.end(), '\n', ' ');
            text += std::to_string(dim) + " " + std::to_string(t) + " \"" + name + "\"\n";
        }
        text += "$EndPhysicalNames\n";
        s.text(text);
    }
}

// $Entities: points at the TVs, curves (TEs) bounded by their end TVs, surfaces (TFs) by their
// TEUs, volumes (TRs) by their TFUs.
void write_entities(Sink& s, const Brep& brep, const Physicals& phys, const Layout& layout) {
    const SurfaceMesh& mesh = brep.mesh;
    const std::size_t nv = brep.num_vertices(), ne = brep.num_edges(), nf = brep.num_faces(),
                      nr = brep.num_regions();
    s.text("$Entities\n");
    s.size(nv); s.size(ne); s.size(nf); s.size(nr);
    s.end_record();
    for (std::size_t v = 0; v < nv; ++v) {
        const Point& p = mesh.points[brep.vertex_mesh_vertex[VertexId(v)]];
        s.tag(static_cast<std::int64_t>(v) + 1);
        s.real(p[0]); s.real(p[1]); s.real(p[2]);
        s.size(0);
        s.end_record();
    }
    for (std::size_t e = 0; e < ne; ++e) {
        s.tag(static_cast<std::int64_t>(e) + 1);
        write_box(s, finished(layout.edge_box[e]));
        s.size(0);
        const auto ends = brep.edge_ends[EdgeId(e)];
        if (ends[0].valid() && ends[1].valid()) {
            s.size(2);
            s.tag(static_cast<std::int64_t>(ends[0].value) + 1);
            s.tag(-(static_cast<std::int64_t>(ends[1].value) + 1));
        } else {
            s.size(0);
        }
        s.end_record();
    }
    for (std::size_t f = 0; f < nf; ++f)
        write_bounded(s, f, layout.face_box[f], phys.face[f], brep.face_loops[FaceId(f)], brep.loop_uses);
    for (std::size_t r = 0; r < nr; ++r)
        write_bounded(s, r, layout.region_box[r], phys.region[r], brep.region_shells[RegionId(r)], brep.shell_uses);
    s.end_section("Entities");
}

// The written nodes grouped by entity: group k = base[dim] + entity (a counting sort) is
// order[start[k], start[k + 1]), tags ascending.
struct NodeOrder {
    std::array<std::size_t, 5> base;
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> order;
    std::size_t blocks, written, min_tag, max_tag;
};

NodeOrder order_nodes(const Layout& layout, const std::size_t (&entity_count)[4]) {
    const std::vector<std::int8_t>& node_dim = layout.node_dim;
    const std::vector<std::uint32_t>& node_entity = layout.node_entity;
    const std::size_t num_nodes = node_dim.size();
    std::array<std::size_t, 5> base = {0, 0, 0, 0, 0};
    for (int d = 0; d < 4; ++d) base[d + 1] = base[d] + entity_count[d];
    std::vector<std::uint32_t> start(base[4] + 1, 0);
    std::size_t written = 0, min_tag = 0, max_tag = 0;
    for (std::size_t n = 0; n < num_nodes; ++n) {
        if (node_dim[n] < 0) continue;
        ++start[base[node_dim[n]] + node_entity[n] + 1];
        if (!written++) min_tag = n + 1;
        max_tag = n + 1;
    }
    std::size_t blocks = 0;
    for (std::size_t k = 1; k < start.size(); ++k) blocks += start[k] != 0;
    for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    std::vector<std::uint32_t> order(written);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t n = 0; n < num_nodes; ++n)
            if (node_dim[n] >= 0) order[fill[base[node_dim[n]] + node_entity[n]]++] = static_cast<std::uint32_t>(n);
    }
    return {base, std::move(start), std::move(order), blocks, written, min_tag, max_tag};
}

// $Nodes: one block per entity holding nodes, ordered by (dim, entity), tags ascending.
void write_nodes(Sink& s, const Brep& brep, const Layout& layout, const VolumeMesh* vol) {
    const SurfaceMesh& mesh = brep.mesh;
    auto point = [&](std::uint32_t node) -> const Point& {
        return vol ? vol->points[MeshVertexId(node)] : mesh.points[MeshVertexId(node)];
    };
    const std::size_t entity_count[4] = {brep.num_vertices(), brep.num_edges(), brep.num_faces(), brep.num_regions()};
    const NodeOrder o = order_nodes(layout, entity_count);
    const std::vector<std::uint32_t>& start = o.start;
    const std::vector<std::uint32_t>& order = o.order;
    s.text("$Nodes\n");
    s.size(o.blocks); s.size(o.written); s.size(o.min_tag); s.size(o.max_tag);
    s.end_record();
    for (int d = 0; d < 4; ++d)
        for (std::size_t e = 0; e < entity_count[d]; ++e) {
            const std::size_t k = o.base[d] + e;
            if (start[k + 1] == start[k]) continue;
            s.tag(d); s.tag(static_cast<std::int64_t>(e) + 1); s.tag(0); s.size(start[k + 1] - start[k]);
            s.end_record();
            for (std::size_t i = start[k]; i < start[k + 1]; ++i) {
                s.size(order[i] + 1);
                s.end_record();
            }
            for (std::size_t i = start[k]; i < start[k + 1]; ++i) {
                const Point& p = point(order[i]);
                s.real(p[0]); s.real(p[1]); s.real(p[2]);
                s.end_record();
            }
        }
    s.end_section("Nodes");
}

// The cells grouped by (TR, type): group k = 4 * TR + type (a counting sort) is
// order[start[k], start[k + 1]); no groups without a volume.
struct CellOrder {
    std::vector<std::uint32_t> start, order;
    std::size_t blocks = 0;
};

CellOrder order_cells(const VolumeMesh* vol, const VolumeCells* volume, std::size_t nr) {
    std::vector<std::uint32_t> cell_start, cell_order;
    std::size_t cell_blocks = 0, num_cells = vol ? vol->num_cells() : 0;
    if (vol) {
        cell_start.assign(nr * 4 + 1, 0);
        auto key = [&](std::size_t c) {
            return volume->cell_region[CellId(c)].value * 4u + static_cast<std::uint32_t>(vol->cell_type[CellId(c)]);
        };
        for (std::size_t c = 0; c < num_cells; ++c) ++cell_start[key(c) + 1];
        for (std::size_t k = 1; k < cell_start.size(); ++k) cell_blocks += cell_start[k] != 0;
        for (std::size_t k = 1; k < cell_start.size(); ++k) cell_start[k] += cell_start[k - 1];
        cell_order.resize(num_cells);
        std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
        for (std::size_t c = 0; c < num_cells; ++c) cell_order[fill[key(c)]++] = static_cast<std::uint32_t>(c);
    }
    return {std::move(cell_start), std::move(cell_order), cell_blocks};
}

void write_block_header(Sink& s, int dim, std::size_t entity, int type, std::size_t count) {
    s.tag(dim); s.tag(static_cast<std::int64_t>(entity) + 1); s.tag(type); s.size(count);
    s.end_record();
}

// The element blocks of one kind write the elements numbered after `element`; each returns the
// last number it wrote.
std::size_t write_point_elements(Sink& s, const Brep& brep, const io::OutputNodes& nodes, std::size_t element) {
    auto node_of = [&](MeshVertexId m) { return nodes.surface_node[m.value]; };
    const std::size_t nv = brep.num_vertices();
    for (std::size_t v = 0; v < nv; ++v) {
        write_block_header(s, 0, v, 15, 1);
        s.size(++element);
        s.size(node_of(brep.vertex_mesh_vertex[VertexId(v)]) + 1);
        s.end_record();
    }
    return element;
}

std::size_t write_line_elements(Sink& s, const Brep& brep, const io::OutputNodes& nodes, std::size_t element) {
    auto node_of = [&](MeshVertexId m) { return nodes.surface_node[m.value]; };
    const std::size_t ne = brep.num_edges();
    for (std::size_t e = 0; e < ne; ++e) {
        const auto chain = brep.edge_chain[EdgeId(e)];
        if (chain.size() < 2) continue;
        write_block_header(s, 1, e, 1, chain.size() - 1);
        for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
            s.size(++element);
            s.size(node_of(chain[i]) + 1);
            s.size(node_of(chain[i + 1]) + 1);
            s.end_record();
        }
    }
    return element;
}

std::size_t write_triangle_elements(Sink& s, const Brep& brep, const io::OutputNodes& nodes, std::size_t element) {
    auto node_of = [&](MeshVertexId m) { return nodes.surface_node[m.value]; };
    const SurfaceMesh& mesh = brep.mesh;
    const std::size_t nf = brep.num_faces();
    for (std::size_t f = 0; f < nf; ++f) {
        const auto tris = brep.face_mesh_faces[FaceId(f)];
        if (tris.empty()) continue;
        write_block_header(s, 2, f, 2, tris.size());
        for (MeshFaceId t : tris) {
            s.size(++element);
            for (MeshVertexId m : mesh.triangles[t]) s.size(node_of(m) + 1);
            s.end_record();
        }
    }
    return element;
}

std::size_t write_cell_elements(Sink& s, const VolumeMesh* vol, const CellOrder& cells, std::size_t element) {
    const std::vector<std::uint32_t>& cell_start = cells.start;
    for (std::size_t k = 0; k + 1 < cell_start.size(); ++k) {
        if (cell_start[k + 1] == cell_start[k]) continue;
        write_block_header(s, 3, k / 4, io::gmsh_cell_type(static_cast<CellType>(k % 4)), cell_start[k + 1] - cell_start[k]);
        for (std::size_t i = cell_start[k]; i < cell_start[k + 1]; ++i) {
            s.size(++element);
            for (MeshVertexId n : vol->cell_nodes[CellId(cells.order[i])]) s.size(n.value + 1);
            s.end_record();
        }
    }
    return element;
}

// $Elements: points on TVs, lines on TEs, triangles on TFs, cells on TRs by type.
void write_elements(Sink& s, const Brep& brep, const io::OutputNodes& nodes, const VolumeCells* volume) {
    const VolumeMesh* vol = nodes.volume;
    const std::size_t nv = brep.num_vertices(), ne = brep.num_edges(), nf = brep.num_faces();
    std::size_t num_lines = 0, line_blocks = 0, tri_blocks = 0;
    for (std::size_t e = 0; e < ne; ++e) {
        const std::size_t n = brep.edge_chain.row_size(EdgeId(e));
        num_lines += n > 1 ? n - 1 : 0;
        line_blocks += n > 1;
    }
    for (std::size_t f = 0; f < nf; ++f) tri_blocks += brep.face_mesh_faces.row_size(FaceId(f)) != 0;
    const CellOrder cells = order_cells(vol, volume, brep.num_regions());
    const std::size_t num_cells = vol ? vol->num_cells() : 0;
    const std::size_t num_elements = nv + num_lines + brep.mesh.num_triangles() + num_cells;
    s.text("$Elements\n");
    s.size(nv + line_blocks + tri_blocks + cells.blocks);
    s.size(num_elements);
    s.size(num_elements ? 1 : 0);
    s.size(num_elements);
    s.end_record();
    std::size_t element = 0;
    element = write_point_elements(s, brep, nodes, element);
    element = write_line_elements(s, brep, nodes, element);
    element = write_triangle_elements(s, brep, nodes, element);
    write_cell_elements(s, vol, cells, element);
    s.end_section("Elements");
}

}  // namespace

std::vector<std::string> write_msh(std::ostream& out, const Brep& brep, const MshOptions& options) {
    const io::OutputNodes nodes = io::output_nodes(brep, options.volume);
    const VolumeMesh* vol = nodes.volume;
    const Layout layout = lay_out(brep, nodes, options.volume);
    Physicals phys = physical_tags(brep);
    Names names = physical_names(options, vol, brep.mesh);

    Sink s(out, options.binary);
    write_mesh_format(s, options.binary);
    write_physical_names(s, phys, names);
    write_entities(s, brep, phys, layout);
    write_nodes(s, brep, layout, vol);
    write_elements(s, brep, nodes, options.volume);
    s.flush();
    return std::move(phys.notes);
}

std::vector<std::string> write_msh(const std::string& path, const Brep& brep, const MshOptions& options) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw IoError(path, 0, "cannot open for writing");
    auto notes = write_msh(out, brep, options);
    out.close();
    if (!out) throw IoError(path, 0, "cannot write (disk full?)");
    return notes;
}

}  // namespace meshbrep
