// keep_region_volumes (surface_remesh.hpp): the remeshed surface's regions get their old volumes
// back by one offset per curved TF along its inside points' normals.
//
// With s_rF = +1 when region r is the back of TF F (its normal points out of r), -1 when it is the
// front, the volume of r changes by about sum_F s_rF a_F d_F for offsets d_F (a_F: the area the
// inside points of F carry, a third of each triangle's area per inside corner). Minimizing
// sum_F a_F d_F^2 / w_F under those R constraints gives d_F = w_F sum_r s_rF l_r with
// M l = -dV, M_rr' = sum_F a_F w_F s_rF s_r'F: a small dense system (one row per region).
#include <algorithm>
#include <cmath>
#include <vector>

#include "meshbrep/surface_remesh.hpp"
#include "meshbrep/plc.hpp"
#include "util/vec3.hpp"

namespace meshbrep {
namespace {

// Solves A x = b (n x n, row-major) by Gaussian elimination with partial pivoting; a pivot under
// the tolerance leaves that unknown 0 (a region no curved TF bounds cannot be corrected).
std::vector<double> solve(std::vector<double> A, std::vector<double> b, std::size_t n) {
    double scale = 0;
    for (double v : A) scale = std::max(scale, std::abs(v));
    const double tol = 1e-12 * scale;
    std::vector<std::size_t> pivot_col(n, SIZE_MAX);
    std::vector<bool> used(n, false);
    for (std::size_t c = 0; c < n; ++c) {
        std::size_t best = SIZE_MAX;
        for (std::size_t r = 0; r < n; ++r)
            if (!used[r] && (best == SIZE_MAX || std::abs(A[r * n + c]) > std::abs(A[best * n + c]))) best = r;
        if (best == SIZE_MAX || !(std::abs(A[best * n + c]) > tol)) continue;
        used[best] = true;
        pivot_col[c] = best;
        for (std::size_t r = 0; r < n; ++r) {
            if (r == best) continue;
            const double f = A[r * n + c] / A[best * n + c];
            if (f == 0) continue;
            for (std::size_t k = 0; k < n; ++k) A[r * n + k] -= f * A[best * n + k];
            b[r] -= f * b[best];
        }
    }
    std::vector<double> x(n, 0.0);
    for (std::size_t c = 0; c < n; ++c)
        if (pivot_col[c] != SIZE_MAX) x[c] = b[pivot_col[c]] / A[pivot_col[c] * n + c];
    return x;
}

// Per TR the volume the triangles enclose (their normals point from back to front).
std::vector<double> volumes(const SurfaceMesh& m, std::size_t nr) {
    std::vector<double> v(nr, 0.0);
    const Point o = m.points.empty() ? Point{0, 0, 0} : m.points.raw()[0];
    for (MeshFaceId t : m.triangle_ids()) {
        const auto& c = m.triangles[t];
        const double d = det(sub(m.points[c[0]], o), sub(m.points[c[1]], o), sub(m.points[c[2]], o)) / 6;
        const RegionPair rp = m.triangle_regions[t];
        if (rp.back.valid() && rp.back.value < nr) v[rp.back.value] += d;
        if (rp.front.valid() && rp.front.value < nr) v[rp.front.value] -= d;
    }
    return v;
}

}  // namespace

VolumeKeeping keep_region_volumes(RemeshedSurface& surface, const Brep& old, const SurfaceSizes& sizes) {
    SurfaceMesh& m = surface.mesh;
    const std::size_t nr = old.num_regions(), nf = old.num_faces(), nv = m.num_vertices();
    VolumeKeeping out;
    out.face_offset.assign(nf, 0.0);
    if (nr == 0 || !m.has_triangle_regions()) return out;
    const auto was = region_volumes_from_surface(old);
    out.old_volume.assign(was.raw().begin(), was.raw().end());
    out.remeshed_volume = volumes(m, nr);

    // Inside points: on no TE and no TV; each belongs to the TF of its triangles.
    std::vector<char> fixed(nv, 0);
    for (MeshVertexId v : surface.vertex_mesh_vertex.raw())
        if (v.valid()) fixed[v.value] = 1;
    for (MeshVertexId v : surface.edge_chain.items()) fixed[v.value] = 1;
    std::vector<std::uint32_t> vertex_face(nv, UINT32_MAX);
    // Each TF's front and back (from its first triangle) and whether a triangle is the other way.
    std::vector<RegionPair> face_sides(nf);
    std::vector<char> seen(nf, 0);
    for (MeshFaceId t : m.triangle_ids()) {
        const std::uint32_t f = surface.triangle_face[t].value;
        if (!seen[f]) seen[f] = 1, face_sides[f] = m.triangle_regions[t];
        for (MeshVertexId v : m.triangles[t]) vertex_face[v.value] = f;
    }
    auto sign = [&](std::uint32_t f, std::size_t r) {
        const RegionPair& s = face_sides[f];
        return (s.back.valid() && s.back.value == r ? 1.0 : 0.0) - (s.front.valid() && s.front.value == r ? 1.0 : 0.0);
    };

    for (int step = 0; step < 3; ++step) {
        // Normals at the inside points (area weighted, toward the TF's front), their areas, and
        // each TF's flatness.
        std::vector<Point> normal(nv, Point{0, 0, 0});
        std::vector<double> area(nf, 0.0), inside_area(nf, 0.0);
        std::vector<Point> face_normal(nf, Point{0, 0, 0});
        for (MeshFaceId t : m.triangle_ids()) {
            const auto& c = m.triangles[t];
            const std::uint32_t f = surface.triangle_face[t].value;
            Point n = cross(sub(m.points[c[1]], m.points[c[0]]), sub(m.points[c[2]], m.points[c[0]]));
            if (!(m.triangle_regions[t] == face_sides[f])) n = mul(n, -1);
            const double a = norm(n) / 2;
            area[f] += a;
            face_normal[f] = add(face_normal[f], mul(n, 0.5));
            for (MeshVertexId v : c)
                if (!fixed[v.value]) normal[v.value] = add(normal[v.value], n), inside_area[f] += a / 3;
        }
        std::vector<double> weight(nf, 0.0);
        for (std::size_t f = 0; f < nf; ++f)
            if (area[f] > 0) weight[f] = std::max(0.0, 1 - norm(face_normal[f]) / area[f]);
        const std::vector<double> now = volumes(m, nr);
        std::vector<double> M(nr * nr, 0.0), rhs(nr);
        for (std::size_t r = 0; r < nr; ++r) rhs[r] = out.old_volume[r] - now[r];
        for (std::uint32_t f = 0; f < nf; ++f) {
            const double aw = inside_area[f] * weight[f];
            if (!(aw > 0)) continue;
            const RegionPair& s = face_sides[f];
            for (RegionId r : {s.back, s.front})
                for (RegionId q : {s.back, s.front})
                    if (r.valid() && q.valid() && r.value < nr && q.value < nr)
                        M[r.value * nr + q.value] += aw * sign(f, r.value) * sign(f, q.value);
        }
        const std::vector<double> l = solve(M, rhs, nr);
        std::vector<double> offset(nf, 0.0);
        bool moved = false;
        for (std::uint32_t f = 0; f < nf; ++f) {
            if (!(weight[f] > 0)) continue;
            double d = 0;
            for (std::size_t r = 0; r < nr; ++r) d += sign(f, r) * l[r];
            const double cap = 0.1 * (f < sizes.face_size.size() ? sizes.face_size.raw()[f] : 0.0);
            offset[f] = std::clamp(weight[f] * d, -cap, cap);
            moved |= offset[f] != 0;
        }
        if (!moved) break;
        for (std::size_t v = 0; v < nv; ++v) {
            if (fixed[v] || vertex_face[v] == UINT32_MAX) continue;
            const double len = norm(normal[v]);
            if (len > 0) m.points.raw()[v] = add(m.points.raw()[v], mul(normal[v], offset[vertex_face[v]] / len));
        }
        for (std::uint32_t f = 0; f < nf; ++f) out.face_offset[f] += offset[f];
    }
    out.kept_volume = volumes(m, nr);
    return out;
}

}  // namespace meshbrep
