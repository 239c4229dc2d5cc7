// Python bindings (pybind11) of the in-memory API: meshbrep.read, extract, remesh, the BRep as numpy
// arrays. Meshes follow meshio's habits (points, cells as [(type, array)], cell_data {name: [array
// per block]}); result arrays are handed over without a copy (a capsule owns the C++ vector, or
// the BRep object is the array's base). O(size) conversions at the boundary only.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include "meshbrep/meshbrep.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using namespace meshbrep;

namespace {

// A vector handed to numpy: moved into the heap, freed by the capsule when the array dies.
template <class T>
py::array_t<T> give(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
    auto* owner = new std::vector<T>(std::move(v));
    py::capsule cap(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>(shape, owner->data(), cap);
}

// ARRAY made read-only: the BRep's arrays describe it, writing into them would change nothing.
template <class A>
A frozen(A array) {
    py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return array;
}

// A read-only view into memory owned by `base` (a Brep object).
template <class T>
py::array view(const T* data, std::vector<py::ssize_t> shape, py::handle base) {
    py::array a(py::dtype::of<T>(), shape, data, base);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

const char* meshio_name(CellType t) {
    switch (t) {
        case CellType::tet: return "tetra";
        case CellType::hex: return "hexahedron";
        case CellType::wedge: return "wedge";
        case CellType::pyramid: return "pyramid";
    }
    return "?";
}

bool cell_type_of(const std::string& name, CellType& t) {
    if (name == "tetra") t = CellType::tet;
    else if (name == "hexahedron") t = CellType::hex;
    else if (name == "wedge") t = CellType::wedge;
    else if (name == "pyramid") t = CellType::pyramid;
    else return false;
    return true;
}

// What read() returns and extract()/remesh() accept: meshio's three fields.
struct MeshData {
    py::array points;
    py::list cells;      // [(type, array)]
    py::dict cell_data;  // name -> [array per block]
    py::dict point_data; // name -> array (N,) or (N, components)
    py::dict field_data; // physical name -> [tag, dimension], as meshio keeps Gmsh's names
    std::string kind;    // "volume" or "surface"
    std::string format;  // as read, "remesh" or "python"
    std::vector<std::string> notes;
    // As meshio.Mesh; the tags also as gmsh:physical and gmsh:geometrical (meshio's Gmsh writer
    // wants both), so that to_meshio().write("x.msh") keeps them.
    py::object to_meshio() const {
        py::object meshio = py::module_::import("meshio");
        py::dict cd;
        for (auto item : cell_data) cd[item.first] = item.second;
        if (cell_data.contains("tag")) {
            if (!cd.contains("gmsh:physical")) cd["gmsh:physical"] = cell_data["tag"];
            if (!cd.contains("gmsh:geometrical")) cd["gmsh:geometrical"] = cell_data["tag"];
        }
        return meshio.attr("Mesh")(points, cells, py::arg("point_data") = point_data, py::arg("cell_data") = cd,
                                   py::arg("field_data") = field_data);
    }
    std::string repr() const {
        std::string s = "<meshbrep.Mesh (" + kind + "), " + std::to_string(py::len(points)) + " points";
        for (py::handle b : cells) {
            py::tuple t = py::reinterpret_borrow<py::tuple>(b);
            s += ", " + std::to_string(py::len(t[1])) + " " + std::string(py::str(t[0]));
        }
        s += "; cell_data " + std::string(py::str(py::list(cell_data.attr("keys")())));
        if (py::len(point_data)) s += ", point_data " + std::string(py::str(py::list(point_data.attr("keys")())));
        return s + ">";
    }
};

// A field's rows ROWS (all when empty) as meshio holds them: (n,) for one component, else (n, k).
py::array field_array(const MeshField& f, std::size_t count, const std::vector<std::uint32_t>* rows = nullptr) {
    const auto k = std::size_t(f.components);
    std::vector<double> v;
    if (!rows) v.assign(f.values.begin(), f.values.begin() + std::ptrdiff_t(count * k));
    else
        for (std::uint32_t r : *rows) v.insert(v.end(), f.values.begin() + std::ptrdiff_t(r * k), f.values.begin() + std::ptrdiff_t((r + 1) * k));
    const py::ssize_t n = py::ssize_t(rows ? rows->size() : count);
    if (k == 1) return give(std::move(v), {n});
    return give(std::move(v), {n, py::ssize_t(k)});
}

py::array nan_array(const MeshField& f, std::size_t n) {
    std::vector<double> v(n * std::size_t(f.components), std::numeric_limits<double>::quiet_NaN());
    if (f.components == 1) return give(std::move(v), {py::ssize_t(n)});
    return give(std::move(v), {py::ssize_t(n), py::ssize_t(f.components)});
}

// The mesh's fields into D: point_data, and cell_data per block as meshio has it: the cells of
// each volume block (block_cells: their cell ids) and NaN on the `facet_rows` of the facet blocks.
void put_fields(MeshData& d, const VolumeMesh& m, const std::vector<std::vector<std::uint32_t>>& block_cells,
                const std::vector<std::size_t>& facet_rows) {
    for (const auto& [name, f] : m.node_fields) d.point_data[py::str(name)] = field_array(f, m.points.size());
    for (const auto& [name, f] : m.cell_fields) {
        if (d.cell_data.contains(name)) continue;  // the tags keep their name
        py::list blocks;
        for (const auto& rows : block_cells) blocks.append(field_array(f, rows.size(), &rows));
        for (std::size_t n : facet_rows) blocks.append(nan_array(f, n));
        d.cell_data[py::str(name)] = blocks;
    }
}

MeshData from_volume(const VolumeMesh& m) {
    MeshData d;
    d.kind = "volume";
    std::vector<double> xyz;
    xyz.reserve(3 * m.points.size());
    for (const Point& p : m.points) xyz.insert(xyz.end(), p.begin(), p.end());
    d.points = give(std::move(xyz), {py::ssize_t(m.points.size()), 3});
    py::list tags;
    std::vector<std::vector<std::uint32_t>> block_cells;
    std::vector<std::size_t> facet_rows;
    // One block per cell type, in order of first appearance; cells keep their relative order.
    for (CellType t : {CellType::tet, CellType::hex, CellType::wedge, CellType::pyramid}) {
        std::vector<std::int64_t> conn;
        std::vector<std::int32_t> tg;
        std::vector<std::uint32_t> ids;
        for (std::uint32_t c = 0; c < m.num_cells(); ++c)
            if (m.cell_type[CellId(c)] == t) {
                for (MeshVertexId v : m.cell_nodes[CellId(c)]) conn.push_back(v.value);
                tg.push_back(m.cell_tag[CellId(c)]);
                ids.push_back(c);
            }
        if (tg.empty()) continue;
        block_cells.push_back(std::move(ids));
        const py::ssize_t n = py::ssize_t(tg.size());
        d.cells.append(py::make_tuple(meshio_name(t), give(std::move(conn), {n, corner_count(t)})));
        tags.append(give(std::move(tg), {n}));
    }
    for (int w : {3, 4}) {
        std::vector<std::int64_t> conn;
        std::vector<std::int32_t> tg;
        for (std::uint32_t f = 0; f < m.num_facets(); ++f)
            if (m.facet_nodes.row_size(FacetId(f)) == std::size_t(w)) {
                for (MeshVertexId v : m.facet_nodes[FacetId(f)]) conn.push_back(v.value);
                tg.push_back(m.facet_tag[FacetId(f)]);
            }
        if (tg.empty()) continue;
        const py::ssize_t n = py::ssize_t(tg.size());
        facet_rows.push_back(tg.size());
        d.cells.append(py::make_tuple(w == 3 ? "triangle" : "quad", give(std::move(conn), {n, w})));
        tags.append(give(std::move(tg), {n}));
    }
    d.cell_data["tag"] = tags;
    put_fields(d, m, block_cells, facet_rows);
    for (const auto& [tag, name] : m.region_names) d.field_data[py::str(name)] = give(std::vector<std::int64_t>{tag, 3}, {2});
    for (const auto& [tag, name] : m.surface_names) d.field_data[py::str(name)] = give(std::vector<std::int64_t>{tag, 2}, {2});
    return d;
}

MeshData from_soup(const PolygonSoup& s) {
    MeshData d;
    d.kind = "surface";
    std::vector<double> xyz;
    for (const Point& p : s.points) xyz.insert(xyz.end(), p.begin(), p.end());
    d.points = give(std::move(xyz), {py::ssize_t(s.points.size()), 3});
    py::list tags;
    std::vector<std::size_t> sizes;
    for (std::uint32_t p = 0; p < s.polygons.size(); ++p) sizes.push_back(s.polygons.row_size(PolygonId(p)));
    std::sort(sizes.begin(), sizes.end());
    sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
    for (std::size_t w : sizes) {
        std::vector<std::int64_t> conn;
        std::vector<std::int32_t> tg;
        for (std::uint32_t p = 0; p < s.polygons.size(); ++p)
            if (s.polygons.row_size(PolygonId(p)) == w) {
                for (MeshVertexId v : s.polygons[PolygonId(p)]) conn.push_back(v.value);
                tg.push_back(s.polygon_tag.empty() ? 0 : s.polygon_tag[PolygonId(p)]);
            }
        const py::ssize_t n = py::ssize_t(tg.size());
        d.cells.append(py::make_tuple(w == 3 ? "triangle" : w == 4 ? "quad" : "polygon",
                                      give(std::move(conn), {n, py::ssize_t(w)})));
        tags.append(give(std::move(tg), {n}));
    }
    d.cell_data["tag"] = tags;
    return d;
}

// Python reads a copy of the file, never a mapping (ReadOptions::map_files): a file that another
// program truncates while it is mapped raises SIGBUS, which would end the interpreter.
MeshData read_py(const std::string& path, const std::string& format, const std::string& region_array) {
    MeshInput in = read_mesh(path, {.format = format, .region_array = region_array, .map_files = false});
    MeshData d = in.is_volume() ? from_volume(std::get<VolumeMesh>(in.mesh)) : from_soup(std::get<PolygonSoup>(in.mesh));
    d.format = in.report.format;
    d.notes = in.report.notes;
    return d;
}

// ---- arrays in: anything with points / cells / cell_data (meshio.Mesh, MeshData) ----

using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
using TagArray = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;
using PointArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<std::pair<std::string, py::object>> cell_blocks(py::handle cells) {
    std::vector<std::pair<std::string, py::object>> out;
    for (py::handle b : cells) {
        if (py::hasattr(b, "type") && py::hasattr(b, "data"))  // meshio.CellBlock
            out.push_back({py::str(b.attr("type")), b.attr("data")});
        else {
            py::tuple t = py::reinterpret_borrow<py::object>(b).cast<py::tuple>();
            out.push_back({t[0].cast<std::string>(), t[1]});
        }
    }
    return out;
}

// The cell_data array holding the tags: `key`, or the first of meshio's usual names present.
py::object tag_list(py::handle cell_data, const std::string& key) {
    py::dict cd = py::reinterpret_borrow<py::dict>(cell_data);
    if (!key.empty()) {
        if (!cd.contains(key)) throw InvalidInput("cell_data has no '" + key + "'");
        return cd[key.c_str()];
    }
    for (const char* k : {"tag", "region", "gmsh:physical", "medit:ref", "CellEntityIds", "material", "tetgen:ref"})
        if (cd.contains(k)) return cd[k];
    return py::none();
}

struct Input {
    std::variant<VolumeMesh, SurfaceMesh, PolygonSoup> mesh;
};

// The name tag_list picked, or "" (its array is the tags, not a field).
std::string tags_key(py::handle obj) {
    if (!py::hasattr(obj, "cell_data")) return {};
    py::dict cd = py::reinterpret_borrow<py::dict>(obj.attr("cell_data"));
    for (const char* k : {"tag", "region", "gmsh:physical", "medit:ref", "CellEntityIds", "material", "tetgen:ref"})
        if (cd.contains(k)) return k;
    return {};
}

// point_data and cell_data (but the tags) of a meshio-like mesh as fields of M: numeric arrays of
// one row per point, or per cell of each block (the volume blocks' rows, in block order, are M's
// cells). Other arrays are left out.
void add_fields(VolumeMesh& m, py::handle obj, const std::vector<std::pair<std::string, py::object>>& blocks,
                const std::string& tag_key) {
    using Reals = py::array_t<double, py::array::c_style | py::array::forcecast>;
    auto reals = [](py::handle a, std::size_t rows) -> std::optional<MeshField> {
        Reals r;
        try {
            r = Reals::ensure(a);
        } catch (const py::error_already_set&) {
            return std::nullopt;
        }
        if (!r || r.ndim() < 1 || r.ndim() > 2 || std::size_t(r.shape(0)) != rows) return std::nullopt;
        MeshField f;
        f.components = r.ndim() == 1 ? 1 : int(r.shape(1));
        if (f.components < 1) return std::nullopt;
        f.values.assign(r.data(), r.data() + r.size());
        return f;
    };
    if (py::hasattr(obj, "point_data"))
        for (auto [k, v] : py::reinterpret_borrow<py::dict>(obj.attr("point_data")))
            if (auto f = reals(v, m.points.size())) m.node_fields[py::str(k)] = std::move(*f);
    if (!py::hasattr(obj, "cell_data")) return;
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(obj.attr("cell_data"))) {
        const std::string name = py::str(k);
        if (name == tag_key || !py::isinstance<py::sequence>(v) || py::len(v) != blocks.size()) continue;
        MeshField f;
        bool ok = true;
        for (std::size_t i = 0; i < blocks.size() && ok; ++i) {
            CellType t;
            if (!cell_type_of(blocks[i].first, t)) continue;
            const auto rows = std::size_t(py::len(blocks[i].second));
            auto part = reals(v[py::int_(i)], rows);
            ok = part && (f.values.empty() || part->components == f.components);
            if (ok) f.components = part->components, f.values.insert(f.values.end(), part->values.begin(), part->values.end());
        }
        if (ok && f.values.size() == m.num_cells() * std::size_t(f.components)) m.cell_fields[name] = std::move(f);
    }
}

Input mesh_from(py::handle obj, const std::string& key) {
    if (py::isinstance<py::str>(obj)) {
        ReadOptions copy;  // a copy of the file, as read_py
        copy.map_files = false;
        MeshInput in = read_mesh(obj.cast<std::string>(), copy);
        if (in.is_volume()) return {std::move(std::get<VolumeMesh>(in.mesh))};
        return {std::move(std::get<PolygonSoup>(in.mesh))};
    }
    PointArray pts = PointArray::ensure(obj.attr("points"));
    if (!pts || pts.ndim() != 2 || pts.shape(1) != 3) throw InvalidInput("points must be an (N, 3) array");
    auto blocks = cell_blocks(obj.attr("cells"));
    py::object tags = py::hasattr(obj, "cell_data") ? tag_list(obj.attr("cell_data"), key) : py::none();
    std::vector<IndexArray> conn;
    std::vector<TagArray> tg;
    bool volume = false;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        CellType t;
        volume = volume || cell_type_of(blocks[i].first, t);
        conn.push_back(IndexArray::ensure(blocks[i].second));
        tg.push_back(tags.is_none() ? TagArray() : TagArray::ensure(tags[py::int_(i)]));
        if (!tg.back()) tg.back() = TagArray(0);
    }
    std::span<const double> xyz(pts.data(), std::size_t(pts.size()));
    if (volume) {
        std::vector<CellBlock<std::int64_t>> cb;
        std::vector<FacetBlock<std::int64_t>> fb;
        for (std::size_t i = 0; i < blocks.size(); ++i) {
            std::span<const std::int64_t> n(conn[i].data(), std::size_t(conn[i].size()));
            std::span<const Tag> t(tg[i].data(), std::size_t(tg[i].size()));
            CellType ct;
            if (cell_type_of(blocks[i].first, ct)) cb.push_back({ct, n, t});
            else if (blocks[i].first == "triangle") fb.push_back({3, n, t});
            else if (blocks[i].first == "quad") fb.push_back({4, n, t});
            // lines, vertices: not part of a volume mesh's BRep input
        }
        VolumeMesh vm = volume_mesh_from_arrays<std::int64_t>(xyz, cb, fb, 0);
        add_fields(vm, obj, blocks, key.empty() ? tags_key(obj) : key);
        return {std::move(vm)};
    }
    bool triangles_only = true;
    for (auto& b : blocks) triangles_only = triangles_only && b.first == "triangle";
    if (triangles_only && blocks.size() == 1) {
        std::span<const std::int64_t> n(conn[0].data(), std::size_t(conn[0].size()));
        std::span<const Tag> t(tg[0].data(), std::size_t(tg[0].size()));
        return {surface_mesh_from_arrays<std::int64_t>(xyz, n, t, 0)};
    }
    throw InvalidInput("surface arrays: one block of triangles expected (read polygon files by path)");
}

// ---- the BRep, owned by Python, viewed by numpy ----

struct PyBrep {
    ExtractResult result;
};

std::int64_t rid(RegionId r) { return r.valid() ? std::int64_t(r.value) : -1; }

template <class I, class T, class F>
py::tuple csr(const CsrList<I, T>& l, F item) {
    std::vector<std::uint32_t> off = l.offsets();
    std::vector<std::int64_t> it;
    it.reserve(l.items().size());
    for (const T& x : l.items()) it.push_back(item(x));
    const py::ssize_t n = py::ssize_t(it.size());
    return py::make_tuple(give(std::move(off), {py::ssize_t(l.size() + 1)}), give(std::move(it), {n}));
}

Options options_from(double crease, double corner, double quality, double max_volume, bool refine_surface,
                     const std::string& tetgen, py::object log) {
    Options o;
    o.extract.crease_deg = crease;
    o.extract.corner_deg = corner;
    o.remesh.quality = quality;
    o.remesh.plc.max_volume = max_volume;
    o.remesh.refine_surface = refine_surface;
    o.remesh.tetgen = tetgen;
    if (!log.is_none())
        o.log = [log](std::string_view stage, std::string_view msg) {
            py::gil_scoped_acquire g;
            log(std::string(stage), std::string(msg));
        };
    return o;
}

std::shared_ptr<PyBrep> extract_py(py::object mesh, const std::string& tag, double crease, double corner,
                                   const std::string& order, py::object log) {
    Options o = options_from(crease, corner, 0, 0, false, "", log);
    o.extract.order = triangle_order(order);
    Input in = mesh_from(mesh, tag);
    auto b = std::make_shared<PyBrep>();
    if (auto* v = std::get_if<VolumeMesh>(&in.mesh)) b->result = extract(*v, o);
    else if (auto* s = std::get_if<SurfaceMesh>(&in.mesh)) b->result = extract(*s, o);
    else b->result = extract_soup(std::get<PolygonSoup>(in.mesh), o.extract);
    return b;
}

MeshData remesh_out(RemeshOutput&& out) {
    MeshArrays a = to_arrays(out, 0);
    MeshData d;
    d.kind = "volume";
    d.format = "remesh";
    d.notes = out.notes;
    const py::ssize_t np = py::ssize_t(a.points.size() / 3), nt = py::ssize_t(a.tet_tags.size()),
                      nf = py::ssize_t(a.triangle_tags.size());
    d.points = give(std::move(a.points), {np, 3});
    d.cells.append(py::make_tuple("tetra", give(std::move(a.tets), {nt, 4})));
    d.cells.append(py::make_tuple("triangle", give(std::move(a.triangles), {nf, 3})));
    py::list tag, face;
    tag.append(give(std::move(a.tet_tags), {nt}));
    tag.append(give(std::move(a.triangle_tags), {nf}));
    face.append(give(std::vector<std::int32_t>(std::size_t(nt), -1), {nt}));
    face.append(give(std::move(a.triangle_face), {nf}));
    d.cell_data["tag"] = tag;
    d.cell_data["face"] = face;
    std::vector<std::uint32_t> all(out.mesh.num_cells());
    for (std::uint32_t c = 0; c < all.size(); ++c) all[c] = c;
    put_fields(d, out.mesh, {all}, {std::size_t(nf)});
    return d;
}


// A number in a note, as the CLI prints it (6 significant digits).
std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

// meshbrep.remesh: the steps of `meshbrep remesh` (features lent, BRep extracted and verified, the
// surface remeshed, TetGen), through the same library functions as the CLI.
MeshData remesh_py(py::object mesh, const std::string& tag, double crease, double corner, double quality,
                   double max_volume, bool refine_surface, const std::string& tetgen, bool carry_surface_tags,
                   const std::string& order, std::size_t max_tets, py::object log, py::object size_arg,
                   const std::string& surface_arg, py::object features_from, const std::map<Tag, double>& region_max_volume,
                   const std::vector<Tag>& only_regions, const std::vector<Tag>& skip_regions, double min_dihedral,
                   const std::map<Tag, double>& region_size, double hausdorff, double gradation, bool volume_sizing,
                   bool keep_volumes, const std::string& size_field, py::object fields, const std::string& transfer) {
    if (transfer != "average" && transfer != "conservative")
        throw InvalidInput("transfer: 'average' or 'conservative', got '" + transfer + "'");
    TransferOptions carry;  // as remesh --fields / --no-fields / --transfer
    carry.cell_mode = transfer == "conservative" ? CellTransfer::conservative : CellTransfer::average;
    const bool no_fields = !fields.is_none() && py::len(fields) == 0;
    if (!fields.is_none())
        for (py::handle f : fields) carry.fields.push_back(py::str(f));
    std::string size_text = size_arg.is_none() ? "" : py::str(size_arg).cast<std::string>();
    // As the CLI: a Hausdorff bound or region sizes alone remesh the surface at the auto size.
    if (size_text.empty() && (hausdorff > 0 || !region_size.empty() || !size_field.empty()) && surface_arg != "keep" &&
        surface_arg != "refine")
        size_text = "auto";
    if (!(hausdorff >= 0 && std::isfinite(hausdorff)))
        throw InvalidInput("--hausdorff: the distance must be positive and finite, got " + fmt(hausdorff));
    const std::string surface = surface_mode(surface_arg, refine_surface, size_text);
    const double size = surface_size(size_text);
    Options o = options_from(crease, corner, quality, max_volume, surface == "refine", tetgen, log);
    o.remesh.max_tets = max_tets;
    o.remesh.plc.only_regions = only_regions;
    o.remesh.plc.skip_regions = skip_regions;
    for (const auto& [t, v] : region_max_volume) o.remesh.plc.region_max_volume.push_back({t, v});
    o.remesh.min_dihedral = min_dihedral;
    if (const std::string problem = remesh_options_problem(o.remesh); !problem.empty()) throw InvalidInput(problem);
    o.carry_surface_tags = carry_surface_tags;
    o.extract.order = triangle_order(order);
    const std::string input = py::isinstance<py::str>(mesh) ? mesh.cast<std::string>() : std::string("mesh");
    Brep brep;
    std::vector<std::string> notes;
    std::optional<VolumeMesh> volume;             // the input, for size_field
    IdVector<MeshVertexId, MeshVertexId> mv_node;  // its node of each MV
    if (py::isinstance<PyBrep>(mesh)) {
        if (!features_from.is_none()) throw InvalidInput("features_from: needs a mesh, not a Brep");
        brep = mesh.cast<const PyBrep&>().result.brep;
    } else {
        Input in = mesh_from(mesh, tag);
        ExtractResult e;
        if (auto* v = std::get_if<VolumeMesh>(&in.mesh)) {
            if (!features_from.is_none()) {
                const std::string ref_name =
                    py::isinstance<py::str>(features_from) ? features_from.cast<std::string>() : std::string("features_from");
                Input ref = mesh_from(features_from, tag);
                auto* rv = std::get_if<VolumeMesh>(&ref.mesh);
                if (!rv) throw InvalidInput(ref_name + ": --features-from needs a volume mesh (node ids)");
                lend_features(*v, input, *rv, ref_name, o.extract);
            }
            if (o.remesh.region_names.empty()) o.remesh.region_names = v->region_names;
            e = extract(*v, o);
            const bool has_fields = !v->node_fields.empty() || !v->cell_fields.empty();
            for (const std::string& name : carry.fields)
                if (!no_fields && !v->node_fields.count(name) && !v->cell_fields.count(name))
                    throw InvalidInput(input + ": fields: no field '" + name + "' in the input");
            if (!size_field.empty() || (has_fields && !no_fields)) {
                volume = std::move(*v), mv_node = e.mesh_vertex_node;
                // untagged cells: the output's tags are their TRs' (TR id + 1), and so the fields'
                for (CellId c : volume->cell_ids())
                    if (volume->cell_tag[c] == kNoTag && e.cell_region[c].valid())
                        volume->cell_tag[c] = Tag(region_attribute(e.brep, e.cell_region[c]));
            }
        } else {
            if (!features_from.is_none())
                throw InvalidInput(input + ": --features-from needs a volume mesh input (its node ids are what it shares with the reference)");
            e = std::holds_alternative<SurfaceMesh>(in.mesh) ? extract(std::get<SurfaceMesh>(in.mesh), o)
                                                             : extract_soup(std::get<PolygonSoup>(in.mesh), o.extract);
        }
        if (!e.verify.ok()) throw InvalidInput(input + ": the BRep fails verification: " + e.verify.problems.front());
        brep = std::move(e.brep);
        notes = std::move(e.notes);
    }
    if (surface == "remesh") {
        Resurfaced re;
        try {
            SurfaceSizingOptions so;
            so.size = size, so.hausdorff = hausdorff, so.gradation = gradation;
            for (const auto& [t, h] : region_size) so.region_size.push_back({t, h});
            if (!size_field.empty()) {
                if (!volume) throw InvalidInput(input + ": size_field needs a volume mesh with node data");
                if (!(so.size > 0)) so.size = median_edge_length(brep);
                notes.push_back(apply_size_field(input, *volume, size_field, mv_node, so, o.remesh.plc));
            }
            re = resurface(brep, so, o.extract, keep_volumes);
            if (volume_sizing && re.result.brep.num_regions() > 0) {
                so.size = re.size;
                notes.push_back(add_region_volumes(re.result.brep, so, o.remesh.plc));
            }
        } catch (const InvalidInput& e) {
            throw InvalidInput(input + ": " + e.what());
        }
        brep = std::move(re.result.brep);
        for (const auto& n : re.notes) notes.push_back("surface: " + n);
        notes.push_back("surface: remeshed to edge length " + fmt(re.size) + " (" + std::to_string(re.old_triangles) +
                        " -> " + std::to_string(brep.mesh.num_triangles()) + " triangles); distance to the old surface at most " +
                        fmt(re.max_distance) + " (TF " + std::to_string(re.max_distance_face.value) + ")");
        for (RegionId r : brep.region_ids()) {
            const auto& c = re.region_change[r.value];
            notes.push_back("surface: region " + std::to_string(r.value) + " (tag " + fmt(region_attribute(brep, r)) +
                            "): volume " + fmt(c.old_volume) + " -> " + fmt(c.new_volume) + ", tolerance " + fmt(c.bound));
        }
    }
    RemeshOutput out = remesh_brep(std::move(brep), o);
    if (volume && !no_fields && (!volume->node_fields.empty() || !volume->cell_fields.empty())) {
        try {
            const TransferReport rep = transfer_fields(*volume, out.mesh, carry);
            notes.push_back("fields: carried region by region (" + transfer + " cell fields); " +
                            std::to_string(rep.nodes_outside) + " new nodes extrapolated from just outside the old cells");
        } catch (const InvalidInput& e) {
            throw InvalidInput(input + ": fields: " + e.what());
        }
    }
    MeshData d = remesh_out(std::move(out));
    d.notes.insert(d.notes.begin(), notes.begin(), notes.end());
    return d;
}

// meshbrep.write: a volume mesh (a meshbrep.Mesh or meshio.Mesh with volume cells) to PATH as
// write_volume_mesh writes it, its point_data / cell_data as fields; returns the writer's notes.
// meshbrep.Mesh(points, cells, cell_data=None, point_data=None, field_data=None), as meshio.Mesh
// takes them: cells a list of (type, array) or CellBlocks, or a dict {type: array}; 2D points get
// z = 0. Checked here (InvalidInput, a ValueError) rather than at the first use.
MeshData make_mesh(py::object points, py::object cells, py::object cell_data, py::object point_data, py::object field_data) {
    py::module_ np = py::module_::import("numpy");
    MeshData d;
    d.format = "python";
    PointArray p = PointArray::ensure(points);
    if (!p || p.ndim() != 2 || (p.shape(1) != 3 && p.shape(1) != 2))
        throw InvalidInput("Mesh: points must be an (N, 3) or (N, 2) array of numbers");
    if (p.shape(1) == 2) p = PointArray::ensure(np.attr("hstack")(py::make_tuple(p, np.attr("zeros")(py::make_tuple(p.shape(0), 1)))));
    d.points = p;
    const py::ssize_t n = p.shape(0);
    py::object blocks = py::isinstance<py::dict>(cells) ? py::object(cells.attr("items")()) : cells;
    bool volume = false;
    for (const auto& [type, data] : cell_blocks(blocks)) {
        IndexArray a = IndexArray::ensure(data);
        if (!a || a.ndim() != 2) throw InvalidInput("Mesh: the '" + type + "' block must be a 2D array of point indices");
        for (py::ssize_t i = 0; i < a.size(); ++i)
            if (a.data()[i] < 0 || a.data()[i] >= n)
                throw InvalidInput("Mesh: the '" + type + "' block refers to point " + std::to_string(a.data()[i]) + " of " +
                                   std::to_string(n));
        CellType t;
        volume = volume || cell_type_of(type, t);
        d.cells.append(py::make_tuple(type, a));
    }
    d.kind = volume ? "volume" : "surface";
    const std::size_t nb = py::len(d.cells);
    if (!cell_data.is_none())
        for (auto item : py::dict(cell_data)) {
            py::list l(py::reinterpret_borrow<py::object>(item.second));
            const std::string name = py::str(item.first);
            if (py::len(l) != nb)
                throw InvalidInput("Mesh: cell_data '" + name + "' has " + std::to_string(py::len(l)) + " arrays for " +
                                   std::to_string(nb) + " cell blocks");
            for (std::size_t b = 0; b < nb; ++b)
                if (py::len(l[b]) != py::len(py::reinterpret_borrow<py::tuple>(d.cells[b])[1]))
                    throw InvalidInput("Mesh: cell_data '" + name + "' block " + std::to_string(b) + " has " +
                                       std::to_string(py::len(l[b])) + " values for " +
                                       std::to_string(py::len(py::reinterpret_borrow<py::tuple>(d.cells[b])[1])) + " cells");
            d.cell_data[item.first] = l;
        }
    if (!point_data.is_none())
        for (auto item : py::dict(point_data)) {
            if (py::len(item.second) != std::size_t(n))
                throw InvalidInput("Mesh: point_data '" + std::string(py::str(item.first)) + "' has " +
                                   std::to_string(py::len(item.second)) + " values for " + std::to_string(n) + " points");
            d.point_data[item.first] = np.attr("asarray")(item.second);
        }
    if (!field_data.is_none()) d.field_data = py::dict(field_data);
    return d;
}

// A meshio.Mesh (or anything with its attributes) as a meshbrep.Mesh.
MeshData from_meshio(py::object m) {
    auto get = [&](const char* a) { return py::hasattr(m, a) ? m.attr(a) : py::object(py::none()); };
    return make_mesh(m.attr("points"), m.attr("cells"), get("cell_data"), get("point_data"), get("field_data"));
}

std::vector<std::string> write_py(py::object mesh, const std::string& path, const std::string& tag,
                                  const std::string& msh_version, const std::string& temperature) {
    Input in = mesh_from(mesh, tag);
    auto* v = std::get_if<VolumeMesh>(&in.mesh);
    if (!v) throw InvalidInput("write: needs a mesh with volume cells");
    WriteOptions w;
    w.msh_version = msh_version;
    w.temperature_field = temperature;
    return write_volume_mesh(path, *v, w);
}

}  // namespace

PYBIND11_MODULE(meshbrep, m) {
    m.doc() = "meshbrep: boundary representation of meshes (Krysl & Ortiz) and TetGen remeshing. "
              "Meshes are meshio-like: points (N,3), cells [(type, array)], cell_data {name: [array per block]}.";
    py::register_exception<IoError>(m, "IoError", PyExc_OSError);
    // A file that is not there: both meshbrep.IoError and the built-in FileNotFoundError.
    static auto* not_found = new py::object(py::module_::import("builtins").attr("type")(
        "FileNotFound", py::make_tuple(m.attr("IoError"), py::reinterpret_borrow<py::object>(PyExc_FileNotFoundError)),
        py::dict("__module__"_a = "meshbrep", "__doc__"_a = "the input file does not exist (errno, strerror, filename)")));
    m.attr("FileNotFound") = *not_found;
    py::register_exception<InvalidInput>(m, "InvalidInput", PyExc_ValueError);
    py::register_exception<TetgenError>(m, "TetgenError", PyExc_RuntimeError);
    // RemeshError carries the verification's problems as its `problems` attribute (a list of str).
    // Never destroyed: a static Python object must not be released after the interpreter is gone.
    static auto* remesh_error = new py::exception<RemeshError>(m, "RemeshError", PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr p) {
        if (!p) return;
        try {
            std::rethrow_exception(p);
        } catch (const IoError& e) {
            // a file that is not there: the built-in FileNotFoundError (an OSError, as IoError is)
            std::error_code ec;
            if (e.file().empty() || std::filesystem::exists(e.file(), ec)) throw;
            py::object err = (*not_found)(ENOENT, e.what(), e.file());
            PyErr_SetObject(not_found->ptr(), err.ptr());
        } catch (const RemeshError& e) {
            py::object err = py::reinterpret_borrow<py::object>(*remesh_error)(e.what());
            err.attr("problems") = py::cast(e.problems());
            PyErr_SetObject(remesh_error->ptr(), err.ptr());
        }
    });

    py::class_<MeshData>(m, "Mesh", "points / cells / cell_data / point_data as meshio has them; cell_data['tag'] "
                                    "holds the region tag of cells and the surface tag of triangles/quads, the other "
                                    "entries the file's fields (NaN on triangles and quads)")
        .def(py::init(&make_mesh), py::arg("points"), py::arg("cells"), py::arg("cell_data") = py::none(),
             py::arg("point_data") = py::none(), py::arg("field_data") = py::none(),
             "A mesh from arrays, as meshio.Mesh takes them: points (N,3) or (N,2); cells a list of (type, array) "
             "or a dict {type: array}, meshio's type names; cell_data {name: [array per block]} ('tag', 'region', "
             "'gmsh:physical' or 'medit:ref' hold the tags); point_data {name: array}; field_data {name: [tag, dim]}. "
             "Raises InvalidInput (a ValueError) on indices out of range or arrays of the wrong length.")
        .def_static("from_meshio", &from_meshio, py::arg("mesh"), "a meshio.Mesh as a meshbrep.Mesh (its arrays, names)")
        .def_readonly("points", &MeshData::points, "(N,3) float64: the points")
        .def_readonly("cells", &MeshData::cells, "[(type, (n,k) int64)]: the cell blocks, meshio's type names")
        .def_readonly("cell_data", &MeshData::cell_data, "{name: [array per block]}: 'tag' and the fields")
        .def_readonly("point_data", &MeshData::point_data, "{name: (N,) or (N,k)}: the node fields")
        .def_readonly("field_data", &MeshData::field_data, "{physical name: [tag, dimension]}, as meshio has Gmsh's names")
        .def_readonly("kind", &MeshData::kind, "'volume' or 'surface'")
        .def_readonly("format", &MeshData::format, "the format it was read from, 'remesh' or 'python'")
        .def_readonly("notes", &MeshData::notes, "what the reader noted (skipped sections, ...)")
        .def("to_meshio", &MeshData::to_meshio, "this mesh as a meshio.Mesh (same arrays; the tags also as "
                                                "gmsh:physical and gmsh:geometrical, names as field_data)")
        .def("write", [](py::object self, const std::string& path, const std::string& msh_version, const std::string& temperature) {
            return write_py(self, path, "", msh_version, temperature);
        }, py::arg("path"), py::arg("msh_version") = "4.1", py::arg("temperature") = "",
           "meshbrep.write(self, path, ...): a volume mesh by the extension (.msh .mesh .vtu .inp .node)")
        .def("__repr__", &MeshData::repr);
    m.attr("__version__") = "0.1.0";

    m.def("write", &write_py, py::arg("mesh"), py::arg("path"), py::arg("tag") = "", py::arg("msh_version") = "4.1",
          py::arg("temperature") = "",
          "Writes a volume mesh (meshbrep.Mesh, meshio.Mesh or a path) as meshbrep remesh -o does, by the "
          "extension: .msh, .mesh, .vtu, .inp, .node; point_data and cell_data (but the tags) go out as "
          "fields. temperature: the point_data array written as the .inp's initial temperature. Returns "
          "the notes (fields a format cannot hold). Raises InvalidInput, IoError.");
    m.def("read", &read_py, py::arg("path"), py::arg("format") = "", py::arg("region_array") = "",
          "Reads a mesh file (any format of the CLI, .gz too). Returns a Mesh; raises IoError.");

    py::class_<PyBrep, std::shared_ptr<PyBrep>>(m, "Brep", "The BRep; array properties are read-only views into it")
        .def_property_readonly("summary", [](const PyBrep& b) {
            Summary s = summary(b.result.brep);
            py::dict d;
            d["tv"] = s.tv, d["te"] = s.te, d["tl"] = s.tl, d["tf"] = s.tf, d["ts"] = s.ts, d["tr"] = s.tr;
            return d;
        }, "{'tv', 'te', 'tl', 'tf', 'ts', 'tr'}: the counts of each kind")
        .def_property_readonly("points", [](py::object self) {
            const auto& p = self.cast<const PyBrep&>().result.brep.mesh.points.raw();
            return view(p.empty() ? nullptr : p[0].data(), {py::ssize_t(p.size()), 3}, self);
        }, "(N,3) float64: the surface the BRep is built on")
        .def_property_readonly("triangles", [](py::object self) {
            const auto& t = self.cast<const PyBrep&>().result.brep.mesh.triangles.raw();
            static_assert(sizeof(std::array<MeshVertexId, 3>) == 3 * sizeof(std::uint32_t));
            return view(reinterpret_cast<const std::uint32_t*>(t.data()), {py::ssize_t(t.size()), 3}, self);
        }, "(M,3) uint32: oriented triangles")
        .def_property_readonly("triangle_face", [](py::object self) {
            const auto& t = self.cast<const PyBrep&>().result.brep.mesh_face_face.raw();
            return view(reinterpret_cast<const std::uint32_t*>(t.data()), {py::ssize_t(t.size())}, self);
        }, "(M,) uint32: the TF of each triangle")
        .def_property_readonly("triangle_polygon", [](py::object self) {
            const auto& t = self.cast<const PyBrep&>().result.triangle_polygon.raw();
            return view(reinterpret_cast<const std::uint32_t*>(t.data()), {py::ssize_t(t.size())}, self);
        }, "(M,) uint32: polygon input: the input polygon (e.g. STL facet) of each triangle; empty otherwise")
        .def_property_readonly("order", [](const PyBrep& b) { return std::string(order_name(b.result.order)); },
            "'morton' or 'input': the order the triangles are in (the JSON's options.order)")
        .def_property_readonly("face_regions", [](const PyBrep& b) {
            std::vector<std::int64_t> v;
            for (const RegionPair& p : b.result.brep.face_regions) v.insert(v.end(), {rid(p.front), rid(p.back)});
            const py::ssize_t n = py::ssize_t(v.size() / 2);
            return frozen(give(std::move(v), {n, 2}));
        }, "(F,2) int64: region index in front (normal side) and behind each TF; -1 = outside (do not index "
           "region_tag with it: face_tags gives the tags)")
        .def_property_readonly("face_tags", [](const PyBrep& b) {
            const Brep& brep = b.result.brep;
            std::vector<std::int64_t> v;
            auto tag = [&](RegionId r) { return r.valid() ? std::int64_t(region_attribute(brep, r)) : std::int64_t(-1); };
            for (const RegionPair& p : brep.face_regions) v.insert(v.end(), {tag(p.front), tag(p.back)});
            const py::ssize_t n = py::ssize_t(v.size() / 2);
            return frozen(give(std::move(v), {n, 2}));
        }, "(F,2) int64: tag of the region in front (normal side) and behind each TF, as every output gives it "
           "(the TR index + 1 where the input had no tags); meshbrep.OUTSIDE (-1) = outside")
        .def_property_readonly("face_surface_tag", [](const PyBrep& b) {
            std::vector<std::int32_t> v(b.result.brep.face_surface_tag.raw());
            return frozen(give(std::move(v), {py::ssize_t(b.result.brep.face_surface_tag.size())}));
        }, "(F,) int32: the input surface tag of each TF (INT32_MIN: none)")
        .def_property_readonly("edge_ends", [](py::object self) {
            const auto& e = self.cast<const PyBrep&>().result.brep.edge_ends.raw();
            return view(reinterpret_cast<const std::uint32_t*>(e.data()), {py::ssize_t(e.size()), 2}, self);
        }, "(E,2) uint32: the TVs at the ends of each TE (equal for a cycle)")
        .def_property_readonly("vertex_mesh_vertex", [](py::object self) {
            const auto& v = self.cast<const PyBrep&>().result.brep.vertex_mesh_vertex.raw();
            return view(reinterpret_cast<const std::uint32_t*>(v.data()), {py::ssize_t(v.size())}, self);
        }, "(V,) uint32: the MV of each TV")
        .def_property_readonly("edge_chains", [](const PyBrep& b) {
            return csr(b.result.brep.edge_chain, [](MeshVertexId v) { return std::int64_t(v.value); });
        }, "(offsets, mesh vertices): CSR of each TE's MV chain")
        .def_property_readonly("loop_uses", [](const PyBrep& b) {
            return csr(b.result.brep.loop_uses, [](EdgeUse u) { return u.reversed ? -1 - std::int64_t(u.edge.value) : std::int64_t(u.edge.value); });
        }, "(offsets, uses): CSR; a use is the TE id, or -1 - id when reversed")
        .def_property_readonly("face_loops", [](const PyBrep& b) {
            return csr(b.result.brep.face_loops, [](LoopId l) { return std::int64_t(l.value); });
        }, "(offsets, loops): CSR of each TF's TLs")
        .def_property_readonly("shell_uses", [](const PyBrep& b) {
            return csr(b.result.brep.shell_uses, [](FaceUse u) { return u.reversed ? -1 - std::int64_t(u.face.value) : std::int64_t(u.face.value); });
        }, "(offsets, uses): CSR; a use is the TF id, or -1 - id when reversed")
        .def_property_readonly("shell_region", [](const PyBrep& b) {
            std::vector<std::int64_t> v;
            for (RegionId r : b.result.brep.shell_region) v.push_back(rid(r));
            const py::ssize_t n = py::ssize_t(v.size());
            return frozen(give(std::move(v), {n}));
        }, "(S,) int64: the TR each TS bounds (-1: a shell of the outside)")
        .def_property_readonly("shell_checks", [](const PyBrep& b) {
            py::list l;
            for (const ShellCheck& c : b.result.brep.shell_checks) {
                py::dict d;
                d["components"] = c.components, d["orientable"] = c.orientable, d["closed"] = c.closed;
                d["euler"] = c.euler, d["boundary_loops"] = c.boundary_loops;
                d["genus"] = c.genus ? py::object(py::int_(*c.genus)) : py::object(py::none());
                l.append(d);
            }
            return l;
        }, "per TS: components, orientable, closed, euler, boundary_loops, genus (None when undefined)")
        .def_property_readonly("region_tag", [](const PyBrep& b) {
            std::vector<std::int32_t> v(b.result.brep.region_tag.raw());
            const py::ssize_t n = py::ssize_t(v.size());
            return frozen(give(std::move(v), {n}));
        }, "(R,) int32: input tag of each TR (INT32_MIN without tags)")
        .def_property_readonly("region_volume", [](const PyBrep& b) {
            std::vector<double> v(b.result.brep.region_volume.raw());
            const py::ssize_t n = py::ssize_t(v.size());
            return frozen(give(std::move(v), {n}));
        }, "(R,) float64: the volume each TR encloses")
        .def_property_readonly("region_shells", [](const PyBrep& b) {
            return csr(b.result.brep.region_shells, [](ShellId s) { return std::int64_t(s.value); });
        }, "(offsets, shells): CSR of each TR's TSs, the outer one first")
        .def_property_readonly("shells_ok", [](const PyBrep& b) { return shells_ok(b.result.brep); },
                               "every TS closed and orientable")
        .def_property_readonly("verify_ok", [](const PyBrep& b) { return b.result.verify.ok(); },
                               "the verifier found nothing wrong")
        .def_property_readonly("problems", [](const PyBrep& b) { return b.result.verify.problems; },
                               "what the verifier found, one line each")
        .def_property_readonly("notes", [](const PyBrep& b) { return b.result.notes; },
                               "what was dropped, repaired or decided, and the balances")
        .def("__repr__", [](const PyBrep& b) {
            const Summary c = summary(b.result.brep);
            return "<meshbrep.Brep " + std::to_string(c.tv) + " TV, " + std::to_string(c.te) + " TE, " + std::to_string(c.tl) +
                   " TL, " + std::to_string(c.tf) + " TF, " + std::to_string(c.ts) + " TS, " + std::to_string(c.tr) +
                   " TR; verify " + (b.result.verify.ok() ? "ok" : "failed") + ">";
        })
        .def("faces_between", [](const PyBrep& b, Tag x, Tag y) {
            std::vector<std::int64_t> v;
            auto side = [](Tag t) { return t == -1 ? kNoTag : t; };  // meshbrep.OUTSIDE
            for (FaceId f : faces_between(b.result.brep, side(x), side(y))) v.push_back(f.value);
            return v;
        }, py::arg("a"), py::arg("b"), "TF ids between the regions tagged a and b (meshbrep.OUTSIDE = outside)")
        .def("to_meshio", [](py::object self) {
            const PyBrep& b = self.cast<const PyBrep&>();
            py::object meshio = py::module_::import("meshio");
            py::object pts = self.attr("points"), tri = self.attr("triangles");
            py::array_t<std::int64_t> front(py::ssize_t(b.result.brep.mesh.num_triangles())),
                back(py::ssize_t(b.result.brep.mesh.num_triangles()));
            for (std::uint32_t t = 0; t < b.result.brep.mesh.num_triangles(); ++t) {
                const RegionPair p = b.result.brep.face_regions[b.result.brep.mesh_face_face[MeshFaceId(t)]];
                front.mutable_at(t) = rid(p.front);
                back.mutable_at(t) = rid(p.back);
            }
            py::list cells;
            cells.append(py::make_tuple("triangle", tri));
            py::dict cd;
            cd["face"] = py::list(py::make_tuple(self.attr("triangle_face")));
            cd["front_region_index"] = py::list(py::make_tuple(front));
            cd["back_region_index"] = py::list(py::make_tuple(back));
            py::array_t<std::int64_t> front_tag(py::ssize_t(b.result.brep.mesh.num_triangles())),
                back_tag(py::ssize_t(b.result.brep.mesh.num_triangles()));
            for (std::uint32_t t = 0; t < b.result.brep.mesh.num_triangles(); ++t) {
                const RegionPair p = b.result.brep.face_regions[b.result.brep.mesh_face_face[MeshFaceId(t)]];
                front_tag.mutable_at(t) = p.front.valid() ? std::int64_t(region_attribute(b.result.brep, p.front)) : -1;
                back_tag.mutable_at(t) = p.back.valid() ? std::int64_t(region_attribute(b.result.brep, p.back)) : -1;
            }
            cd["front_tag"] = py::list(py::make_tuple(front_tag));
            cd["back_tag"] = py::list(py::make_tuple(back_tag));
            return meshio.attr("Mesh")(pts, cells, py::arg("cell_data") = cd);
        }, "the BRep's surface as a meshio.Mesh with cell_data face, front_tag, back_tag (region tags; -1 outside) "
           "and front_region_index, back_region_index");
    m.attr("OUTSIDE") = py::int_(-1);  // the one value for "outside" in every array and output

    m.def("extract", &extract_py, py::arg("mesh"), py::arg("tag") = "", py::arg("crease") = 30.0,
          py::arg("corner") = 45.0, py::arg("order") = "auto", py::arg("log") = py::none(),
          "BRep of a mesh: a path, meshbrep.Mesh or meshio.Mesh (volume cells -> volume path with cell_data tags; "
          "one triangle block -> surface path). tag: cell_data name of the tags (default: tag, region, "
          "gmsh:physical, medit:ref, ...). order (a path to a polygon file; a mesh given as arrays keeps "
          "its order): 'auto' (the default: 'morton'), 'morton' (sort the triangles along a Morton curve "
          "first, as meshbrep extract --order; triangle_polygon maps back) or 'input' (keep the file's order). log: callable(stage, "
          "message). Raises InvalidInput, IoError.");
    m.def("remesh", &remesh_py, py::arg("mesh"), py::arg("tag") = "", py::arg("crease") = 30.0, py::arg("corner") = 45.0,
       py::arg("quality") = 0.0, py::arg("max_volume") = 0.0, py::arg("refine_surface") = false,
       py::arg("tetgen") = "", py::arg("carry_surface_tags") = true, py::arg("order") = "auto",
       py::arg("max_tets") = 0, py::arg("log") = py::none(), py::arg("size") = py::none(),
       py::arg("surface") = "", py::arg("features_from") = py::none(), py::arg("region_max_volume") = py::dict(),
       py::arg("only_regions") = std::vector<Tag>{}, py::arg("skip_regions") = std::vector<Tag>{},
       py::arg("min_dihedral") = 10.0, py::arg("region_size") = std::map<Tag, double>{}, py::arg("hausdorff") = 0.0,
       py::arg("gradation") = 2.0, py::arg("volume_sizing") = true, py::arg("keep_volumes") = true,
       py::arg("size_field") = "", py::arg("fields") = py::none(), py::arg("transfer") = "average",
       "Tet mesh of a mesh or Brep by TetGen: a Mesh with cells [('tetra', T), ('triangle', B)], cell_data "
       "'tag' (region tag of tets; patch tag of boundary triangles) and 'face' (TF of each triangle, -1 for "
       "tets). order: as for extract (a Brep given keeps its own). quality: 0 (no bound) or >= 1.0. max_tets: "
       "the most tets TetGen may make (0: what fits in half the available memory); TetGen runs with the "
       "memory that many tets take. The options of meshbrep remesh: size (a length or 'auto': every TF "
       "remeshed to that edge length first, as --size), surface ('keep', 'remesh' or 'refine', as --surface), "
       "features_from (a path or a mesh with the same node ids, as --features-from), region_max_volume "
       "({tag: volume}), only_regions / skip_regions (lists of region tags), min_dihedral (degrees, as "
       "--min-dihedral; 0: off), region_size ({tag: H}), hausdorff (a distance, 0: none), gradation, "
       "volume_sizing and keep_volumes (True/False, as --volume-sizing / --keep-volumes on|off), size_field "
       "(the name of a node field of a file's mesh, as --size-field), fields (None: every node and cell field "
       "of the input carried onto the tets region by region, as remesh does; a list of names; []: none, as "
       "--no-fields), transfer ('average' or 'conservative', as --transfer); notes gets "
       "the 'surface:' lines. Raises InvalidInput (bad input or options, or more tets than max_tets), "
       "TetgenError (TetGen failed, or needed more memory than max_tets allows), RemeshError (the mesh fails "
       "the verification; its `problems` attribute lists what failed).");
}
