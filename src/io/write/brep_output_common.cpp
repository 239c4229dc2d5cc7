// Consistency checks of the BRep tables before writing (every id in range, one row per entity)
// and the surface-MV -> output-node map of the writers. O(#MV + #MF + #cells).
#include "io/write/brep_output_common.hpp"

#include <algorithm>
#include <string>

#include "meshbrep/errors.hpp"

namespace meshbrep::io {
namespace {

void require(bool ok, const std::string& what) {
    if (!ok) throw InvalidInput("cannot write the BRep: " + what);
}

template <class Csr>
void check_rows(const Csr& csr, std::size_t rows, std::size_t limit, const char* name) {
    require(csr.size() == rows, std::string(name) + " has " + std::to_string(csr.size()) +
                                    " rows, expected " + std::to_string(rows));
    for (const auto& x : csr.items()) {
        std::uint32_t v;
        if constexpr (requires { x.value; }) v = x.value;
        else if constexpr (requires { x.edge; }) v = x.edge.value;
        else v = x.face.value;
        require(v < limit, std::string(name) + " refers to " + std::to_string(v) + " of " +
                               std::to_string(limit));
    }
}

// Surface MV -> volume node with the same coordinates: the identity when it holds, else by
// sorting both point sets (the surface of a volume copies its nodes' coordinates exactly).
// O(n log n). A surface point missing from the volume, or matching two nodes, is refused.
std::vector<std::uint32_t> match_by_coordinates(const SurfaceMesh& mesh, const VolumeMesh& vol) {
    const std::size_t nmv = mesh.num_vertices(), nn = vol.points.size();
    std::vector<std::uint32_t> map(nmv);
    bool identity = nmv <= nn;
    for (std::size_t m = 0; identity && m < nmv; ++m) {
        identity = mesh.points[MeshVertexId(m)] == vol.points[MeshVertexId(m)];
        map[m] = static_cast<std::uint32_t>(m);
    }
    if (identity) return map;
    auto by_point = [](const auto& points) {
        std::vector<std::uint32_t> order(points.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
        std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
            return points[MeshVertexId(a)] < points[MeshVertexId(b)];
        });
        return order;
    };
    const auto s = by_point(mesh.points), v = by_point(vol.points);
    std::size_t j = 0;
    for (std::uint32_t m : s) {
        const Point& p = mesh.points[MeshVertexId(m)];
        while (j < nn && vol.points[MeshVertexId(v[j])] < p) ++j;
        require(j < nn && vol.points[MeshVertexId(v[j])] == p,
                "surface vertex " + std::to_string(m) + " is no volume node: surface_node needed");
        require(j + 1 == nn || vol.points[MeshVertexId(v[j + 1])] != p,
                "surface vertex " + std::to_string(m) + " matches two coincident volume nodes: surface_node needed");
        map[m] = v[j];
    }
    return map;
}

}  // namespace

OutputNodes output_nodes(const Brep& brep, const VolumeCells* volume) {
    const SurfaceMesh& mesh = brep.mesh;
    const std::size_t nmv = mesh.num_vertices(), nmf = mesh.num_triangles();
    const std::size_t nv = brep.num_vertices(), ne = brep.num_edges(), nl = brep.num_loops(),
                      nf = brep.num_faces(), ns = brep.num_shells(), nr = brep.num_regions();
    for (const auto& t : mesh.triangles)
        for (MeshVertexId m : t) require(m.value < nmv, "a triangle refers to a missing vertex");
    for (MeshVertexId m : brep.vertex_mesh_vertex) require(m.value < nmv, "a TV refers to a missing MV");
    check_rows(brep.edge_chain, ne, nmv, "edge_chain");
    for (const auto& ends : brep.edge_ends)
        for (VertexId v : ends) require(!v.valid() || v.value < nv, "a TE end refers to a missing TV");
    check_rows(brep.loop_uses, nl, ne, "loop_uses");
    check_rows(brep.face_loops, nf, nl, "face_loops");
    check_rows(brep.face_mesh_faces, nf, nmf, "face_mesh_faces");
    check_rows(brep.shell_uses, ns, nf, "shell_uses");
    check_rows(brep.region_shells, nr, ns, "region_shells");
    require(brep.region_tag.size() == nr, "region_tag has the wrong size");
    for (const auto& p : brep.face_regions)
        for (RegionId r : {p.front, p.back}) require(!r.valid() || r.value < nr, "a TF side refers to a missing TR");

    OutputNodes out;
    out.surface_node.resize(nmv);
    if (!volume || !volume->mesh) {
        out.count = nmv;
        for (std::size_t m = 0; m < nmv; ++m) out.surface_node[m] = static_cast<std::uint32_t>(m);
        return out;
    }
    const VolumeMesh& vol = *volume->mesh;
    out.volume = &vol;
    out.count = vol.points.size();
    require(volume->cell_region.size() == vol.num_cells(), "cell_region needs one TR per cell");
    require(vol.cell_nodes.size() == vol.num_cells(), "cell_nodes needs one row per cell");
    for (RegionId r : volume->cell_region) require(r.valid() && r.value < nr, "a cell has no valid TR");
    for (MeshVertexId n : vol.cell_nodes.items()) require(n.value < out.count, "a cell refers to a missing node");
    for (std::size_t c = 0; c < vol.num_cells(); ++c)
        require(vol.cell_nodes.row_size(CellId(c)) == static_cast<std::size_t>(corner_count(vol.cell_type[CellId(c)])),
                "cell " + std::to_string(c) + " has the wrong number of corners");
    if (volume->surface_node.empty()) {
        out.surface_node = match_by_coordinates(mesh, vol);
    } else {
        require(volume->surface_node.size() == nmv, "surface_node needs one node per surface vertex");
        for (std::size_t m = 0; m < nmv; ++m) {
            const MeshVertexId n = volume->surface_node[MeshVertexId(m)];
            require(n.valid() && n.value < out.count, "surface_node refers to a missing node");
            out.surface_node[m] = n.value;
        }
    }
    return out;
}

}  // namespace meshbrep::io
