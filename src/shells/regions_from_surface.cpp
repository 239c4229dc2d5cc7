// Regions from a surface alone (paper §7.2.2-7.2.3): MAKE_TS_G shells typed U/B by their signed
// volume, the containment tree by ray parity, and one region per B shell with its voids and sheets.
// O(#MF) plus the containment cost (containment.hpp) when more than one body could nest.
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <string>

#include "meshbrep/containment.hpp"
#include "meshbrep/regions.hpp"
#include "meshbrep/shell_checks.hpp"
#include "meshbrep/surface_shells.hpp"
#include "util/stopwatch.hpp"

namespace meshbrep {
namespace {

// Six times the signed volume of the cone from C over each TF (divergence theorem).
std::vector<double> face_volumes6(const Brep& brep) {
    const auto& mesh = brep.mesh;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const Point& p : mesh.points)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    double c[3];
    for (int k = 0; k < 3; ++k) c[k] = mesh.points.empty() ? 0.0 : 0.5 * (lo[k] + hi[k]);
    std::vector<double> v(brep.num_faces(), 0.0);
    for (MeshFaceId f : mesh.triangle_ids()) {
        const auto& t = mesh.triangles[f];
        const Point& a = mesh.points[t[0]];
        const Point& b = mesh.points[t[1]];
        const Point& d = mesh.points[t[2]];
        double ax = a[0] - c[0], ay = a[1] - c[1], az = a[2] - c[2];
        double bx = b[0] - c[0], by = b[1] - c[1], bz = b[2] - c[2];
        double dx = d[0] - c[0], dy = d[1] - c[1], dz = d[2] - c[2];
        v[brep.mesh_face_face[f].value] +=
            ax * (by * dz - bz * dy) - ay * (bx * dz - bz * dx) + az * (bx * dy - by * dx);
    }
    return v;
}

enum class Kind : int { bounded, unbounded, sheet, non_orientable };

}  // namespace

SurfaceRegionsReport make_regions_from_surface_reported(Brep& brep, const ShellOptions& options) {
    // CPU time of this process (the stages are single-threaded; wall time on a shared machine
    // says more about the neighbours).
    auto since = [](double t) { return cpu_now() - t; };
    const double t_start = cpu_now();
    SurfaceRegionsReport report;
    SurfaceShells shells = make_shells_from_surface(brep);
    report.seconds_shells = since(t_start);
    const double t_types = cpu_now();
    const std::size_t ns = shells.uses.size();
    const std::size_t nf = brep.num_faces();
    report.shells_found = ns;
    report.coplanar_edges = shells.coplanar_edges;

    // The shell on each side of each TF (side 0 = back = use `same`, 1 = front = use `reversed`).
    std::vector<std::uint32_t> side_shell(2 * nf, UINT32_MAX);
    for (std::uint32_t s = 0; s < ns; ++s)
        for (const FaceUse& u : shells.uses[ShellId(s)]) side_shell[2 * u.face.value + (u.reversed ? 1 : 0)] = s;

    // TFs on a non-orientable piece: touching a manifold ME whose two MFs run it the same way.
    std::vector<char> face_bad(nf, 0);
    for (MeshEdgeId e : shells.incompatible_edges)
        for (MeshFaceId f : brep.mesh_edges.faces[e]) face_bad[brep.mesh_face_face[f].value] = 1;

    // TFs with a sheet ME (one MF): where a walk turns round to the other side of an open surface.
    std::vector<char> face_open(nf, 0);
    for (MeshEdgeId e : brep.mesh_edges.ends.ids()) {
        auto fs = brep.mesh_edges.faces[e];
        if (fs.size() == 1) face_open[brep.mesh_face_face[fs[0]].value] = 1;
    }

    // Type of each shell from its signed volume (TFs it uses twice cancel and are left out).
    const std::vector<double> v6 = face_volumes6(brep);
    std::vector<double> volume6(ns, 0.0);
    std::vector<Kind> kind(ns, Kind::unbounded);
    std::vector<char> closed(ns, 1);
    for (std::uint32_t s = 0; s < ns; ++s) {
        bool bad = false, twice = false, open = false;
        std::size_t once = 0;
        for (const FaceUse& u : shells.uses[ShellId(s)]) {
            const std::uint32_t f = u.face.value;
            bad = bad || face_bad[f];
            if (side_shell[2 * f] == side_shell[2 * f + 1]) {
                closed[s] = 0;
                twice = true;
                open = open || face_open[f];
                continue;
            }
            ++once;
            volume6[s] += u.reversed ? -v6[f] : v6[f];
        }
        // Both sides of a TF in one shell without any boundary to turn round at: the walk went
        // through the surface, which is one-sided (a closed non-orientable surface, e.g. a Klein bottle).
        if (twice && !open) bad = true;
        if (bad)
            kind[s] = Kind::non_orientable;
        else if (once == 0)
            kind[s] = Kind::sheet;
        else
            kind[s] = volume6[s] > 0 ? Kind::bounded : Kind::unbounded;
    }

    // Containment: candidates are the B shells (their once-used MFs); every other orientable shell
    // and every B shell is tested from beside a few of its MFs, on its region side.
    CsrList<ShellId, MeshFaceId> candidates;
    CsrList<ShellId, RayOrigin> origins;
    std::size_t ncandidates = 0;
    for (std::uint32_t s = 0; s < ns; ++s) {
        const bool b = kind[s] == Kind::bounded;
        ncandidates += b;
        std::vector<RayOrigin> picks;
        for (const FaceUse& u : shells.uses[ShellId(s)]) {
            const std::uint32_t f = u.face.value;
            const bool twice = side_shell[2 * f] == side_shell[2 * f + 1];
            if (b && !twice)
                for (MeshFaceId mf : brep.face_mesh_faces[u.face]) candidates.push_item(mf);
            if (kind[s] == Kind::non_orientable || (twice && kind[s] != Kind::sheet)) continue;
            auto mfs = brep.face_mesh_faces[u.face];
            if (!mfs.empty() && picks.size() < 8) picks.push_back({mfs[mfs.size() / 2], u.reversed});
            if (mfs.size() > 2 && picks.size() < 8) picks.push_back({mfs[0], u.reversed});
        }
        candidates.close_row();
        for (const auto& o : picks) origins.push_item(o);
        origins.close_row();
    }
    // Shortcut: one B shell and nothing but itself and its complement (a single closed body).
    bool trivial = ncandidates == 0;
    if (ncandidates == 1) {
        trivial = true;
        for (std::uint32_t s = 0; s < ns && trivial; ++s) {
            if (kind[s] == Kind::bounded || kind[s] == Kind::non_orientable) continue;
            if (kind[s] != Kind::unbounded || !closed[s]) {
                trivial = false;
                break;
            }
            for (const FaceUse& u : shells.uses[ShellId(s)]) {
                const std::uint32_t other = side_shell[2 * u.face.value + (u.reversed ? 0 : 1)];
                if (kind[other] != Kind::bounded) trivial = false;
            }
        }
    }
    ContainmentResult tree;
    const double t_containment = cpu_now();
    if (!trivial) {
        tree = shell_containment(brep.mesh, candidates, origins);
        report.seconds_containment = since(t_containment);
        report.ray_recasts = tree.recasts;
        if (tree.undecided)
            report.notes.push_back(std::to_string(tree.undecided) +
                                   " shells: every containment ray touched an edge or a vertex; taken as outside");
    } else {
        for (std::size_t s = 0; s < ns; ++s) tree.containers.close_row();
    }

    // Cell (the B shell of the bounded region a shell faces) and depth of every shell.
    std::vector<std::uint32_t> cell(ns, UINT32_MAX);
    std::vector<std::uint32_t> depth(ns, 0);
    for (std::uint32_t s = 0; s < ns; ++s) {
        auto cont = tree.containers[ShellId(s)];
        depth[s] = static_cast<std::uint32_t>(cont.size());
        if (kind[s] == Kind::bounded) {
            cell[s] = s;
        } else if (kind[s] != Kind::non_orientable) {
            std::uint32_t best = UINT32_MAX;
            for (ShellId c : cont)
                if (best == UINT32_MAX || volume6[c.value] < volume6[best]) best = c.value;
            cell[s] = best;
        }
    }

    // Regions: one per B shell, or one per depth of B shells when grouping levels.
    std::vector<std::uint32_t> region_of_cell(ns, UINT32_MAX);
    std::uint32_t nregions = 0;
    if (options.group_levels) {
        std::vector<std::uint32_t> depths;
        for (std::uint32_t s = 0; s < ns; ++s)
            if (kind[s] == Kind::bounded) depths.push_back(depth[s]);
        std::sort(depths.begin(), depths.end());
        depths.erase(std::unique(depths.begin(), depths.end()), depths.end());
        for (std::uint32_t s = 0; s < ns; ++s)
            if (kind[s] == Kind::bounded)
                region_of_cell[s] = static_cast<std::uint32_t>(
                    std::lower_bound(depths.begin(), depths.end(), depth[s]) - depths.begin());
        nregions = static_cast<std::uint32_t>(depths.size());
    } else {
        for (std::uint32_t s = 0; s < ns; ++s)
            if (kind[s] == Kind::bounded) region_of_cell[s] = nregions++;
    }

    // Keep the shells that bound a region, in MAKE_TS_G order.
    brep.shell_uses.clear();
    brep.shell_region.clear();
    brep.shell_checks.clear();
    brep.region_shells.clear();
    brep.region_tag.clear();
    brep.region_volume.clear();
    brep.face_regions.clear();
    brep.face_regions.resize(nf, RegionPair{});
    std::vector<std::vector<ShellId>> region_rows(nregions);
    for (std::uint32_t s = 0; s < ns; ++s) {
        if (cell[s] == UINT32_MAX) {
            if (kind[s] == Kind::non_orientable) ++report.non_orientable;
            else if (kind[s] == Kind::unbounded) ++report.outside_shells;
            else ++report.free_sheets;
            continue;
        }
        const RegionId r(region_of_cell[cell[s]]);
        const ShellId id = brep.shell_uses.push_row(shells.uses[ShellId(s)]);
        brep.shell_region.push_back(r);
        region_rows[r.value].push_back(id);
        for (const FaceUse& u : shells.uses[ShellId(s)]) {
            RegionPair& p = brep.face_regions[u.face];
            (u.reversed ? p.front : p.back) = r;
        }
    }
    for (auto& row : region_rows) {
        brep.region_shells.push_row(row);
        brep.region_tag.push_back(kNoTag);
    }
    for (RegionId r : IdRange<RegionId>(nregions))
        brep.region_volume.push_back(region_volume_from_shells(brep, r));
    report.seconds_regions = since(t_types) - report.seconds_containment;
    const double t_checks = cpu_now();
    check_shells(brep);
    report.seconds_checks = since(t_checks);

    if (report.non_orientable)
        report.notes.push_back(std::to_string(report.non_orientable) +
                               " shells lie on a non-orientable surface (it cannot bound a region); left out");
    if (report.free_sheets)
        report.notes.push_back(std::to_string(report.free_sheets) + " open shells lie in no region; left out");
    if (!report.coplanar_edges.empty())
        report.notes.push_back(std::to_string(report.coplanar_edges.size()) +
                               " mesh edges have two triangles in one half-plane (overlapping faces); "
                               "their radial order is a guess, first mesh edge " +
                               std::to_string(report.coplanar_edges.front().value));
    return report;
}

void make_regions_from_surface(Brep& brep, const ShellOptions& options) {
    (void)make_regions_from_surface_reported(brep, options);
}

}  // namespace meshbrep
