// MSH 4.1 (ASCII) of a remesh result whose $Entities are the BRep it was made from: points = TVs,
// curves = TEs, surfaces = TFs, volumes = TRs, with the same tags and signed bounding lists as
// write_msh (msh_brep_writer.cpp), and every node and element classified on them, so that the next
// cycle reads its features from the file. Only the entities in the output are written (a TR left
// out, a TF between two of them and what bounds only those are not); entity tags stay id + 1.
// O(#points + #tets + #triangles).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "io/cell_kinds.hpp"
#include "io/write/mesh_fields.hpp"
#include "io/write/msh_remesh_writer.hpp"
#include "io/write/text_out.hpp"

namespace meshbrep::io {
namespace {

using Box = std::array<double, 6>;

Box empty_box() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {inf, inf, inf, -inf, -inf, -inf};
}

void grow(Box& b, const Point& p) {
    for (int k = 0; k < 3; ++k) b[k] = std::min(b[k], p[k]), b[k + 3] = std::max(b[k + 3], p[k]);
}

void put_box(TextOut& o, const Box& b) {
    for (double v : b) o << ' ' << (b[0] > b[3] ? 0.0 : v);
}

// A physical tag list: the tag when Gmsh can hold it (positive), else none.
void put_physical(TextOut& o, Tag t) {
    if (t > 0 && t != kNoTag) o << " 1 " << t;
    else o << " 0";
}

}  // namespace

bool write_msh4_remesh(const std::string& path, const Brep& brep, const RemeshResult& result) {
    const VolumeMesh& m = result.mesh;
    const std::size_t nv = brep.num_vertices(), ne = brep.num_edges(), nf = brep.num_faces(), nr = brep.num_regions();
    const std::size_t np = m.points.size(), nc = m.num_cells(), nt = m.num_facets();
    if (result.facet_face.size() != nt || result.cell_region.size() != nc || result.edge_nodes.size() != ne ||
        result.vertex_node.size() != nv || result.face_tag.size() != nf)
        return false;
    for (FacetId f : m.facet_ids())
        if (!result.facet_face[f].valid() || m.facet_nodes.row_size(f) != 3) return false;
    for (CellId c : m.cell_ids())
        if (!result.cell_region[c].valid()) return false;

    // Which entities are in the output: TRs with tets, TFs with triangles, the TEs bounding those
    // TFs, their TVs.
    std::vector<std::size_t> region_cells(nr, 0), face_tris(nf, 0);
    std::vector<Tag> region_phys(nr, 0);
    for (CellId c : m.cell_ids()) {
        const RegionId r = result.cell_region[c];
        ++region_cells[r.value];
        region_phys[r.value] = m.cell_tag[c];
    }
    for (FacetId f : m.facet_ids()) ++face_tris[result.facet_face[f].value];
    // (A BRep without loops, as some built by hand for tests, has no curves and points.)
    const bool loops = brep.face_loops.size() == nf;
    std::vector<bool> edge_in(ne, false), vertex_in(nv, false);
    for (std::size_t f = 0; f < nf && loops; ++f)
        if (face_tris[f])
            for (LoopId l : brep.face_loops[FaceId(std::uint32_t(f))])
                for (const EdgeUse& u : brep.loop_uses[l]) edge_in[u.edge.value] = true;
    for (std::size_t e = 0; e < ne; ++e)
        if (edge_in[e])
            for (VertexId v : brep.edge_ends[EdgeId(std::uint32_t(e))])
                if (v.valid() && result.vertex_node[v].valid()) vertex_in[v.value] = true;

    // Each node in the entity of lowest dimension holding it; the boxes of the entities.
    std::vector<std::int8_t> node_dim(np, 4);
    std::vector<std::uint32_t> node_entity(np, 0);
    auto place = [&](MeshVertexId n, int dim, std::size_t entity) {
        if (node_dim[n.value] > dim) node_dim[n.value] = std::int8_t(dim), node_entity[n.value] = std::uint32_t(entity);
    };
    std::vector<Box> region_box(nr, empty_box()), face_box(nf, empty_box()), edge_box(ne, empty_box());
    for (CellId c : m.cell_ids())
        for (MeshVertexId n : m.cell_nodes[c]) {
            place(n, 3, result.cell_region[c].value);
            grow(region_box[result.cell_region[c].value], m.points[n]);
        }
    for (FacetId f : m.facet_ids())
        for (MeshVertexId n : m.facet_nodes[f]) {
            place(n, 2, result.facet_face[f].value);
            grow(face_box[result.facet_face[f].value], m.points[n]);
        }
    for (std::size_t e = 0; e < ne; ++e)
        if (edge_in[e])
            for (MeshVertexId n : result.edge_nodes[EdgeId(std::uint32_t(e))]) {
                place(n, 1, e);
                grow(edge_box[e], m.points[n]);
            }
    for (std::size_t v = 0; v < nv; ++v)
        if (vertex_in[v]) place(result.vertex_node[VertexId(std::uint32_t(v))], 0, v);

    std::size_t text = 80 * np + 12 * (4 * nc + 3 * nt);
    TextOut o(path, text);
    o << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";

    // $PhysicalNames: the named physical volumes and surfaces in use, volumes first.
    {
        std::map<Tag, std::string> vol, surf;
        for (std::size_t r = 0; r < nr; ++r)
            if (region_cells[r] && region_phys[r] > 0)
                if (auto it = m.region_names.find(region_phys[r]); it != m.region_names.end()) vol.emplace(it->first, it->second);
        for (std::size_t f = 0; f < nf; ++f) {
            const Tag t = result.face_tag[FaceId(std::uint32_t(f))];
            if (face_tris[f] && t > 0)
                if (auto it = m.surface_names.find(t); it != m.surface_names.end()) surf.emplace(it->first, it->second);
        }
        if (!vol.empty() || !surf.empty()) {
            o << "$PhysicalNames\n" << vol.size() + surf.size() << '\n';
            for (const auto& [t, n] : vol) o << "3 " << t << ' ' << msh_quoted(n) << '\n';
            for (const auto& [t, n] : surf) o << "2 " << t << ' ' << msh_quoted(n) << '\n';
            o << "$EndPhysicalNames\n";
        }
    }

    // $Entities. Every point and curve is in physical group 1 of its dimension: readers such as
    // meshio want a physical tag on every element block when any has one.
    auto count = [](const auto& v) { return std::size_t(std::count_if(v.begin(), v.end(), [](auto x) { return bool(x); })); };
    const std::size_t pv = count(vertex_in), pe = count(edge_in), pf = count(face_tris), pr = count(region_cells);
    o << "$Entities\n" << pv << ' ' << pe << ' ' << pf << ' ' << pr << '\n';
    for (std::size_t v = 0; v < nv; ++v) {
        if (!vertex_in[v]) continue;
        const Point& p = m.points[result.vertex_node[VertexId(std::uint32_t(v))]];
        o << v + 1 << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << " 1 1\n";
    }
    for (std::size_t e = 0; e < ne; ++e) {
        if (!edge_in[e]) continue;
        Box b = edge_box[e];
        const auto ends = brep.edge_ends[EdgeId(std::uint32_t(e))];
        for (VertexId v : ends)
            if (v.valid() && vertex_in[v.value]) grow(b, m.points[result.vertex_node[v]]);
        o << e + 1;
        put_box(o, b);
        o << " 1 1";
        if (ends[0].valid() && ends[1].valid() && vertex_in[ends[0].value] && vertex_in[ends[1].value])
            o << " 2 " << ends[0].value + 1 << ' ' << -(long long)(ends[1].value + 1) << '\n';
        else
            o << " 0\n";
    }
    for (std::size_t f = 0; f < nf; ++f) {
        if (!face_tris[f]) continue;
        const FaceId tf{std::uint32_t(f)};
        o << f + 1;
        put_box(o, face_box[f]);
        put_physical(o, result.face_tag[tf]);
        std::size_t n = 0;
        for (LoopId l : loops ? brep.face_loops[tf] : std::span<const LoopId>()) n += brep.loop_uses.row_size(l);
        o << ' ' << n;
        for (LoopId l : loops ? brep.face_loops[tf] : std::span<const LoopId>())
            for (const EdgeUse& u : brep.loop_uses[l]) o << ' ' << (u.reversed ? -1LL : 1LL) * (long long)(u.edge.value + 1);
        o << '\n';
    }
    for (std::size_t r = 0; r < nr; ++r) {
        if (!region_cells[r]) continue;
        const RegionId tr{std::uint32_t(r)};
        o << r + 1;
        put_box(o, region_box[r]);
        put_physical(o, region_phys[r]);
        std::vector<long long> uses;
        for (ShellId s : brep.region_shells[tr])
            for (const FaceUse& u : brep.shell_uses[s])
                if (face_tris[u.face.value]) uses.push_back((u.reversed ? -1LL : 1LL) * (long long)(u.face.value + 1));
        o << ' ' << uses.size();
        for (long long u : uses) o << ' ' << u;
        o << '\n';
    }
    o << "$EndEntities\n";

    // $Nodes: one block per entity holding nodes, by (dim, entity), tags ascending (a counting sort).
    const std::size_t base[5] = {0, nv, nv + ne, nv + ne + nf, nv + ne + nf + nr};
    std::vector<std::uint32_t> start(base[4] + 1, 0);
    std::size_t written = 0;
    for (std::size_t n = 0; n < np; ++n)
        if (node_dim[n] < 4) ++start[base[node_dim[n]] + node_entity[n] + 1], ++written;
    std::size_t blocks = 0;
    for (std::size_t k = 1; k < start.size(); ++k) blocks += start[k] != 0, start[k] += start[k - 1];
    std::vector<std::uint32_t> order(written);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t n = 0; n < np; ++n)
            if (node_dim[n] < 4) order[fill[base[node_dim[n]] + node_entity[n]]++] = std::uint32_t(n);
    }
    std::size_t min_tag = 0, max_tag = 0;
    for (std::size_t n = 0; n < np; ++n)
        if (node_dim[n] < 4) max_tag = n + 1, min_tag = min_tag ? min_tag : n + 1;
    o << "$Nodes\n" << blocks << ' ' << written << ' ' << min_tag << ' ' << max_tag << '\n';
    for (int d = 0; d < 4; ++d)
        for (std::size_t e = 0; e < base[d + 1] - base[d]; ++e) {
            const std::size_t k = base[d] + e;
            if (start[k + 1] == start[k]) continue;
            o << d << ' ' << e + 1 << " 0 " << start[k + 1] - start[k] << '\n';
            for (std::size_t i = start[k]; i < start[k + 1]; ++i) o << order[i] + 1 << '\n';
            for (std::size_t i = start[k]; i < start[k + 1]; ++i) {
                const Point& p = m.points.raw()[order[i]];
                o << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
            }
        }
    o << "$EndNodes\n";

    // $Elements: a point on each TV, the lines of each TE's chain, the triangles of each TF, the
    // cells of each TR by type (each group a counting sort of the output's order).
    std::size_t lines = 0, line_blocks = 0;
    for (std::size_t e = 0; e < ne; ++e) {
        const std::size_t n = result.edge_nodes.row_size(EdgeId(std::uint32_t(e)));
        if (edge_in[e] && n > 1) lines += n - 1, ++line_blocks;
    }
    std::vector<std::uint32_t> tri_start(nf + 1, 0), tri_order(nt);
    for (FacetId f : m.facet_ids()) ++tri_start[result.facet_face[f].value + 1];
    for (std::size_t f = 0; f < nf; ++f) tri_start[f + 1] += tri_start[f];
    {
        std::vector<std::uint32_t> fill(tri_start.begin(), tri_start.end() - 1);
        for (FacetId f : m.facet_ids()) tri_order[fill[result.facet_face[f].value]++] = f.value;
    }
    constexpr std::size_t kTypes = 4;
    std::vector<std::uint32_t> cell_start(nr * kTypes + 1, 0), cell_order(nc);
    auto cell_key = [&](CellId c) { return result.cell_region[c].value * kTypes + std::size_t(m.cell_type[c]); };
    for (CellId c : m.cell_ids()) ++cell_start[cell_key(c) + 1];
    std::size_t cell_blocks = 0;
    for (std::size_t k = 1; k < cell_start.size(); ++k) cell_blocks += cell_start[k] != 0, cell_start[k] += cell_start[k - 1];
    {
        std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
        for (CellId c : m.cell_ids()) cell_order[fill[cell_key(c)]++] = c.value;
    }
    const std::size_t num_elements = pv + lines + nt + nc;
    o << "$Elements\n" << pv + line_blocks + pf + cell_blocks << ' ' << num_elements << ' ' << (num_elements ? 1 : 0)
      << ' ' << num_elements << '\n';
    std::size_t id = 0;
    std::vector<std::uint64_t> cell_element(nc);  // the element tag of each cell, for $ElementData
    for (std::size_t v = 0; v < nv; ++v)
        if (vertex_in[v])
            o << "0 " << v + 1 << " 15 1\n" << ++id << ' ' << result.vertex_node[VertexId(std::uint32_t(v))].value + 1 << '\n';
    for (std::size_t e = 0; e < ne; ++e) {
        const auto chain = result.edge_nodes[EdgeId(std::uint32_t(e))];
        if (!edge_in[e] || chain.size() < 2) continue;
        o << "1 " << e + 1 << " 1 " << chain.size() - 1 << '\n';
        for (std::size_t i = 0; i + 1 < chain.size(); ++i)
            o << ++id << ' ' << chain[i].value + 1 << ' ' << chain[i + 1].value + 1 << '\n';
    }
    for (std::size_t f = 0; f < nf; ++f) {
        if (tri_start[f + 1] == tri_start[f]) continue;
        o << "2 " << f + 1 << " 2 " << tri_start[f + 1] - tri_start[f] << '\n';
        for (std::size_t i = tri_start[f]; i < tri_start[f + 1]; ++i) {
            o << ++id;
            for (MeshVertexId n : m.facet_nodes[FacetId(tri_order[i])]) o << ' ' << n.value + 1;
            o << '\n';
        }
    }
    for (std::size_t k = 0; k + 1 < cell_start.size(); ++k) {
        if (cell_start[k + 1] == cell_start[k]) continue;
        o << "3 " << k / kTypes + 1 << ' ' << gmsh_cell_type(CellType(k % kTypes)) << ' ' << cell_start[k + 1] - cell_start[k] << '\n';
        for (std::size_t i = cell_start[k]; i < cell_start[k + 1]; ++i) {
            cell_element[cell_order[i]] = ++id;
            o << id;
            for (MeshVertexId n : m.cell_nodes[CellId(cell_order[i])]) o << ' ' << n.value + 1;
            o << '\n';
        }
    }
    o << "$EndElements\n";
    write_msh_fields(o, m, cell_element, num_elements);
    o.save();
    return true;
}

}  // namespace meshbrep::io
