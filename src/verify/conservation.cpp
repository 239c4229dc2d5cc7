// Conservation checks of every extraction (conservation.hpp): balances of triangles, facets,
// cells and volumes between the input and the BRep, each counted from the input independently of
// the stage that produced the BRep. O(n) in the input and the BRep.
#include "meshbrep/conservation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "input/cell_faces.hpp"

namespace meshbrep {

namespace {

std::string s(std::uint64_t v) { return std::to_string(v); }

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return buf;
}

void problem(VerifyReport& r, const std::string& what) { r.problems.push_back("conservation: " + what); }

std::uint64_t triangles_on_faces(const Brep& b) {
    std::uint64_t n = 0;
    for (FaceId t : b.face_ids()) n += b.face_mesh_faces.row_size(t);
    return n;
}

// Triangles of the faces of one cell: a quad face counts two.
std::uint64_t face_triangles(CellType t) {
    std::uint64_t n = 0;
    for (const LocalFace& f : local_faces(t)) n += f.n == 3 ? 1 : 2;
    return n;
}

// Signed volume of a cell by the divergence theorem over its faces (quads split along the diagonal
// from their smallest node, as on the extracted surface), from its first node. The boundary
// extraction measures from the centroid: for a closed surface the origin does not matter, so the two
// differ by rounding only (see the tolerance in check_conservation).
double cell_volume(const VolumeMesh& m, std::uint32_t c, double& extent) {
    const auto ns = m.cell_nodes[CellId(c)];
    const Point& o = m.points[ns[0]];
    Point lo = o, hi = o;
    for (auto v : ns)
        for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], m.points[v][d]), hi[d] = std::max(hi[d], m.points[v][d]);
    extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    double six = 0;
    auto tet = [&](MeshVertexId a, MeshVertexId b, MeshVertexId d) {
        const Point &pa = m.points[a], &pb = m.points[b], &pd = m.points[d];
        const double u[3] = {pa[0] - o[0], pa[1] - o[1], pa[2] - o[2]};
        const double v[3] = {pb[0] - o[0], pb[1] - o[1], pb[2] - o[2]};
        const double w[3] = {pd[0] - o[0], pd[1] - o[1], pd[2] - o[2]};
        six += u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
    };
    if (m.cell_type[CellId(c)] == CellType::tet) {
        // the three faces through the first node add exact zeros (their first vector is 0): the
        // same sum from the opposite face alone, unless a coordinate is not finite
        tet(ns[1], ns[2], ns[3]);
        if (std::isfinite(six)) return six / 6.0;
        six = 0;
    }
    for (const LocalFace& f : local_faces(m.cell_type[CellId(c)])) {
        if (f.n == 3) {
            tet(ns[f.c[0]], ns[f.c[1]], ns[f.c[2]]);
            continue;
        }
        int k = 0;
        for (int i = 1; i < 4; ++i)
            if (ns[f.c[i]] < ns[f.c[k]]) k = i;
        tet(ns[f.c[k]], ns[f.c[(k + 1) % 4]], ns[f.c[(k + 2) % 4]]);
        tet(ns[f.c[k]], ns[f.c[(k + 2) % 4]], ns[f.c[(k + 3) % 4]]);
    }
    return six / 6.0;
}

void check_on_faces(const Brep& brep, Conservation& c, VerifyReport& report) {
    c.on_faces = triangles_on_faces(brep);
    if (c.on_faces != brep.mesh.num_triangles())
        problem(report, "the TFs hold " + s(c.on_faces) + " triangles, the mesh has " + s(brep.mesh.num_triangles()));
}

}  // namespace

PolygonSizes::PolygonSizes(const PolygonSoup& soup) : count_(soup.polygons.size()) {
    bool triangles = soup.polygons.items().size() == 3 * count_;
    for (std::uint32_t p = 0; p < count_ && triangles; ++p) triangles = soup.polygons.row_size(PolygonId(p)) == 3;
    if (triangles) return;
    corners_.resize(count_);
    for (std::uint32_t p = 0; p < count_; ++p) corners_[p] = static_cast<std::uint32_t>(soup.polygons.row_size(PolygonId(p)));
}

Conservation check_conservation(const PolygonSoup& soup, const SoupReport& r,
                                const IdVector<MeshFaceId, PolygonId>& triangle_polygon, const Brep& brep,
                                VerifyReport& report) {
    return check_conservation(PolygonSizes(soup), r, triangle_polygon, brep, report);
}

Conservation check_conservation(const PolygonSizes& polygons, const SoupReport& r,
                                const IdVector<MeshFaceId, PolygonId>& triangle_polygon, const Brep& brep,
                                VerifyReport& report) {
    Conservation c;
    c.input = Conservation::Input::soup;
    // n - 2 triangles per n-gon, counted here from the soup's own polygon sizes
    const std::size_t npoly = polygons.size();
    for (PolygonId p : IdRange<PolygonId>(npoly)) c.input_triangles += polygons.triangles(p);
    c.degenerate = r.degenerate_dropped;
    c.duplicate = r.duplicate_merged;
    check_on_faces(brep, c, report);
    if (c.input_triangles != c.on_faces + c.degenerate + c.duplicate)
        problem(report, s(c.input_triangles) + " input triangles but " + s(c.on_faces) + " on TFs + " + s(c.degenerate) +
                            " degenerate + " + s(c.duplicate) + " duplicate");
    // Per polygon: its MFs are no more than its triangles (in any order: in Morton order
    // (TriangleOrder) the MFs are not in polygon order).
    const std::size_t nf = triangle_polygon.size();
    if (nf != brep.mesh.num_triangles()) {
        problem(report, "polygon of " + s(nf) + " triangles known, the mesh has " + s(brep.mesh.num_triangles()));
        return c;
    }
    std::vector<std::uint32_t> count(npoly, 0);
    for (MeshFaceId f : triangle_polygon.ids()) {
        const PolygonId p = triangle_polygon[f];
        if (p.value >= npoly) {
            problem(report, "MF " + s(f.value) + " comes from polygon " + s(p.value) + ", out of range");
            return c;
        }
        ++count[p.value];
    }
    std::uint64_t over = 0;
    for (std::uint32_t p = 0; p < count.size(); ++p) {
        const std::uint64_t most = polygons.triangles(PolygonId(p));
        if (count[p] > most && ++over <= 10)
            problem(report, "polygon " + s(p) + " gave " + s(count[p]) + " MFs, more than its " + s(most) + " triangles");
    }
    if (over > 10) problem(report, s(over) + " polygons in all gave more MFs than their triangles");
    return c;
}

Conservation check_conservation(const SurfaceMesh& input, const Brep& brep, VerifyReport& report) {
    Conservation c;
    c.input = Conservation::Input::surface;
    c.input_triangles = input.num_triangles();
    check_on_faces(brep, c, report);
    if (c.input_triangles != c.on_faces)
        problem(report, s(c.input_triangles) + " input triangles but " + s(c.on_faces) + " on TFs");
    return c;
}

Conservation check_conservation(const VolumeMesh& mesh, const BoundaryReport& b,
                                const IdVector<CellId, RegionId>& cell_region, const Brep& brep, VerifyReport& report) {
    Conservation c;
    c.input = Conservation::Input::volume;
    const auto nc = static_cast<std::uint32_t>(mesh.num_cells());
    c.cells = nc;
    c.boundary = b.boundary_faces;
    c.interface = b.interface_faces;
    c.sheet = b.sheet_faces;
    c.interior = b.interior_faces;
    c.dropped_cells = b.dropped_cells.size();
    std::vector<char> dropped(nc, 0);
    for (auto d : b.dropped_cells)
        if (d < nc) dropped[d] = 1;
    for (std::uint32_t i = 0; i < nc; ++i) {
        const std::uint64_t n = face_triangles(mesh.cell_type[CellId(i)]);
        c.cell_face_triangles += n;
        if (dropped[i]) c.of_dropped_cells += n;
    }
    c.input_triangles = c.cell_face_triangles;
    check_on_faces(brep, c, report);
    if (c.cell_face_triangles != c.boundary + 2 * (c.interface + c.sheet + c.interior) + c.of_dropped_cells)
        problem(report, s(c.cell_face_triangles) + " cell-face triangles but " + s(c.boundary) + " on the boundary + 2 x " +
                            s(c.interface) + " on interfaces + 2 x " + s(c.sheet) + " on sheets + 2 x " + s(c.interior) +
                            " inside regions + " + s(c.of_dropped_cells) + " of dropped cells");
    if (c.on_faces != c.boundary + c.interface + c.sheet)
        problem(report, s(c.on_faces) + " triangles on TFs but " + s(c.boundary + c.interface + c.sheet) +
                            " boundary, interface and sheet triangles");

    c.facets = mesh.num_facets();
    c.facets_on_faces = b.matched_facets;
    c.facets_unmatched = b.unmatched_facets;
    c.facets_repeated = b.repeated_facets;
    if (c.facets != c.facets_on_faces + c.facets_unmatched + c.facets_repeated)
        problem(report, s(c.facets) + " tagged facets but " + s(c.facets_on_faces) + " on TFs + " + s(c.facets_unmatched) +
                            " matching no cell face + " + s(c.facets_repeated) + " repeated");

    // Every cell in exactly one TR (cell_region is a function: one entry per cell), of its own tag;
    // each TR's volume the sum of its kept cells'.
    const std::size_t ntr = brep.num_regions();
    if (cell_region.size() != nc) {
        problem(report, s(cell_region.size()) + " cells have a TR, of " + s(nc));
        return c;
    }
    std::vector<double> volume(ntr, 0.0), bound(ntr, 0.0);
    std::vector<std::uint64_t> count(ntr, 0);
    std::uint64_t bad_tag = 0, no_region = 0;
    double extents = 0;
    constexpr std::uint32_t ahead = 16;  // cells visited in order, their corners at random: prefetch
    for (std::uint32_t i = 0; i < nc; ++i) {
        if (i + ahead < nc)
            for (auto v : mesh.cell_nodes[CellId(i + ahead)]) __builtin_prefetch(&mesh.points[v]);
        const RegionId r = cell_region[CellId(i)];
        if (!r.valid() || r.value >= ntr) {
            if (no_region++ < 3) problem(report, "cell " + s(i) + " is in no TR");
            continue;
        }
        ++c.cells_in_regions;
        const Tag t = mesh.cell_tag.empty() ? kNoTag : mesh.cell_tag[CellId(i)];
        if (brep.region_tag[r] != t && bad_tag++ < 3)
            problem(report, "cell " + s(i) + " of tag " + std::to_string(t) + " is in TR " + s(r.value) + " of tag " +
                                std::to_string(brep.region_tag[r]));
        if (dropped[i]) continue;
        double ext = 0;
        const double v = std::abs(cell_volume(mesh, i, ext));
        volume[r.value] += v;
        bound[r.value] += ext * ext * ext;
        ++count[r.value];
        c.cells_volume += v;
        extents += ext * ext * ext;
    }
    if (no_region > 3) problem(report, s(no_region - 3) + " more cells in no TR");
    if (bad_tag > 3) problem(report, s(bad_tag - 3) + " more cells in a TR of another tag");
    // Tolerance. A cell's volume is a sum of at most 12 determinants of difference vectors, each
    // component of which is computed with relative error u = 2^-53 (one subtraction); a determinant
    // of vectors no longer than sqrt(3) ext then has an error below about 10 u (sqrt(3) ext)^3, so
    // one cell's two volumes (from its centroid there, its first node here; the origin does not
    // matter for a closed surface) differ by less than 2 * 12 * 52 u ext^3 < 1300 u ext^3. Summing n
    // non-negative terms adds at most n u times their sum, once for each of the two sums.
    constexpr double u = std::numeric_limits<double>::epsilon() / 2;
    auto tolerance = [&](double extents_cubed, std::uint64_t n, double sum) {
        return 1300 * u * extents_cubed + 2 * double(n) * u * sum + std::numeric_limits<double>::min();
    };
    for (std::uint32_t r = 0; r < ntr; ++r) {
        const double have = brep.region_volume[RegionId(r)];
        c.regions_volume += have;
        if (!(std::abs(have - volume[r]) <= tolerance(bound[r], count[r], volume[r])))
            problem(report, "TR " + s(r) + " has volume " + num(have) + " but its " + s(count[r]) + " cells " + num(volume[r]));
    }
    c.volume_tolerance = tolerance(extents, nc, c.cells_volume) + 2 * double(ntr) * u * c.cells_volume;
    if (!(std::abs(c.regions_volume - c.cells_volume) <= c.volume_tolerance))
        problem(report, "the TRs' volumes add up to " + num(c.regions_volume) + ", the cells' to " + num(c.cells_volume));
    return c;
}

std::vector<std::string> conservation_lines(const Conservation& c) {
    std::vector<std::string> out;
    switch (c.input) {
        case Conservation::Input::none: break;
        case Conservation::Input::soup:
            out.push_back("balance: " + s(c.input_triangles) + " input triangles (n - 2 per n-gon) = " + s(c.on_faces) +
                          " on TFs + " + s(c.degenerate) + " dropped as degenerate (repeated corner or zero area) + " +
                          s(c.duplicate) + " dropped as duplicates (same three vertices as an earlier one)");
            break;
        case Conservation::Input::surface:
            out.push_back("balance: " + s(c.input_triangles) + " input triangles = " + s(c.on_faces) + " on TFs");
            break;
        case Conservation::Input::volume:
            out.push_back("balance: " + s(c.cell_face_triangles) + " cell-face triangles (a quad counts two) = " +
                          s(c.boundary) + " on the boundary + 2 x " + s(c.interface) + " on interfaces + 2 x " +
                          s(c.sheet) + " on sheets + 2 x " + s(c.interior) + " inside regions + " +
                          s(c.of_dropped_cells) + " of dropped duplicate cells; " + s(c.on_faces) + " on TFs");
            if (c.facets)
                out.push_back("balance: " + s(c.facets) + " tagged facets = " + s(c.facets_on_faces) + " on TFs + " +
                              s(c.facets_unmatched) + " dropped (match no cell face) + " + s(c.facets_repeated) +
                              " dropped (repeat another facet)");
            out.push_back("balance: " + s(c.cells) + " cells, " + s(c.cells_in_regions) + " in one TR each (" +
                          s(c.dropped_cells) + " dropped duplicates in the TR of their copy); TR volumes " +
                          num(c.regions_volume) + " = cells " + num(c.cells_volume) + " (within " +
                          num(c.volume_tolerance) + ")");
            break;
    }
    return out;
}

}  // namespace meshbrep
