// keep_region_volumes: a coarsely remeshed cylinder gets its volume back, its flat caps stay flat
// and its side moves outward; flat faces never move. Volumes are measured here: the input's from
// its tets, the remeshed surface's by the divergence theorem.
#include <catch2/catch.hpp>

#include <cmath>

#include "meshbrep/extract.hpp"
#include "meshbrep/mesh_edges.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/resurface.hpp"
#include "meshbrep/surface_remesh.hpp"
#include "meshbrep/surface_sizing.hpp"
#include "test_support.hpp"
#include "util/vec3.hpp"

using namespace meshbrep;

namespace {

double tets_volume(const VolumeMesh& m) {
    double v = 0;
    for (CellId c : m.cell_ids()) {
        const auto n = m.cell_nodes[c];
        v += det(sub(m.points[n[1]], m.points[n[0]]), sub(m.points[n[2]], m.points[n[0]]), sub(m.points[n[3]], m.points[n[0]])) / 6;
    }
    return v;
}

// The volume inside a closed surface oriented outward of region 0 (or inward: the absolute value).
double enclosed(const SurfaceMesh& m) {
    double v = 0;
    for (MeshFaceId t : m.triangle_ids()) {
        const auto& c = m.triangles[t];
        const double d = det(m.points[c[0]], m.points[c[1]], m.points[c[2]]) / 6;
        v += m.triangle_regions[t].back.valid() ? d : -d;
    }
    return std::abs(v);
}

}  // namespace

TEST_CASE("keep_region_volumes on a coarsely remeshed cylinder", "[keep_volumes]") {
    MeshInput in = read_mesh(test::data_path("cad-truth/cylinder/volume.msh"));
    const VolumeMesh& vm = std::get<VolumeMesh>(in.mesh);
    const double v0 = std::abs(tets_volume(vm));
    const Brep b = extract_volume(vm).brep;
    const double h = 2 * median_edge_length(b);
    const SurfaceSizes sizes = uniform_sizes(b, h);
    RemeshedSurface plain = remesh_surface(b, SurfaceRemeshOptions{.size = h, .sizes = {}});
    RemeshedSurface kept = plain;
    const VolumeKeeping k = keep_region_volumes(kept, b, sizes);
    const double lost = enclosed(plain.mesh) / v0 - 1, now = enclosed(kept.mesh) / v0 - 1;
    INFO("chords: " << lost << ", kept: " << now);
    CHECK(lost < -1e-3);               // the chords of the side cut inside
    CHECK(std::abs(now) < 1e-6);       // given back
    CHECK(k.old_volume.size() == 1);
    // Flat TFs (the caps: their triangles' normals all parallel) do not move; the side does.
    for (MeshVertexId v : kept.mesh.vertex_ids()) {
        const Point& a = plain.mesh.points[v];
        const Point& c = kept.mesh.points[v];
        const bool on_cap = std::abs(a[2] - 1) < 1e-9 || std::abs(a[2]) < 1e-9;  // radius 0.4, z from 0 to 1
        if (on_cap && std::abs(a[0] * a[0] + a[1] * a[1]) < 0.99 * 0.99 * 0.16) CHECK(c == a);
    }
    bool side_moved = false;
    for (double d : k.face_offset) side_moved |= d != 0;
    CHECK(side_moved);
}

TEST_CASE("keep_region_volumes leaves flat faces alone", "[keep_volumes]") {
    MeshInput in = read_mesh(test::data_path("cad-truth/two_cubes/volume.msh"));
    const Brep b = extract_volume(std::get<VolumeMesh>(in.mesh)).brep;
    const double h = 2 * median_edge_length(b);
    RemeshedSurface s = remesh_surface(b, SurfaceRemeshOptions{.size = h, .sizes = {}});
    const auto before = s.mesh.points;
    const VolumeKeeping k = keep_region_volumes(s, b, uniform_sizes(b, h));
    CHECK(s.mesh.points == before);
    for (double d : k.face_offset) CHECK(d == 0);
    REQUIRE(k.kept_volume.size() == 2);
    for (std::size_t r = 0; r < 2; ++r) CHECK(k.kept_volume[r] == Approx(k.old_volume[r]).epsilon(1e-12));
}
