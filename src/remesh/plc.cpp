// BRep -> TetGen PLC tables (DESIGN.md "remesh"): facets = MFs with marker TF + 1, a seed strictly
// inside each TR, holes for TRs left out. O(#MF) plus, per TR, a few rays against its own shells.
#include "meshbrep/plc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "meshbrep/errors.hpp"
#include "util/point_triangle.hpp"
#include "util/vec3.hpp"

namespace meshbrep {
namespace {

// Distance along the ray o + t d (t > t_min) to triangle abc, edges and corners included; +inf
// when it misses. Moller-Trumbore with a small tolerance on the barycentrics so that a ray through
// an edge is never missed by both triangles of the edge.
double ray_hit(const Point& o, const Point& d, const Point& a, const Point& b, const Point& c, double t_min) {
    const Point e1 = sub(b, a), e2 = sub(c, a);
    const Point p = cross(d, e2);
    const double det = dot(e1, p);
    const double scale = norm(e1) * norm(e2);
    if (std::abs(det) <= 1e-14 * scale) return std::numeric_limits<double>::infinity();
    const double inv = 1.0 / det;
    const Point s = sub(o, a);
    const double u = dot(s, p) * inv;
    constexpr double tol = 1e-9;
    if (u < -tol || u > 1 + tol) return std::numeric_limits<double>::infinity();
    const Point q = cross(s, e1);
    const double v = dot(d, q) * inv;
    if (v < -tol || u + v > 1 + tol) return std::numeric_limits<double>::infinity();
    const double t = dot(e2, q) * inv;
    return t > t_min ? t : std::numeric_limits<double>::infinity();
}

struct OrientedFace {
    MeshFaceId mf;
    bool reversed;  // true: the region lies on the normal's side
};

// The MFs of a TR's shells with the side the TR lies on.
std::vector<OrientedFace> region_faces(const Brep& brep, RegionId r) {
    std::vector<OrientedFace> out;
    for (ShellId s : brep.region_shells[r])
        for (const FaceUse& use : brep.shell_uses[s])
            for (MeshFaceId mf : brep.face_mesh_faces[use.face]) out.push_back({mf, use.reversed});
    return out;
}

struct Seed {
    Point at{};
    double clearance = -1;  // < 0: none found
};

// A point strictly inside TR r: from a triangle's centroid, step along the inward normal to half the
// distance of the first triangle of the TR's boundary hit by that ray (the open segment between
// lies in the TR). Several triangles are tried; the point farthest from the boundary wins.
Seed find_seed(const Brep& brep, RegionId r) {
    const auto faces = region_faces(brep, r);
    Seed best;
    if (faces.empty()) return best;
    const auto& P = brep.mesh.points;
    const auto& T = brep.mesh.triangles;
    auto corners = [&](MeshFaceId mf) {
        const auto& t = T[mf];
        return std::array<Point, 3>{P[t[0]], P[t[1]], P[t[2]]};
    };
    // Candidates: the largest triangle and some spread evenly over the list.
    std::vector<std::size_t> candidates;
    std::size_t largest = 0;
    double largest_area = -1;
    for (std::size_t i = 0; i < faces.size(); ++i) {
        const auto c = corners(faces[i].mf);
        const double a = norm(cross(sub(c[1], c[0]), sub(c[2], c[0])));
        if (a > largest_area) largest_area = a, largest = i;
    }
    candidates.push_back(largest);
    constexpr std::size_t kSpread = 7;
    for (std::size_t k = 0; k < kSpread && k < faces.size(); ++k)
        candidates.push_back(k * faces.size() / std::min(kSpread, faces.size()));
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

    for (std::size_t ci : candidates) {
        const auto c = corners(faces[ci].mf);
        Point n = cross(sub(c[1], c[0]), sub(c[2], c[0]));
        const double len = norm(n);
        if (!(len > 0) || !std::isfinite(len)) continue;
        n = mul(n, (faces[ci].reversed ? 1.0 : -1.0) / len);  // into the TR
        const Point o = mul(add(add(c[0], c[1]), c[2]), 1.0 / 3.0);
        const double size = std::max({norm(sub(c[1], c[0])), norm(sub(c[2], c[1])), norm(sub(c[0], c[2]))});
        double t = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < faces.size(); ++j) {
            if (faces[j].mf == faces[ci].mf) continue;
            const auto d = corners(faces[j].mf);
            t = std::min(t, ray_hit(o, n, d[0], d[1], d[2], 1e-12 * size));
        }
        if (!std::isfinite(t)) continue;  // open region or wrong side: no seed from here
        const Point q = add(o, mul(n, t / 2));
        double d2 = std::numeric_limits<double>::infinity();
        for (const auto& f : faces) {
            const auto d = corners(f.mf);
            d2 = std::min(d2, point_triangle_dist2(q, d[0], d[1], d[2]));
        }
        const double clearance = std::sqrt(d2);
        if (clearance > best.clearance) best = {q, clearance};
    }
    return best;
}

// One hole point per shell that has a TF with the outside on one side: from the centroid of one of
// its MFs, half way along the outward normal to the first triangle hit (none: the unbounded
// outside, which TetGen removes anyway). O(#shells x #MF).
void add_void_holes(const Brep& brep, Plc& plc) {
    const auto& P = brep.mesh.points;
    const auto& T = brep.mesh.triangles;
    for (ShellId sh : brep.shell_ids()) {
        const RegionId r = brep.shell_region[sh];
        if (!r.valid() || !plc.meshed[r]) continue;
        for (const FaceUse& use : brep.shell_uses[sh]) {
            const RegionPair rp = brep.face_regions[use.face];
            const bool out_front = !rp.front.valid(), out_back = !rp.back.valid();
            if (out_front == out_back) continue;
            const MeshFaceId mf = brep.face_mesh_faces[use.face][0];
            const auto& t = T[mf];
            const Point a = P[t[0]], b = P[t[1]], c = P[t[2]];
            Point n = cross(sub(b, a), sub(c, a));
            const double len = norm(n);
            if (!(len > 0)) continue;
            n = mul(n, (out_front ? 1.0 : -1.0) / len);
            const Point o = mul(add(add(a, b), c), 1.0 / 3.0);
            const double size = std::max({norm(sub(b, a)), norm(sub(c, b)), norm(sub(a, c))});
            double hit = std::numeric_limits<double>::infinity();
            for (MeshFaceId j : T.ids()) {
                if (j == mf) continue;
                const auto& u = T[j];
                hit = std::min(hit, ray_hit(o, n, P[u[0]], P[u[1]], P[u[2]], 1e-12 * size));
            }
            if (std::isfinite(hit)) plc.holes.push_back(add(o, mul(n, hit / 2)));
            break;
        }
    }
}

bool contains(const std::vector<Tag>& v, Tag t) { return std::find(v.begin(), v.end(), t) != v.end(); }

}  // namespace

double region_attribute(const Brep& brep, RegionId region) {
    const Tag t = region.value < brep.region_tag.size() ? brep.region_tag[region] : kNoTag;
    return t == kNoTag ? double(region.value) + 1 : double(t);
}

std::string PlcCheck::summary(std::size_t max_lines) const {
    std::ostringstream s;
    for (std::size_t i = 0; i < problems.size() && i < max_lines; ++i) s << (i ? "; " : "") << problems[i];
    if (problems.size() > max_lines) s << "; ... (" << problems.size() - max_lines << " more)";
    return s.str();
}

IdVector<RegionId, double> region_volumes_from_surface(const Brep& brep) {
    IdVector<RegionId, double> vol(brep.num_regions(), 0.0);
    const auto& P = brep.mesh.points;
    Point origin{0, 0, 0};
    if (!P.empty()) {
        Point lo = P.raw()[0], hi = lo;
        for (const auto& p : P)
            for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
        origin = mul(add(lo, hi), 0.5);
    }
    for (RegionId r : brep.region_ids()) {
        double sum = 0;
        for (const auto& f : region_faces(brep, r)) {
            const auto& t = brep.mesh.triangles[f.mf];
            const Point a = sub(P[t[0]], origin), b = sub(P[t[1]], origin), c = sub(P[t[2]], origin);
            const double v = dot(a, cross(b, c)) / 6.0;
            sum += f.reversed ? -v : v;
        }
        vol[r] = sum;
    }
    return vol;
}

std::string region_tag_problem(const Brep& brep, const std::string& option, const std::vector<Tag>& tags) {
    std::vector<Tag> have;
    for (RegionId r : brep.region_ids()) have.push_back(Tag(region_attribute(brep, r)));
    std::sort(have.begin(), have.end());
    have.erase(std::unique(have.begin(), have.end()), have.end());
    for (Tag tag : tags) {
        if (std::binary_search(have.begin(), have.end(), tag)) continue;
        std::string list;
        for (std::size_t i = 0; i < have.size() && i < 20; ++i) list += (i ? ", " : "") + std::to_string(have[i]);
        if (have.size() > 20) list += ", ... (" + std::to_string(have.size()) + " in all)";
        const bool untagged = brep.region_tag.empty() ||
                              std::all_of(brep.region_tag.begin(), brep.region_tag.end(), [](Tag t) { return t == kNoTag; });
        return option + ": no region has tag " + std::to_string(tag) + " (the regions' tags: " +
               (have.empty() ? std::string("none") : list) +
               (untagged && !have.empty() ? "; the input has no region tags, so a region's tag is its id + 1" : "") +
               ")";
    }
    return "";
}

std::string region_tags_problem(const Brep& brep, const PlcOptions& options) {
    std::vector<Tag> volume_tags;
    for (const auto& [t, v] : options.region_max_volume) volume_tags.push_back(t);
    for (const auto& [option, tags] : {std::pair<const char*, const std::vector<Tag>&>{"--only-regions", options.only_regions},
                                       {"--skip-regions", options.skip_regions},
                                       {"--region-max-volume", volume_tags}})
        if (std::string problem = region_tag_problem(brep, option, tags); !problem.empty()) return problem;
    return "";
}

Plc build_plc(const Brep& brep, const PlcOptions& options) {
    if (brep.num_regions() == 0) {
        std::string why = "nothing to mesh: the surface bounds no closed region";
        for (ShellId s : brep.shell_checks.ids())
            if (brep.shell_checks[s].boundary_loops > 0) {
                why += " (shell " + std::to_string(s.value) + " is open: " +
                       std::to_string(brep.shell_checks[s].boundary_loops) + " boundary loops)";
                break;
            }
        throw InvalidInput(why);
    }
    if (std::string problem = region_tags_problem(brep, options); !problem.empty()) throw InvalidInput(problem);
    Plc plc;
    plc.points = brep.mesh.points;
    plc.max_volume = options.max_volume;
    plc.background = options.background;
    plc.meshed.resize(brep.num_regions(), 0);
    std::size_t n_meshed = 0;
    for (RegionId id : brep.region_ids()) {
        const Tag tag = Tag(region_attribute(brep, id));
        const bool in = (options.only_regions.empty() || contains(options.only_regions, tag)) &&
                        !contains(options.skip_regions, tag);
        plc.meshed[id] = in;
        n_meshed += in;
    }
    if (n_meshed == 0) throw InvalidInput("nothing to mesh: --only-regions/--skip-regions leave no region");

    const bool given_seeds = options.region_seed.size() == brep.num_regions();
    for (RegionId id : brep.region_ids()) {
        Seed seed;
        if (given_seeds) seed = {options.region_seed[id], 0};
        else seed = find_seed(brep, id);
        if (plc.meshed[id]) {
            PlcRegion pr;
            pr.region = id;
            pr.seed = seed.at;
            pr.attribute = region_attribute(brep, id);
            pr.clearance = seed.clearance;
            for (const auto& [tag, v] : options.region_max_volume)
                if (double(tag) == pr.attribute) pr.max_volume = v;
            plc.regions.push_back(pr);
        } else if (seed.clearance >= 0) {
            plc.holes.push_back(seed.at);
        }
    }

    // Voids: space outside every TR but enclosed by a shell (a cavity the input left unmeshed).
    // TetGen would fill it, so each shell with an outside side gets a hole point just outside it.
    add_void_holes(brep, plc);

    const std::size_t nf = brep.mesh.num_triangles();
    plc.facets.reserve(nf);
    plc.facet_mesh_face.reserve(nf);
    plc.facet_marker.reserve(nf);
    for (MeshFaceId mf : brep.mesh.triangle_ids()) {
        const FaceId f = brep.mesh_face_face[mf];
        const RegionPair rp = brep.face_regions[f];
        const bool keep = (rp.front.valid() && plc.meshed[rp.front]) || (rp.back.valid() && plc.meshed[rp.back]);
        if (!keep) continue;
        plc.facets.push_back(brep.mesh.triangles[mf]);
        plc.facet_mesh_face.push_back(mf);
        plc.facet_marker.push_back(int(f.value) + 1);
    }
    return plc;
}

}  // namespace meshbrep
