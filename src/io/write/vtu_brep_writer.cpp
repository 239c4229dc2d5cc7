// VTK XML UnstructuredGrid of a BRep for ParaView and meshio: MFs with their TF/TR/TS ids, TEs as
// lines, optionally the volume cells with their TR (ASCII or inline base64). O(#MV + #MF + #cells).
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "io/write/base64.hpp"
#include "io/write/brep_output_common.hpp"
#include "io/cell_kinds.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/plc.hpp"
#include "meshbrep/write_brep.hpp"

namespace meshbrep {
namespace {

template <class T> constexpr const char* vtk_type();
template <> constexpr const char* vtk_type<std::int32_t>() { return "Int32"; }
template <> constexpr const char* vtk_type<std::int64_t>() { return "Int64"; }
template <> constexpr const char* vtk_type<std::uint8_t>() { return "UInt8"; }
template <> constexpr const char* vtk_type<double>() { return "Float64"; }

class VtuSink {
public:
    VtuSink(std::ostream& out, bool binary) : out_(out), binary_(binary) {}
    void text(const std::string& s) { out_ << s; }
    template <class T>
    void array(const char* name, const std::vector<T>& v, int components = 1) {
        std::string head = std::string("<DataArray type=\"") + vtk_type<T>() + "\"";
        if (name) head += std::string(" Name=\"") + name + "\"";
        if (components > 1) head += " NumberOfComponents=\"" + std::to_string(components) + "\"";
        head += binary_ ? " format=\"binary\">\n" : " format=\"ascii\">\n";
        std::string body;
        if (binary_) {
            io::append_vtk_block(body, v.data(), v.size() * sizeof(T));  // VTK's uncompressed layout
            body += '\n';
        } else {
            body.reserve(v.size() * 8);
            for (std::size_t i = 0; i < v.size(); ++i) {
                const std::size_t at = body.size();
                body.resize(at + 32);  // formatted in place: no copy
                auto r = std::to_chars(body.data() + at, body.data() + body.size(), +v[i]);
                body.resize(static_cast<std::size_t>(r.ptr - body.data()));
                body += (i + 1) % (components > 1 ? components : 10) == 0 ? '\n' : ' ';
            }
            if (body.empty() || body.back() != '\n') body += '\n';
        }
        out_ << head << body << "</DataArray>\n";
    }

private:
    std::ostream& out_;
    bool binary_;
};


}  // namespace

void write_vtu(std::ostream& out, const Brep& brep, const VtuOptions& options) {
    const io::OutputNodes nodes = io::output_nodes(brep, options.volume);
    const VolumeMesh* vol = nodes.volume;
    const SurfaceMesh& mesh = brep.mesh;
    const std::size_t nf = brep.num_faces(), ne = brep.num_edges(), nmf = mesh.num_triangles();

    // Per TF: the shells using it reversed (front side) and same (back side).
    std::vector<std::int32_t> front_shell(nf, -1), back_shell(nf, -1);
    for (std::size_t s = 0; s < brep.num_shells(); ++s)
        for (const FaceUse& u : brep.shell_uses[ShellId(s)])
            (u.reversed ? front_shell : back_shell)[u.face.value] = static_cast<std::int32_t>(s);
    std::vector<std::int32_t> mf_face(nmf, -1);
    for (std::size_t f = 0; f < nf; ++f)
        for (MeshFaceId t : brep.face_mesh_faces[FaceId(f)]) mf_face[t.value] = static_cast<std::int32_t>(f);

    std::vector<double> points;
    points.reserve(nodes.count * 3);
    for (std::size_t n = 0; n < nodes.count; ++n) {
        const Point& p = vol ? vol->points[MeshVertexId(n)] : mesh.points[MeshVertexId(n)];
        points.insert(points.end(), p.begin(), p.end());
    }
    std::vector<std::int32_t> vertex(nodes.count, -1);
    for (std::size_t v = 0; v < brep.num_vertices(); ++v)
        vertex[nodes.surface_node[brep.vertex_mesh_vertex[VertexId(v)].value]] = static_cast<std::int32_t>(v);

    std::vector<std::int64_t> connectivity, offsets;
    std::vector<std::uint8_t> types;
    std::vector<std::int32_t> face, front_region, back_region, fshell, bshell, shell, edge, region;
    std::vector<std::int32_t> front_tag, back_tag, surface_tag, region_tag;
    auto id = [](auto x) { return x.valid() ? static_cast<std::int32_t>(x.value) : -1; };
    // A region's tag as every output gives it (region_attribute: the TR index + 1 without input
    // tags); -1 outside, as the index arrays.
    auto tag = [&](RegionId r) { return r.valid() ? static_cast<std::int32_t>(region_attribute(brep, r)) : -1; };
    auto close_cell = [&](std::uint8_t type, std::int32_t f, std::int32_t e, std::int32_t r) {
        offsets.push_back(static_cast<std::int64_t>(connectivity.size()));  // VTK: end of the cell
        types.push_back(type);
        face.push_back(f);
        edge.push_back(e);
        region.push_back(r);
        region_tag.push_back(r >= 0 ? tag(RegionId(static_cast<std::uint32_t>(r))) : -1);
        const bool on_face = f >= 0;
        const RegionPair sides = on_face ? brep.face_regions[FaceId(f)] : RegionPair{};
        front_region.push_back(id(sides.front));
        back_region.push_back(id(sides.back));
        front_tag.push_back(tag(sides.front));
        back_tag.push_back(tag(sides.back));
        const Tag st = on_face && std::size_t(f) < brep.face_surface_tag.size() ? brep.face_surface_tag[FaceId(f)] : kNoTag;
        surface_tag.push_back(st == kNoTag ? -1 : static_cast<std::int32_t>(st));
        fshell.push_back(on_face ? front_shell[f] : -1);
        bshell.push_back(on_face ? back_shell[f] : -1);
        shell.push_back(!on_face ? -1 : back_shell[f] >= 0 ? back_shell[f] : front_shell[f]);
    };
    for (std::size_t t = 0; t < nmf; ++t) {
        for (MeshVertexId m : mesh.triangles[MeshFaceId(t)]) connectivity.push_back(nodes.surface_node[m.value]);
        close_cell(5, mf_face[t], -1, -1);
    }
    for (std::size_t e = 0; e < ne; ++e) {
        const auto chain = brep.edge_chain[EdgeId(e)];
        for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
            connectivity.push_back(nodes.surface_node[chain[i].value]);
            connectivity.push_back(nodes.surface_node[chain[i + 1].value]);
            close_cell(3, -1, static_cast<std::int32_t>(e), -1);
        }
    }
    const bool cells = vol != nullptr;
    if (cells) {
        for (std::size_t c = 0; c < vol->num_cells(); ++c) {
            const auto corners = vol->cell_nodes[CellId(c)];
            const CellType type = vol->cell_type[CellId(c)];
            if (type == CellType::wedge) {
                for (int k : io::kVtkWedgeToGmsh) connectivity.push_back(corners[k].value);  // self-inverse
            } else {
                for (MeshVertexId n : corners) connectivity.push_back(n.value);
            }
            close_cell(io::vtk_cell_type(type), -1, -1, id(options.volume->cell_region[CellId(c)]));
        }
    }

    VtuSink s(out, options.binary);
    s.text("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
           "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n");
    s.text("<Piece NumberOfPoints=\"" + std::to_string(nodes.count) + "\" NumberOfCells=\"" +
           std::to_string(types.size()) + "\">\n");
    s.text("<PointData Scalars=\"vertex\">\n");
    s.array("vertex", vertex);
    s.text("</PointData>\n<CellData Scalars=\"face\">\n");
    s.array("face", face);
    s.array("front_tag", front_tag);
    s.array("back_tag", back_tag);
    s.array("surface_tag", surface_tag);
    s.array("front_region_index", front_region);
    s.array("back_region_index", back_region);
    s.array("shell", shell);
    s.array("front_shell", fshell);
    s.array("back_shell", bshell);
    s.array("edge", edge);
    if (cells) {
        s.array("region", region_tag);
        s.array("region_index", region);
    }
    s.text("</CellData>\n<Points>\n");
    s.array(nullptr, points, 3);
    s.text("</Points>\n<Cells>\n");
    s.array("connectivity", connectivity);
    s.array("offsets", offsets);
    s.array("types", types);
    s.text("</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
}

void write_vtu(const std::string& path, const Brep& brep, const VtuOptions& options) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw IoError(path, 0, "cannot open for writing");
    write_vtu(out, brep, options);
    out.close();
    if (!out) throw IoError(path, 0, "cannot write (disk full?)");
}

}  // namespace meshbrep
