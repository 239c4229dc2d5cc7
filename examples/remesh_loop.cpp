// A solver's remeshing loop through the in-memory API (api.hpp): a 3-material block of tets is
// twisted about its axis, faster each cycle, until its tets are badly shaped, then remeshed
// with its material tags and boundary patches carried over; four cycles. Prints quality (min and
// median of the per-tet minimum dihedral angle, max and median radius-edge ratio) before and after
// each remesh, region volumes and patch counts, and checks, returning 1 when one fails:
//   - each region's volume is the same after the remesh as before it (1e-9 relative: the remesh
//     keeps the boundary and interface triangles exactly),
//   - the set of material tags is unchanged, every boundary patch is still present.
// Lines starting with "check " are machine-readable: `check NAME ok|FAIL detail`.
//
// Usage: remesh_loop [CYCLES=4] [N=6]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <vector>

#include "meshbrep/meshbrep.hpp"

namespace {

using Index = std::int64_t;
constexpr Index kBase = 1;  // the "solver" numbers its nodes from 1, like Fortran codes

// The solver's state: plain arrays, 1-based connectivity.
struct SolverMesh {
    std::vector<double> xyz;
    std::vector<Index> tets;
    std::vector<meshbrep::Tag> tet_tag;
    std::vector<Index> tris;                 // boundary patch triangles
    std::vector<meshbrep::Tag> tri_tag;      // patch: 101 x-, 102 x+, 103 y-, 104 y+, 105 z-, 106 z+
};

// Unit cube on an n^3 grid, each cube split into 6 tets around its diagonal 000-111 (conforming:
// every face's diagonal joins its lowest and highest corner). Material by x-slab: 1, 2, 3.
SolverMesh make_block(int n) {
    SolverMesh m;
    auto id = [n](int i, int j, int k) { return kBase + i + (n + 1) * (j + (n + 1) * k); };
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) m.xyz.insert(m.xyz.end(), {double(i) / n, double(j) / n, double(k) / n});
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const meshbrep::Tag tag = 1 + (3 * i) / n;
                for (const auto& p : perms) {
                    int c[3] = {i, j, k};
                    Index v[4];
                    v[0] = id(c[0], c[1], c[2]);
                    for (int s = 0; s < 3; ++s) {
                        ++c[p[s]];
                        v[s + 1] = id(c[0], c[1], c[2]);
                    }
                    // Path 000 -> +e_a -> +e_b -> 111 is positive for even permutations.
                    const bool even = (p[0] == 0 && p[1] == 1) || (p[0] == 1 && p[1] == 2) || (p[0] == 2 && p[1] == 0);
                    if (!even) std::swap(v[1], v[2]);
                    m.tets.insert(m.tets.end(), v, v + 4);
                    m.tet_tag.push_back(tag);
                }
            }
    // Boundary faces: two triangles per grid square, split along its lowest-highest diagonal.
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int a = (axis + 1) % 3, b = (axis + 2) % 3;
            for (int u = 0; u < n; ++u)
                for (int w = 0; w < n; ++w) {
                    auto corner = [&](int du, int dw) {
                        int c[3];
                        c[axis] = side * n, c[a] = u + du, c[b] = w + dw;
                        return id(c[0], c[1], c[2]);
                    };
                    m.tris.insert(m.tris.end(), {corner(0, 0), corner(1, 0), corner(1, 1)});
                    m.tris.insert(m.tris.end(), {corner(0, 0), corner(1, 1), corner(0, 1)});
                    m.tri_tag.push_back(101 + 2 * axis + side);
                    m.tri_tag.push_back(101 + 2 * axis + side);
                }
        }
    return m;
}

meshbrep::VolumeMesh to_mesh(const SolverMesh& s) {
    const meshbrep::CellBlock<Index> cells[] = {{meshbrep::CellType::tet, s.tets, s.tet_tag}};
    const meshbrep::FacetBlock<Index> facets[] = {{3, s.tris, s.tri_tag}};
    return meshbrep::volume_mesh_from_arrays<Index>(s.xyz, cells, facets, kBase);
}

// Prescribed displacement increment: a twist about the vertical axis through (0.5, 0.5), by
// `deg` degrees per unit height, plus a small shear in x growing with z.
void deform(SolverMesh& s, double deg) {
    const double t = deg * M_PI / 180;
    for (std::size_t i = 0; i < s.xyz.size(); i += 3) {
        const double x = s.xyz[i] - 0.5, y = s.xyz[i + 1] - 0.5, z = s.xyz[i + 2];
        const double c = std::cos(t * z), sn = std::sin(t * z);
        s.xyz[i] = 0.5 + c * x - sn * y + 0.02 * deg / 10 * z;
        s.xyz[i + 1] = 0.5 + sn * x + c * y;
    }
}

int failures = 0;
void check(const char* name, bool ok, const std::string& detail) {
    std::printf("check %s %s %s\n", name, ok ? "ok" : "FAIL", detail.c_str());
    if (!ok) ++failures;
}

void print_quality(const char* when, const meshbrep::Quality& q) {
    std::printf("  quality %-7s tets %7zu  min dihedral min %6.2f median %6.2f deg  radius-edge median %6.3f max %9.3f  inverted %zu\n",
                when, q.tets, q.min_dihedral, q.median_min_dihedral, q.median_radius_edge, q.max_radius_edge,
                q.inverted);
}

}  // namespace

int main(int argc, char** argv) {
    const int cycles = argc > 1 ? std::atoi(argv[1]) : 4;
    const int n = argc > 2 ? std::atoi(argv[2]) : 6;
    SolverMesh s = make_block(n);

    meshbrep::Options opt;
    opt.extract.crease_deg = 179;  // TFs from material pairs and patch tags only, not from the twist
    // The boundary and interface triangles are kept (-Y, the default), so every
    // region keeps its volume exactly and the solver's patches keep their triangles.
    // TetGen -q2/12: radius-edge <= 2 and dihedral angles >= 12 degrees where the kept boundary allows.
    opt.remesh.tetgen = "q2/12";
    const std::set<meshbrep::Tag> tags0(s.tet_tag.begin(), s.tet_tag.end());
    const std::set<meshbrep::Tag> patches0(s.tri_tag.begin(), s.tri_tag.end());
    double twist = 0;

    try {
        for (int cycle = 1; cycle <= cycles; ++cycle) {
            // Deform in steps, as a solver would: 10 twist increments of 2 * cycle degrees each (the
            // rate grows each cycle), stopping early when a tet gets flatter than 1 degree.
            meshbrep::VolumeMesh mesh = to_mesh(s);
            meshbrep::Quality before = meshbrep::tet_quality(mesh);
            int steps = 0;
            while (steps < 10 && before.min_dihedral > 1.0 && before.inverted == 0) {
                deform(s, 2.0 * cycle);
                twist += 2.0 * cycle;
                ++steps;
                mesh = to_mesh(s);
                before = meshbrep::tet_quality(mesh);
            }
            std::printf("cycle %d: %d deformation steps, total twist %.0f deg\n", cycle, steps, twist);
            print_quality("before", before);
            check("no_inverted_tets_before", before.inverted == 0, std::to_string(before.inverted));
            const auto vol_before = meshbrep::tag_volumes(mesh);

            meshbrep::RemeshOutput out = meshbrep::remesh_volume(mesh, opt);
            const meshbrep::MeshArrays a = meshbrep::to_arrays(out, kBase);
            const meshbrep::Quality after = meshbrep::tet_quality(out.mesh);
            print_quality("after", after);

            const auto vol_after = meshbrep::tag_volumes(out.mesh);
            bool same = vol_before.size() == vol_after.size();
            for (std::size_t i = 0; same && i < vol_before.size(); ++i) {
                const double rel = std::abs(vol_after[i].second - vol_before[i].second) / vol_before[i].second;
                std::printf("  region %d volume before %.12f after %.12f rel %.2e\n", vol_before[i].first,
                            vol_before[i].second, vol_after[i].second, rel);
                same = vol_after[i].first == vol_before[i].first && rel <= 1e-9;
            }
            check("region_volumes_conserved", same, "cycle " + std::to_string(cycle));

            const std::set<meshbrep::Tag> tags(a.tet_tags.begin(), a.tet_tags.end());
            check("tags_unchanged", tags == tags0, "cycle " + std::to_string(cycle));

            // Patches: new triangles per patch tag and the TFs they lie on.
            std::map<meshbrep::Tag, std::pair<std::size_t, std::set<int>>> patch;
            for (std::size_t t = 0; t < a.triangle_tags.size(); ++t)
                if (patches0.count(a.triangle_tags[t])) {
                    patch[a.triangle_tags[t]].first++;
                    patch[a.triangle_tags[t]].second.insert(a.triangle_face[t]);
                }
            bool all = true;
            for (meshbrep::Tag p : patches0) {
                std::printf("  patch %d: %zu triangles on %zu TFs\n", p, patch[p].first, patch[p].second.size());
                all = all && patch[p].first > 0;
            }
            check("patches_present", all, "cycle " + std::to_string(cycle));
            std::printf("  BRep: %zu TF, %zu TR; new mesh %zu points, %zu tets, %zu boundary triangles\n",
                        out.brep.num_faces(), out.brep.num_regions(), a.points.size() / 3, a.tet_tags.size(),
                        a.triangle_tags.size());

            // Hand the new mesh back to the "solver": its arrays, keeping only the patch triangles
            // (interface triangles are found again from the materials).
            s.xyz = a.points;
            s.tets = a.tets;
            s.tet_tag = a.tet_tags;
            s.tris.clear();
            s.tri_tag.clear();
            for (std::size_t t = 0; t < a.triangle_tags.size(); ++t)
                if (patches0.count(a.triangle_tags[t])) {
                    s.tris.insert(s.tris.end(), a.triangles.begin() + 3 * t, a.triangles.begin() + 3 * t + 3);
                    s.tri_tag.push_back(a.triangle_tags[t]);
                }
        }
    } catch (const std::exception& e) {
        std::printf("check no_errors FAIL %s\n", e.what());
        return 1;
    }
    std::printf("check all %s %d failures\n", failures ? "FAIL" : "ok", failures);
    return failures ? 1 : 0;
}
