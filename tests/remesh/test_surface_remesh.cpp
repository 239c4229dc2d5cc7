// remesh_surface: every TF remeshed to about H inside its loops, the BRep kept (TVs fixed, TEs shared,
// TF partition, areas, volumes, distance to the old surface, counts after re-extraction).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/mesh_edges.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/surface_remesh.hpp"
#include "point_distance.hpp"
#include "test_support.hpp"

using namespace meshbrep;

namespace {

Point sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point cross(const Point& a, const Point& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Point& a) { return std::sqrt(dot(a, a)); }

double tri_area(const SurfaceMesh& m, MeshFaceId t) {
    const auto& v = m.triangles[t];
    return 0.5 * norm(cross(sub(m.points[v[1]], m.points[v[0]]), sub(m.points[v[2]], m.points[v[0]])));
}
double tri_volume(const SurfaceMesh& m, MeshFaceId t) {  // signed, times 6
    const auto& v = m.triangles[t];
    return dot(m.points[v[0]], cross(m.points[v[1]], m.points[v[2]]));
}

using test::point_triangle;

double point_segment(const Point& p, const Point& a, const Point& b) {
    Point ab = sub(b, a);
    double l2 = dot(ab, ab), t = l2 > 0 ? std::clamp(dot(sub(p, a), ab) / l2, 0.0, 1.0) : 0.0;
    return norm(sub(p, {a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]}));
}

double median_edge(const SurfaceMesh& m, const MeshEdges& edges) {
    std::vector<double> len;
    for (const auto& e : edges.ends) len.push_back(norm(sub(m.points[e[1]], m.points[e[0]])));
    std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
    return len[len.size() / 2];
}

bool is_flat(const Brep& b, FaceId f) {
    Point n0{};
    bool first = true;
    for (MeshFaceId t : b.face_mesh_faces[f]) {
        const auto& v = b.mesh.triangles[t];
        Point n = cross(sub(b.mesh.points[v[1]], b.mesh.points[v[0]]), sub(b.mesh.points[v[2]], b.mesh.points[v[0]]));
        double l = norm(n);
        if (l == 0) continue;
        for (auto& x : n) x /= l;
        if (first) n0 = n, first = false;
        else if (dot(n, n0) < 1 - 1e-6) return false;
    }
    return true;
}

struct Stats {
    double max_area_flat = 0, max_area_curved = 0, max_volume = 0, max_dist_over_h = 0, median_over_h = 0;
    Summary before, after;
};

// Checks (a)-(f) of one remeshing of BREP at H; returns the measures.
Stats check_remesh(const std::string& name, const Brep& brep, double H) {
    SurfaceRemeshOptions opt;
    opt.size = H;
    RemeshedSurface r = remesh_surface(brep, opt);
    const SurfaceMesh& m = r.mesh;
    Stats st;
    INFO(name << " at H = " << H);
    for (const auto& n : r.notes) WARN(name << ": " << n);
    REQUIRE(r.triangle_face.size() == m.num_triangles());
    REQUIRE(r.edge_chain.size() == brep.num_edges());
    REQUIRE(r.vertex_mesh_vertex.size() == brep.num_vertices());

    // (a) TVs exactly where they were; chains end at their TVs.
    for (VertexId v : brep.vertex_ids())
        CHECK(m.points[r.vertex_mesh_vertex[v]] == brep.mesh.points[brep.vertex_mesh_vertex[v]]);
    for (EdgeId e : brep.edge_ids()) {
        auto c = r.edge_chain[e];
        REQUIRE(c.size() >= 2);
        CHECK(c.front() == r.vertex_mesh_vertex[brep.edge_ends[e][0]]);
        CHECK(c.back() == r.vertex_mesh_vertex[brep.edge_ends[e][1]]);
    }

    // (b) every MF has a TF; the MEs between different TFs (and borders, non-manifold MEs) are the chains' MEs.
    MeshEdges me = build_mesh_edges(m);
    std::set<std::pair<std::uint32_t, std::uint32_t>> chain_edges;
    for (EdgeId e : brep.edge_ids()) {
        auto c = r.edge_chain[e];
        for (std::size_t i = 0; i + 1 < c.size(); ++i) chain_edges.insert(std::minmax(c[i].value, c[i + 1].value));
    }
    std::size_t found = 0, bad = 0;
    for (MeshEdgeId e : me.ends.ids()) {
        std::set<std::uint32_t> tfs;
        for (MeshFaceId t : me.faces[e]) {
            REQUIRE(r.triangle_face[t].valid());
            tfs.insert(r.triangle_face[t].value);
        }
        bool in_chain = chain_edges.count(std::minmax(me.ends[e][0].value, me.ends[e][1].value)) > 0;
        found += in_chain;
        if ((tfs.size() > 1 || me.face_count(e) != 2) && !in_chain) ++bad;
    }
    CHECK(bad == 0);
    CHECK(found == chain_edges.size());

    // (d) first: every new vertex and triangle centroid within 0.2 H of its old TF (one-sided
    // Hausdorff, sampled at the vertices and centroids; brute force).
    for (MeshFaceId t : m.triangle_ids()) {
        const auto& v = m.triangles[t];
        FaceId f = r.triangle_face[t];
        std::array<Point, 4> probes = {m.points[v[0]], m.points[v[1]], m.points[v[2]], {}};
        for (int d = 0; d < 3; ++d) probes[3][d] = (probes[0][d] + probes[1][d] + probes[2][d]) / 3;
        for (const Point& p : probes) {
            double best = 1e300;
            for (MeshFaceId o : brep.face_mesh_faces[f]) {
                const auto& w = brep.mesh.triangles[o];
                best = std::min(best, point_triangle(p, brep.mesh.points[w[0]], brep.mesh.points[w[1]], brep.mesh.points[w[2]]));
                if (best == 0) break;
            }
            st.max_dist_over_h = std::max(st.max_dist_over_h, best / H);
        }
    }
    CHECK(st.max_dist_over_h < 0.2);
    const double dmax = st.max_dist_over_h * H;

    // (c) areas per TF, volumes per closed shell. Tolerances: the brief's 2% (flat) / 5% (curved) of
    // the area and 1% of the volume, plus what the resampling cannot avoid on a curved TE or TF:
    // a TE resampled into chords moves its TF's border by at most its deviation DEV (old chain
    // vertices to the new chain), so the area changes by at most length * DEV per TE use; and a
    // surface within DMAX of the old one encloses a volume within AREA * DMAX of the old volume.
    std::vector<double> dev(brep.num_edges()), len(brep.num_edges());
    for (EdgeId e : brep.edge_ids()) {
        auto oc = brep.edge_chain[e];
        auto nc = r.edge_chain[e];
        for (std::size_t i = 0; i < oc.size(); ++i) {
            double best = 1e300;
            for (std::size_t k = 0; k + 1 < nc.size(); ++k)
                best = std::min(best, point_segment(brep.mesh.points[oc[i]], m.points[nc[k]], m.points[nc[k + 1]]));
            dev[e.value] = std::max(dev[e.value], best);
            if (i + 1 < oc.size()) len[e.value] += norm(sub(brep.mesh.points[oc[i + 1]], brep.mesh.points[oc[i]]));
        }
    }
    std::vector<double> a0(brep.num_faces()), a1(brep.num_faces()), v0(brep.num_faces()), v1(brep.num_faces());
    for (MeshFaceId t : brep.mesh.triangle_ids())
        a0[brep.mesh_face_face[t].value] += tri_area(brep.mesh, t), v0[brep.mesh_face_face[t].value] += tri_volume(brep.mesh, t);
    for (MeshFaceId t : m.triangle_ids())
        a1[r.triangle_face[t].value] += tri_area(m, t), v1[r.triangle_face[t].value] += tri_volume(m, t);
    for (FaceId f : brep.face_ids()) {
        double d = std::abs(a1[f.value] - a0[f.value]) / a0[f.value];
        bool flat = is_flat(brep, f);
        (flat ? st.max_area_flat : st.max_area_curved) = std::max(flat ? st.max_area_flat : st.max_area_curved, d);
        double border = 0;
        for (LoopId l : brep.face_loops[f])
            for (const EdgeUse& u : brep.loop_uses[l]) border += len[u.edge.value] * dev[u.edge.value];
        INFO("TF " << f.value << (flat ? " flat" : " curved") << " area " << a0[f.value] << " -> " << a1[f.value]
                   << ", border term " << border);
        CHECK(std::abs(a1[f.value] - a0[f.value]) < (flat ? 0.02 : 0.05) * a0[f.value] + border);
    }
    for (ShellId s : brep.shell_ids()) {
        if (!brep.shell_checks[s].closed || brep.shell_checks[s].boundary_loops != 0) continue;
        double w0 = 0, w1 = 0, area = 0;
        for (const FaceUse& u : brep.shell_uses[s]) {
            w0 += (u.reversed ? -1 : 1) * v0[u.face.value];
            w1 += (u.reversed ? -1 : 1) * v1[u.face.value];
            area += a1[u.face.value];
        }
        double d = std::abs(w1 - w0) / std::abs(w0);
        st.max_volume = std::max(st.max_volume, d);
        INFO("TS " << s.value << " volume " << w0 / 6 << " -> " << w1 / 6 << ", area * dmax " << area * dmax);
        CHECK(std::abs(w1 - w0) / 6 < 0.01 * std::abs(w0) / 6 + area * dmax);
    }

    // (e) median edge length within 30% of H.
    st.median_over_h = median_edge(m, me) / H;
    CHECK(std::abs(st.median_over_h - 1) < 0.3);

    // (f) the same BRep counts from the new mesh, its TF partition carried by surface tags.
    SurfaceMesh tagged = m;
    for (MeshFaceId t : tagged.triangle_ids()) tagged.surface_tag[t] = static_cast<Tag>(r.triangle_face[t].value);
    ExtractResult again = extract_surface(tagged, test::options(180, 180));
    st.before = summary(brep);
    st.after = summary(again.brep);
    CHECK(st.after == st.before);

    std::ostringstream os;
    os << name << " H=" << H << ": TV/TE/TL/TF/TS/TR " << st.before.tv << "/" << st.before.te << "/" << st.before.tl
       << "/" << st.before.tf << "/" << st.before.ts << "/" << st.before.tr << " -> " << st.after.tv << "/" << st.after.te
       << "/" << st.after.tl << "/" << st.after.tf << "/" << st.after.ts << "/" << st.after.tr << ", MF "
       << brep.mesh.num_triangles() << " -> " << m.num_triangles() << ", max area change flat " << st.max_area_flat * 100
       << "% curved " << st.max_area_curved * 100 << "%, max volume change " << st.max_volume * 100
       << "%, max distance " << st.max_dist_over_h << " H, median edge " << st.median_over_h << " H";
    WARN(os.str());
    return st;
}

void check_three_sizes(const std::string& name, const Brep& brep) {
    double h = median_edge(brep.mesh, brep.mesh_edges);
    for (double k : {1.0, 2.0, 0.5}) check_remesh(name, brep, k * h);
}

Brep from_file(const std::string& rel) {
    MeshInput in = read_mesh(test::data_path(rel));
    ExtractResult r = in.is_volume() ? extract_volume(std::get<VolumeMesh>(in.mesh)) : extract_soup(std::get<PolygonSoup>(in.mesh));
    return std::move(r.brep);
}

}  // namespace

TEST_CASE("remesh_surface on meshes built in code", "[surface_remesh]") {
    SECTION("box") { check_three_sizes("box(4,4,4)", extract_surface(test::box(4, 4, 4)).brep); }
    SECTION("cylinder") { check_three_sizes("cylinder(32,8)", extract_surface(test::cylinder(32, 8)).brep); }
    SECTION("sphere, one TF without loops") { check_three_sizes("sphere(16,32)", extract_surface(test::sphere(16, 32)).brep); }
}

TEST_CASE("remesh_surface on the cad-truth files", "[surface_remesh]") {
    for (const char* dir : {"cube", "cylinder", "tube", "two_cubes", "two_cubes_hex", "box_with_void"})
        for (const char* file : {"surface.stl", "volume.msh"}) {
            std::string rel = std::string("cad-truth/") + dir + "/" + file;
            check_three_sizes(rel, from_file(rel));
        }
}

TEST_CASE("remesh_surface is the same for any thread count", "[surface_remesh]") {
    Brep b = from_file("cad-truth/two_cubes/volume.msh");
    SurfaceRemeshOptions o;
    o.size = median_edge(b.mesh, b.mesh_edges);
    RemeshedSurface one = remesh_surface(b, o);
    o.threads = 2;
    RemeshedSurface two = remesh_surface(b, o);
    CHECK(one.mesh.points == two.mesh.points);
    CHECK(one.mesh.triangles == two.mesh.triangles);
    CHECK(one.edge_chain == two.edge_chain);
    o.size = 0;
    CHECK_THROWS_AS(remesh_surface(b, o), InvalidInput);
}

TEST_CASE("remesh_surface time on 25k and 100k triangles", "[surface_remesh][time]") {
    for (int n : {45, 91}) {
        Brep b = extract_surface(test::box(n, n, n)).brep;
        SurfaceRemeshOptions o;
        o.size = 1.0 / n;
        auto t0 = std::chrono::steady_clock::now();
        RemeshedSurface r = remesh_surface(b, o);
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        WARN("box(" << n << "): " << b.mesh.num_triangles() << " MF -> " << r.mesh.num_triangles() << " MF in " << s
                    << " s (" << s / b.mesh.num_triangles() * 1e6 << " us per input MF)");
        CHECK(r.mesh.num_triangles() > 0);
    }
}
