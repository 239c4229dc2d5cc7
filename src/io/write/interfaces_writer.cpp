// write_interfaces (interfaces.hpp): the interface TFs as a surface file, one group per region
// pair, every triangle oriented to point into the pair's larger tag. ASCII throughout; through
// TextOut, so a failed write leaves nothing under the name. O(interface triangles + points).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "io/read/file_bytes.hpp"
#include "io/write/text_out.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/interfaces.hpp"
#include "meshbrep/plc.hpp"

namespace meshbrep {
namespace {

// The triangles of the pairs, oriented, and the points they use renumbered from 0.
struct Oriented {
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::size_t> pair;   // per triangle: index into the pairs
    std::vector<FaceId> face;        // per triangle: its TF
    std::vector<MeshVertexId> points;  // output point -> MV
};

Oriented orient(const Brep& brep, const std::vector<InterfacePair>& pairs) {
    Oriented o;
    std::vector<std::uint32_t> index(brep.mesh.num_vertices(), UINT32_MAX);
    for (std::size_t k = 0; k < pairs.size(); ++k)
        for (FaceId f : pairs[k].faces) {
            // the normal points into the front region: flip where the front is the smaller tag
            const bool flip = region_attribute(brep, brep.face_regions[f].front) != pairs[k].high;
            for (MeshFaceId t : brep.face_mesh_faces[f]) {
                std::array<std::uint32_t, 3> tri;
                for (int i = 0; i < 3; ++i) {
                    const MeshVertexId v = brep.mesh.triangles[t][i];
                    if (index[v.value] == UINT32_MAX) index[v.value] = std::uint32_t(o.points.size()), o.points.push_back(v);
                    tri[i] = index[v.value];
                }
                if (flip) std::swap(tri[1], tri[2]);
                o.triangles.push_back(tri);
                o.pair.push_back(k);
                o.face.push_back(f);
            }
        }
    return o;
}

void stl(io::TextOut& out, const Brep& brep, const std::vector<InterfacePair>& pairs, const Oriented& o) {
    std::size_t t = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        out << "solid " << pairs[k].name << '\n';
        for (; t < o.triangles.size() && o.pair[t] == k; ++t) {
            const Point* p[3];
            for (int i = 0; i < 3; ++i) p[i] = &brep.mesh.points[o.points[o.triangles[t][i]]];
            const double u[3] = {(*p[1])[0] - (*p[0])[0], (*p[1])[1] - (*p[0])[1], (*p[1])[2] - (*p[0])[2]};
            const double v[3] = {(*p[2])[0] - (*p[0])[0], (*p[2])[1] - (*p[0])[1], (*p[2])[2] - (*p[0])[2]};
            double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
            const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            for (double& c : n) c = len > 0 ? c / len : 0;
            out << "facet normal " << n[0] << ' ' << n[1] << ' ' << n[2] << "\nouter loop\n";
            for (int i = 0; i < 3; ++i) out << "vertex " << (*p[i])[0] << ' ' << (*p[i])[1] << ' ' << (*p[i])[2] << '\n';
            out << "endloop\nendfacet\n";
        }
        out << "endsolid " << pairs[k].name << '\n';
    }
}

void points(io::TextOut& out, const Brep& brep, const Oriented& o, const char* before, const char* sep) {
    for (MeshVertexId v : o.points) {
        const Point& p = brep.mesh.points[v];
        out << before << p[0] << sep << p[1] << sep << p[2] << '\n';
    }
}

void obj(io::TextOut& out, const Brep& brep, const std::vector<InterfacePair>& pairs, const Oriented& o) {
    out << "# interfaces between regions, a group per pair of region tags\n";
    points(out, brep, o, "v ", " ");
    std::size_t t = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        out << "g " << pairs[k].name << '\n';
        for (; t < o.triangles.size() && o.pair[t] == k; ++t)
            out << "f " << o.triangles[t][0] + 1 << ' ' << o.triangles[t][1] + 1 << ' ' << o.triangles[t][2] + 1 << '\n';
    }
}

void vtu(io::TextOut& out, const Brep& brep, const std::vector<InterfacePair>& pairs, const Oriented& o) {
    const std::size_t nt = o.triangles.size();
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
           "<UnstructuredGrid>\n<Piece NumberOfPoints=\""
        << o.points.size() << "\" NumberOfCells=\"" << nt << "\">\n<CellData Scalars=\"pair\">\n";
    auto array = [&](const char* name, auto value) {
        out << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
        for (std::size_t t = 0; t < nt; ++t) out << value(t) << (t % 10 == 9 ? '\n' : ' ');
        out << "\n</DataArray>\n";
    };
    array("pair", [&](std::size_t t) { return double(o.pair[t]); });
    array("face", [&](std::size_t t) { return double(o.face[t].value); });
    array("back_tag", [&](std::size_t t) { return pairs[o.pair[t]].low; });
    array("front_tag", [&](std::size_t t) { return pairs[o.pair[t]].high; });
    out << "</CellData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    points(out, brep, o, "", " ");
    out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const auto& tri : o.triangles) out << tri[0] << ' ' << tri[1] << ' ' << tri[2] << '\n';
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t t = 0; t < nt; ++t) out << 3 * (t + 1) << (t % 10 == 9 ? '\n' : ' ');
    out << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t t = 0; t < nt; ++t) out << "5" << (t % 20 == 19 ? '\n' : ' ');
    out << "\n</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

void msh(io::TextOut& out, const Brep& brep, const std::vector<InterfacePair>& pairs, const Oriented& o) {
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n" << pairs.size() << '\n';
    for (std::size_t k = 0; k < pairs.size(); ++k) out << "2 " << k + 1 << " \"" << pairs[k].name << "\"\n";
    out << "$EndPhysicalNames\n$Nodes\n" << o.points.size() << '\n';
    for (std::size_t i = 0; i < o.points.size(); ++i) {
        const Point& p = brep.mesh.points[o.points[i]];
        out << i + 1 << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    }
    out << "$EndNodes\n$Elements\n" << o.triangles.size() << '\n';
    for (std::size_t t = 0; t < o.triangles.size(); ++t)
        out << t + 1 << " 2 2 " << o.pair[t] + 1 << ' ' << o.face[t].value + 1 << ' ' << o.triangles[t][0] + 1 << ' '
            << o.triangles[t][1] + 1 << ' ' << o.triangles[t][2] + 1 << '\n';
    out << "$EndElements\n";
}

}  // namespace

bool is_interfaces_output(const std::string& path) {
    const std::string ext = io::extension_of(path);
    return ext == "stl" || ext == "obj" || ext == "vtu" || ext == "msh";
}

void write_interfaces(const std::string& path, const Brep& brep, const std::vector<InterfacePair>& pairs) {
    const std::string ext = io::extension_of(path);
    if (!is_interfaces_output(path))
        throw IoError(path, 0, "--interfaces: no surface writer for '." + ext + "' (use .stl, .obj, .vtu or .msh)");
    const Oriented o = orient(brep, pairs);
    io::TextOut out(path);
    if (ext == "stl") stl(out, brep, pairs, o);
    else if (ext == "obj") obj(out, brep, pairs, o);
    else if (ext == "vtu") vtu(out, brep, pairs, o);
    else msh(out, brep, pairs, o);
    out.save();
}

}  // namespace meshbrep
