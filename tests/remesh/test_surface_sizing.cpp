// surface_sizes and remesh_surface with sizes: per-region sizes measured on the new triangles, the
// Hausdorff bound on a cylinder of known radius, the gradation bound between TFs and along a TE,
// the regular tet's volume, and the option checks. Every expected value comes from the geometry:
//
//        two unit cubes, tags L and R, sharing the face x = 1
//        +-------+-------+
//        |   L   |   R   |     L asked for h, R for 16 h with G = 2: R's four sides touch L's
//        |       |       |     TFs across a TE (G h), R's far face x = 2 only R's sides (G^2 h)
//        +-------+-------+
//        x = 0   x = 1   x = 2
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/plc.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/surface_remesh.hpp"
#include "meshbrep/surface_sizing.hpp"
#include "point_distance.hpp"
#include "test_support.hpp"
#include "util/vec3.hpp"

using namespace meshbrep;

namespace {

Brep from_file(const std::string& rel) {
    MeshInput in = read_mesh(test::data_path(rel));
    ExtractResult r = in.is_volume() ? extract_volume(std::get<VolumeMesh>(in.mesh)) : extract_soup(std::get<PolygonSoup>(in.mesh));
    return std::move(r.brep);
}

// The lengths of the distinct edges of the new triangles of each old TF.
std::map<std::uint32_t, std::vector<double>> edge_lengths_per_face(const RemeshedSurface& r) {
    std::map<std::uint32_t, std::set<std::pair<std::uint32_t, std::uint32_t>>> edges;
    for (MeshFaceId t : r.mesh.triangle_ids()) {
        const auto& v = r.mesh.triangles[t];
        for (int k = 0; k < 3; ++k)
            edges[r.triangle_face[t].value].insert(std::minmax(v[k].value, v[(k + 1) % 3].value));
    }
    std::map<std::uint32_t, std::vector<double>> out;
    for (const auto& [f, set] : edges)
        for (const auto& [a, b] : set) out[f].push_back(norm(sub(r.mesh.points[MeshVertexId(a)], r.mesh.points[MeshVertexId(b)])));
    return out;
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

// The TF whose MVs all have coordinate AXIS equal to VALUE (a cube's face), else invalid.
FaceId plane_face(const Brep& b, int axis, double value) {
    for (FaceId f : b.face_ids()) {
        bool all = true;
        for (MeshFaceId t : b.face_mesh_faces[f])
            for (MeshVertexId v : b.mesh.triangles[t]) all = all && std::abs(b.mesh.points[v][axis] - value) < 1e-9;
        if (all) return f;
    }
    return FaceId();
}

// The tag of the one region an outer TF bounds.
Tag region_of_face(const Brep& b, FaceId f) {
    const RegionPair& rp = b.face_regions[f];
    return b.region_tag[rp.front.valid() ? rp.front : rp.back];
}

using test::point_triangle;

// The largest distance from the new triangles of TF F (centroids and edge midpoints) to its old ones.
double distance_to_old(const Brep& b, const RemeshedSurface& r, FaceId f) {
    double worst = 0;
    for (MeshFaceId t : r.mesh.triangle_ids()) {
        if (r.triangle_face[t] != f) continue;
        const auto& v = r.mesh.triangles[t];
        const Point& p0 = r.mesh.points[v[0]];
        const Point& p1 = r.mesh.points[v[1]];
        const Point& p2 = r.mesh.points[v[2]];
        const std::vector<Point> probes = {
            {(p0[0] + p1[0] + p2[0]) / 3, (p0[1] + p1[1] + p2[1]) / 3, (p0[2] + p1[2] + p2[2]) / 3},
            {(p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2, (p0[2] + p1[2]) / 2},
            {(p1[0] + p2[0]) / 2, (p1[1] + p2[1]) / 2, (p1[2] + p2[2]) / 2},
            {(p2[0] + p0[0]) / 2, (p2[1] + p0[1]) / 2, (p2[2] + p0[2]) / 2}};
        for (const Point& p : probes) {
            double best = 1e300;
            for (MeshFaceId o : b.face_mesh_faces[f]) {
                const auto& w = b.mesh.triangles[o];
                best = std::min(best, point_triangle(p, b.mesh.points[w[0]], b.mesh.points[w[1]], b.mesh.points[w[2]]));
            }
            worst = std::max(worst, best);
        }
    }
    return worst;
}

RemeshedSurface remesh_with(const Brep& b, const SurfaceSizes& sizes) {
    SurfaceRemeshOptions o;
    o.size = sizes.face_size.empty() ? 0 : sizes.face_size[FaceId(0)];
    o.sizes = sizes;
    return remesh_surface(b, o);
}

}  // namespace

TEST_CASE("the regular tet's volume is h^3 / (6 sqrt 2)", "[surface_sizing]") {
    // Corners of the regular tet with edge 1; its volume by the determinant.
    const Point a{0, 0, 0}, b{1, 0, 0}, c{0.5, std::sqrt(3.0) / 2, 0}, d{0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3)};
    for (const auto& [p, q] : {std::pair{a, b}, {a, c}, {a, d}, {b, c}, {b, d}, {c, d}}) CHECK(norm(sub(p, q)) == Approx(1));
    const double v = std::abs(dot(sub(b, a), cross(sub(c, a), sub(d, a)))) / 6;
    CHECK(regular_tet_volume(1) == Approx(v));
    CHECK(regular_tet_volume(0.1) == Approx(v * 1e-3));
}

TEST_CASE("per-region sizes give each TF its regions' smaller size", "[surface_sizing]") {
    const Brep b = from_file("cad-truth/two_cubes/volume.msh");
    REQUIRE(b.num_regions() == 2);
    const Tag left = region_of_face(b, plane_face(b, 0, 0.0)), right = region_of_face(b, plane_face(b, 0, 2.0));
    REQUIRE(left != right);
    // Within G = 2 of each other, so the gradation changes nothing: each TF gets its regions' size.
    const std::map<Tag, double> asked = {{left, 0.08}, {right, 0.16}};
    SurfaceSizingOptions o;
    o.size = 0.5;
    o.region_size = {{left, asked.at(left)}, {right, asked.at(right)}};
    REQUIRE(surface_sizing_problem(b, o).empty());
    const SurfaceSizes s = surface_sizes(b, o);
    CHECK(s.faces_by_gradation == 0);
    const RemeshedSurface r = remesh_with(b, s);
    const auto lengths = edge_lengths_per_face(r);
    std::map<Tag, double> finest;  // the median of the finest TF of each side, to compare the two
    for (FaceId f : b.face_ids()) {
        double want = 1e300;
        for (RegionId g : {b.face_regions[f].front, b.face_regions[f].back})
            if (g.valid()) want = std::min(want, asked.at(b.region_tag[g]));
        const double m = median(lengths.at(f.value));
        INFO("TF " << f.value << ": median edge " << m << ", asked " << want);
        CHECK(m == Approx(want).epsilon(0.3));
    }
    // The left cube's outer TFs are measurably finer than the right's.
    const double ml = median(lengths.at(plane_face(b, 0, 0.0).value)), mr = median(lengths.at(plane_face(b, 0, 2.0).value));
    CHECK(mr / ml == Approx(2).epsilon(0.3));
}

TEST_CASE("gradation: TFs across a TE within G, grown from the finest", "[surface_sizing]") {
    const Brep b = from_file("cad-truth/two_cubes/volume.msh");
    const FaceId near = plane_face(b, 0, 0.0), far = plane_face(b, 0, 2.0), middle = plane_face(b, 0, 1.0);
    REQUIRE(far.valid());
    REQUIRE(middle.valid());
    const Tag left = region_of_face(b, near), right = region_of_face(b, far);
    const double h = 0.05, G = 2;
    SurfaceSizingOptions o;
    o.size = 1;
    o.region_size = {{left, h}, {right, 16 * h}};
    o.gradation = G;
    const SurfaceSizes s = surface_sizes(b, o);
    // Every TE: its TFs' sizes within G of each other; the TE takes the smallest.
    for (EdgeId e : b.edge_ids()) {
        std::vector<double> around;
        for (FaceId f : b.face_ids())
            for (LoopId l : b.face_loops[f])
                for (const EdgeUse& u : b.loop_uses[l])
                    if (u.edge == e) around.push_back(s.face_size[f]);
        REQUIRE(!around.empty());
        const auto [lo, hi] = std::minmax_element(around.begin(), around.end());
        CHECK(*hi <= G * *lo * (1 + 1e-12));
        CHECK(s.edge_size[e] == *lo);
    }
    // The right cube: its far face two TEs away from the left's TFs (G^2 h), its sides one (G h).
    CHECK(s.face_size[middle] == Approx(h));
    CHECK(s.face_size[far] == Approx(G * G * h));
    for (FaceId f : b.face_ids()) {
        const RegionPair& rp = b.face_regions[f];
        const bool right_only = f != middle && f != far && (rp.front.valid() ? b.region_tag[rp.front] : b.region_tag[rp.back]) == right;
        if (right_only) CHECK(s.face_size[f] == Approx(G * h));
    }
    // And the new triangles follow: the far face's median edge G^2 h, within 30%.
    const auto lengths = edge_lengths_per_face(remesh_with(b, s));
    CHECK(median(lengths.at(far.value)) == Approx(G * G * h).epsilon(0.3));
    CHECK(median(lengths.at(near.value)) == Approx(h).epsilon(0.3));
}

TEST_CASE("a TE grows from a finer TV by about G per piece", "[surface_sizing]") {
    // h(s) = h0 + s ln G: the piece of unit share of the integral of ds / h from the TV is
    // h0 (G - 1) / ln G long, and each next one G times the one before, up to the TE's size H.
    const Brep b = from_file("cad-truth/two_cubes/volume.msh");
    const double H = 0.1, h0 = 0.004, G = 2;
    SurfaceSizes s = uniform_sizes(b, H);
    s.gradation = G;
    const VertexId tv(0);
    s.vertex_size[tv] = h0;
    const RemeshedSurface r = remesh_with(b, s);
    int checked = 0;
    for (EdgeId e : b.edge_ids()) {
        const auto ends = b.edge_ends[e];
        if (ends[0] != tv && ends[1] != tv) continue;
        auto chain = r.edge_chain[e];
        std::vector<double> piece;
        for (std::size_t i = 0; i + 1 < chain.size(); ++i)
            piece.push_back(norm(sub(r.mesh.points[chain[i + 1]], r.mesh.points[chain[i]])));
        if (ends[0] != tv) std::reverse(piece.begin(), piece.end());  // from the TV on
        INFO("TE " << e.value << ": first pieces " << piece[0] << ", " << piece[1] << ", " << piece[2]);
        CHECK(piece[0] == Approx(h0 * (G - 1) / std::log(G)).epsilon(0.3));
        for (std::size_t i = 0; i + 1 < piece.size(); ++i) CHECK(piece[i + 1] <= G * 1.15 * piece[i]);
        for (double p : piece) CHECK(p <= H * 1.15);
        ++checked;
    }
    CHECK(checked >= 3);  // a cube corner has three TEs
}

TEST_CASE("--hausdorff: a cylinder's edges at most sqrt(8 D R), its surface within D", "[surface_sizing]") {
    // A cylinder of radius R = 1 (64 sides, flat caps): the lateral TF and its two circles bend
    // with 1 / R, the caps not at all. A chord h of the circle is h^2 / (8 R) from it.
    const double R = 1, D = 0.002, bound = std::sqrt(8 * D * R);
    const Brep b = extract_surface(test::cylinder(64, 16, R, 2)).brep;
    FaceId lateral;
    for (FaceId f : b.face_ids())
        if (!b.face_loops[f].empty() && b.face_loops[f].size() == 2) lateral = f;
    REQUIRE(lateral.valid());
    SurfaceSizingOptions o;
    o.size = 0.3;  // alone, chords 0.3 long: 0.011 from the circle, far above D
    o.hausdorff = D;
    const SurfaceSizes s = surface_sizes(b, o);
    INFO("curvature found " << s.face_curvature[lateral] << ", 1 / R = " << 1 / R);
    CHECK(s.face_curvature[lateral] >= (1 / R) * (1 - 1e-9));
    CHECK(s.face_curvature[lateral] <= 1.1 / R);
    const RemeshedSurface r = remesh_with(b, s);
    const auto lengths = edge_lengths_per_face(r);
    const double longest = *std::max_element(lengths.at(lateral.value).begin(), lengths.at(lateral.value).end());
    INFO("longest lateral edge " << longest << ", sqrt(8 D R) = " << bound);
    CHECK(longest <= bound);
    for (EdgeId e : b.edge_ids()) {
        auto chain = r.edge_chain[e];
        for (std::size_t i = 0; i + 1 < chain.size(); ++i)
            CHECK(norm(sub(r.mesh.points[chain[i + 1]], r.mesh.points[chain[i]])) <= bound);
    }
    CHECK(distance_to_old(b, r, lateral) <= D);

    // Without the bound the same base size leaves the surface further than D away.
    o.hausdorff = 0;
    const RemeshedSurface coarse = remesh_with(b, surface_sizes(b, o));
    CHECK(distance_to_old(b, coarse, lateral) > D);
}

TEST_CASE("sizing options out of range are named problems", "[surface_sizing]") {
    const Brep b = from_file("cad-truth/two_cubes/volume.msh");
    SurfaceSizingOptions o;
    o.size = 0.2;
    CHECK(surface_sizing_problem(b, o).empty());
    auto problem = [&](auto change) {
        SurfaceSizingOptions x = o;
        change(x);
        return surface_sizing_problem(b, x);
    };
    CHECK_THAT(problem([](auto& x) { x.region_size = {{Tag(5), 0.1}}; }),
               Catch::Contains("--region-size: no region has tag 5"));
    CHECK_THAT(problem([&](auto& x) { x.region_size = {{b.region_tag[RegionId(0)], 0.0}}; }), Catch::Contains("--region-size"));
    CHECK_THAT(problem([](auto& x) { x.hausdorff = -1; }), Catch::Contains("--hausdorff"));
    CHECK_THAT(problem([](auto& x) { x.hausdorff = std::nan(""); }), Catch::Contains("--hausdorff"));
    CHECK_THAT(problem([](auto& x) { x.gradation = 1; }), Catch::Contains("--gradation"));
    CHECK_THAT(problem([](auto& x) { x.size = 0; }), Catch::Contains("--size"));
    SurfaceSizingOptions bad = o;
    bad.gradation = 0.5;
    CHECK_THROWS_AS(surface_sizes(b, bad), InvalidInput);
    // Each region's size is its tag's, else the base size.
    o.region_size = {{b.region_tag[RegionId(1)], 0.05}};
    const auto rs = region_sizes(b, o);
    CHECK(rs[RegionId(0)] == 0.2);
    CHECK(rs[RegionId(1)] == 0.05);
}
