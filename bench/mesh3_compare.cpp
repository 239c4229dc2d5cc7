// CGAL Mesh_3 beside meshbrep's remeshing loop (scripts/bench-loop --mesh3; built only with
// -DMESHBREP_BENCH_MESH3=ON): the same surface, meshed by CGAL's own Delaunay refinement.
//
// usage: meshbrep_bench_mesh3 MANIFEST H [--angle DEG] [--radius-edge R] [--no-exude] [--no-perturb]
//
// MANIFEST lists the surface patches, one a line: "PATH.off FIRST SECOND", where PATH.off is a
// triangle patch (OFF, points written exactly: patches meet at bit-equal points), FIRST the
// subdomain index (1, 2, ...) on the side the triangles' normals point away from and SECOND the one
// they point into (0: outside), CGAL's convention for Polyhedral_complex_mesh_domain_3. The
// script writes one patch per pair of regions from the boundary and interface faces of
// `meshbrep remesh`'s output, i.e. from the surface TetGen was given.
//
// The domain is a Polyhedral_complex_mesh_domain_3 with its features detected (detect_features:
// the patch borders, where regions meet, and the edges sharper than --angle, default 30 degrees,
// meshbrep's default crease angle) and protected; criteria: edge_size H, facet_size H, facet_angle
// 25, facet_distance H / 10, cell_size H, cell_radius_edge_ratio R (default 2: below that CGAL's
// refinement is not guaranteed to terminate), then make_mesh_3's default optimisers (perturb and
// exude; no Lloyd or ODT). Prints one JSON line: tets, smallest and largest dihedral angle, the tets
// whose smallest dihedral is under 10 degrees (as meshbrep's quality line counts them), the seconds
// of the domain's construction, of detect_features and of make_mesh_3, and the volume per
// subdomain.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_polyhedron_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedral_complex_mesh_domain_3.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polyhedron = CGAL::Mesh_polyhedron_3<K>::type;
using Domain = CGAL::Polyhedral_complex_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "meshbrep_bench_mesh3: %s\n", what.c_str());
    std::exit(1);
}

// A triangle patch from an OFF file (ASCII, triangles only), as a Polyhedron.
Polyhedron read_patch(const std::string& path) {
    std::ifstream in(path);
    std::string magic;
    std::size_t np = 0, nf = 0, ne = 0;
    if (!(in >> magic >> np >> nf >> ne) || magic != "OFF") fail(path + ": not an OFF file");
    std::vector<K::Point_3> points(np);
    for (auto& p : points) {
        double x, y, z;
        if (!(in >> x >> y >> z)) fail(path + ": truncated points");
        p = K::Point_3(x, y, z);
    }
    std::vector<std::array<std::size_t, 3>> faces(nf);
    for (auto& f : faces) {
        std::size_t n;
        if (!(in >> n >> f[0] >> f[1] >> f[2]) || n != 3) fail(path + ": not a triangle");
    }
    Polyhedron poly;
    if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(faces))
        fail(path + ": the patch is not a manifold surface (Polyhedron_3 cannot hold it)");
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, poly);
    return poly;
}

// The six dihedral angles of a tet, in degrees.
std::array<double, 6> dihedrals(const K::Point_3& a, const K::Point_3& b, const K::Point_3& c, const K::Point_3& d) {
    // approximate_dihedral_angle(p, q, r, s): the angle at edge pq between the planes pqr and pqs
    auto ang = [](const K::Point_3& p, const K::Point_3& q, const K::Point_3& r, const K::Point_3& s) {
        return std::abs(CGAL::approximate_dihedral_angle(p, q, r, s));
    };
    return {ang(a, b, c, d), ang(a, c, b, d), ang(a, d, b, c), ang(b, c, a, d), ang(b, d, a, c), ang(c, d, a, b)};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: meshbrep_bench_mesh3 MANIFEST H [--angle DEG] [--radius-edge R] [--no-exude] [--no-perturb]\n");
        return 2;
    }
    const std::string manifest = argv[1];
    const double h = std::atof(argv[2]);
    double angle = 30, radius_edge = 2;
    bool exude = true, perturb = true;
    for (int i = 3; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--angle" && i + 1 < argc) angle = std::atof(argv[++i]);
        else if (a == "--radius-edge" && i + 1 < argc) radius_edge = std::atof(argv[++i]);
        else if (a == "--no-exude") exude = false;
        else if (a == "--no-perturb") perturb = false;
        else fail("unknown option " + a);
    }
    if (!(h > 0)) fail("H must be > 0");

    std::vector<Polyhedron> patches;
    std::vector<std::pair<int, int>> sides;
    {
        std::ifstream in(manifest);
        if (!in) fail(manifest + ": cannot read");
        std::string line;
        while (std::getline(in, line)) {
            std::istringstream ls(line);
            std::string path;
            int first, second;
            if (!(ls >> path >> first >> second)) continue;
            patches.push_back(read_patch(path));
            sides.emplace_back(first, second);
        }
    }
    if (patches.empty()) fail(manifest + ": no patch");

    auto t0 = Clock::now();
    Domain domain(patches.begin(), patches.end(), sides.begin(), sides.end());
    const double t_domain = seconds_since(t0);
    t0 = Clock::now();
    domain.detect_features(angle);  // the patch borders too
    const double t_features = seconds_since(t0);

    namespace p = CGAL::parameters;
    Criteria criteria(p::edge_size = h, p::facet_angle = 25, p::facet_size = h, p::facet_distance = h / 10,
                      p::cell_radius_edge_ratio = radius_edge, p::cell_size = h);
    t0 = Clock::now();
    C3t3 c3t3 = exude && perturb ? CGAL::make_mesh_3<C3t3>(domain, criteria)
                : exude          ? CGAL::make_mesh_3<C3t3>(domain, criteria, p::no_perturb())
                : perturb        ? CGAL::make_mesh_3<C3t3>(domain, criteria, p::no_exude())
                                 : CGAL::make_mesh_3<C3t3>(domain, criteria, p::no_perturb(), p::no_exude());
    const double t_mesh = seconds_since(t0);

    std::size_t tets = 0, under10 = 0;
    double dmin = 180, dmax = 0;
    std::map<int, double> volume;
    for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
        const auto& a = c->vertex(0)->point().point();
        const auto& b = c->vertex(1)->point().point();
        const auto& cc = c->vertex(2)->point().point();
        const auto& d = c->vertex(3)->point().point();
        const auto ds = dihedrals(a, b, cc, d);
        const double lo = *std::min_element(ds.begin(), ds.end()), hi = *std::max_element(ds.begin(), ds.end());
        dmin = std::min(dmin, lo);
        dmax = std::max(dmax, hi);
        under10 += lo < 10;
        volume[int(c3t3.subdomain_index(c))] += std::abs(CGAL::volume(a, b, cc, d));
        ++tets;
    }
    std::printf("{\"tets\": %zu, \"vertices\": %zu, \"boundary_triangles\": %zu, \"min_dihedral\": %.4f, "
                "\"max_dihedral\": %.4f, \"tets_under_10\": %zu, \"percent_under_10\": %.4f, \"seconds_domain\": %.4f, "
                "\"seconds_features\": %.4f, \"seconds_mesh\": %.4f, \"seconds\": %.4f, \"patches\": %zu, "
                "\"criteria\": {\"edge_size\": %g, \"facet_size\": %g, \"facet_angle\": 25, \"facet_distance\": %g, "
                "\"cell_size\": %g, \"cell_radius_edge_ratio\": %g, \"feature_angle\": %g, \"perturb\": %s, \"exude\": %s}, "
                "\"volume\": {",
                tets, std::size_t(c3t3.triangulation().number_of_vertices()), std::size_t(c3t3.number_of_facets_in_complex()),
                tets ? dmin : 0.0, tets ? dmax : 0.0, under10, tets ? 100.0 * double(under10) / double(tets) : 0.0, t_domain,
                t_features, t_mesh, t_domain + t_features + t_mesh, patches.size(), h, h, h / 10, h, radius_edge, angle,
                perturb ? "true" : "false", exude ? "true" : "false");
    bool first = true;
    for (const auto& [k, v] : volume) std::printf("%s\"%d\": %.10g", first ? "" : ", ", k, v), first = false;
    std::printf("}}\n");
    return 0;
}
