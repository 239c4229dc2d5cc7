// Surface remeshing of a BRep, TF by TF, with the BRep as the invariant (DESIGN.md, "The remeshing
// loop").
//
// Approach, and why. The packaged tool for isotropic surface remeshing with a protected feature
// graph is CGAL's Polygon_mesh_processing::isotropic_remeshing: split / collapse / flip /
// tangential relaxation with every moved vertex projected back onto the input (it keeps an AABB tree
// of the input faces), and with protect_constraints(true) it neither splits, collapses nor moves the
// edges of its edge_is_constrained_map (nor the vertices of vertex_is_constrained_map). What it
// cannot do is hold our surface: CGAL::Surface_mesh is a halfedge structure, so a TE shared by three
// or more TFs (interfaces between regions) does not fit, and one remeshing of the whole surface
// would let the TFs on either side of a TE sample it differently. So the work is split along the
// BRep itself:
//
//  1. Each TE is resampled once, globally, before any TF is touched: its polyline (brep.edge_chain
//     on brep.mesh.points) is cut into n = max(1, round(length / H)) pieces of equal arc length
//     (a cycle: at least 3, so that it stays a non-degenerate polygon). With sizes, H is the TE's
//     size in its middle; where a TV's size h_v is smaller, h(s) = h_v + s ln(gradation) near it,
//     n = round(integral of ds / h(s)) pieces of equal share of that integral (so each piece is
//     about the gradation times the one before), and no piece is longer than the TE's cap. The
//     TVs at its ends are kept
//     bit for bit; every new point lies on the old polyline (a point within 1e-9 of an old MV, in
//     segment parameter, is that MV exactly). Every new point gets its one global MV id here, so
//     every TF the TE bounds refers to the same points: the new mesh is conforming across
//     interfaces by construction, not by a later weld of coordinates.
//  2. Each TF becomes its own CGAL Surface_mesh (its MFs, orientation as in brep.mesh). Its
//     boundary is made exactly the resampled TE chains: the old TE edges are split at the new points
//     (they lie on them; the face on each side is split to the opposite corner), then every old TE
//     vertex that is not a new point is collapsed along its TE onto a neighbouring chain vertex
//     (Euler::collapse_edge, after the link condition and a no-fold check of the triangles around
//     it), so that the TE chain in the patch is the new chain and nothing else. The patch is then
//     remeshed by isotropic_remeshing to target length H with the TE edges (border edges and any
//     seam TE inside the TF) constrained and protected and the TE points constrained (H: the TF's
//     size when there are sizes). A TF without
//     loops (a closed sphere-like TF) has no constraint: it is remeshed whole.
//     A patch that is not a manifold (add_face refuses it) or whose TE chain cannot be rebuilt
//     (collapse refused) cannot have its boundary matched: InvalidInput names the TF. If
//     isotropic_remeshing throws, or its result lost a TE edge, the TF keeps its old triangles with
//     the matched boundary (the patch as it was before remeshing) and a note says so.
//  3. The patches are gathered into one SurfaceMesh: the TE/TV points by their global ids, each TF's
//     inner points appended TF by TF, so the result (and its ids) is the same for any thread count.
//
// The TFs are independent after step 1, so step 2 runs them on OPTIONS.threads threads.
// Cost: O(#MF + #new MF) per TF up to the AABB queries of the projection (log factor).
#include "meshbrep/surface_remesh.hpp"

#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <set>
#include <thread>
#include <unordered_map>
#include <utility>

#include "meshbrep/errors.hpp"
#include "remesh/patch_mesh.hpp"
#include "remesh/refine_to_sizes.hpp"

namespace meshbrep {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using namespace patch;

constexpr std::uint32_t kLocal = 1u << 31;  // a patch's own (inner) vertex: kLocal | index

// One point of a resampled TE: its global id and where it is on the old chain (u == 0: exactly the
// old MV chain[seg]; else strictly inside segment seg, chain[seg] -> chain[seg + 1]).
struct Sample {
    std::uint32_t gid;
    std::uint32_t seg;
    double u;
};

struct PatchResult {
    std::vector<Point> inner;                          // the patch's own new points
    std::vector<std::array<std::uint32_t, 3>> triangles;  // global ids, or kLocal | inner index
    std::string note;
    std::string error;
};

P3 p3(const Point& p) { return P3(p[0], p[1], p[2]); }

double dist(const Point& a, const Point& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Arc-length positions of the inner points of a TE of length L: size H in its middle, growing from
// H0 and H1 at its ends by at most SLOPE per unit of length, at least MIN_PIECES pieces, none longer
// than CAP. Equal pieces when the size is H all along.
std::vector<double> resample_positions(double L, double H, double h0, double h1, double slope, double cap,
                                       int min_pieces) {
    h0 = std::min(h0, H);
    h1 = std::min(h1, H);
    std::vector<double> out;
    if ((h0 >= H && h1 >= H) || !(L > 0) || !(slope > 0)) {
        int n = std::max({1, static_cast<int>(std::lround(L / H)), min_pieces});
        if (std::isfinite(cap) && L > 0) n = std::max(n, static_cast<int>(std::ceil(L / cap)));
        for (int k = 1; k < n; ++k) out.push_back(L * k / n);
        return out;
    }
    // F(t), the integral of 1 / h(s) up to t (the pieces up to t), tabulated in steps of h / 32.
    auto size_at = [&](double t) { return std::min({H, h0 + slope * t, h1 + slope * (L - t)}); };
    std::vector<double> ts{0.0}, F{0.0};
    double peak = 0;
    for (double t = 0; t < L;) {
        const double h = size_at(t), t2 = std::min(L, t + h / 32), h2 = size_at(t2);
        F.push_back(F.back() + (t2 - t) * 0.5 * (1 / h + 1 / h2));
        ts.push_back(t2);
        peak = std::max({peak, h, h2});
        t = t2;
    }
    // A piece spans F / n of the integral, so it is at most peak * F / n long.
    const double total = F.back();
    int n = std::max({1, static_cast<int>(std::lround(total)), min_pieces});
    if (std::isfinite(cap)) n = std::max(n, static_cast<int>(std::ceil(total * peak / cap)));
    std::size_t j = 0;
    for (int k = 1; k < n; ++k) {
        const double target = total * k / n;
        while (j + 2 < F.size() && F[j + 1] <= target) ++j;
        const double span = F[j + 1] - F[j];
        const double u = span > 0 ? std::clamp((target - F[j]) / span, 0.0, 1.0) : 0.0;
        out.push_back(ts[j] + u * (ts[j + 1] - ts[j]));
    }
    return out;
}

class PatchRemesher {
public:
    PatchRemesher(const Brep& brep, const std::vector<std::vector<Sample>>& samples,
                  const std::vector<Point>& gpoints, const SurfaceRemeshOptions& options, const SurfaceSizes& sizes)
        : brep_(brep), samples_(samples), gpoints_(gpoints), options_(options), sizes_(sizes) {}

    PatchResult run(FaceId f) const {
        PatchResult out;
        try {
            remesh(f, out);
        } catch (const std::exception& ex) {
            out.error = ex.what();
        }
        return out;
    }

private:
    void remesh(FaceId f, PatchResult& out) const {
        Mesh mesh;
        auto gid = mesh.add_property_map<VD, std::uint32_t>("v:gid", kNone).first;
        auto key = mesh.add_property_map<VD, std::uint32_t>("v:key", kNone).first;
        std::vector<VD> handle;  // key -> current vertex
        std::unordered_map<std::uint32_t, std::uint32_t> key_of_mv;  // old MV -> key
        auto vertex_of = [&](MeshVertexId mv) {
            auto [it, fresh] = key_of_mv.try_emplace(mv.value, static_cast<std::uint32_t>(handle.size()));
            if (fresh) {
                VD v = mesh.add_vertex(p3(brep_.mesh.points[mv]));
                key[v] = it->second;
                handle.push_back(v);
            }
            return handle[it->second];
        };
        for (MeshFaceId t : brep_.face_mesh_faces[f]) {
            const auto& tri = brep_.mesh.triangles[t];
            VD a = vertex_of(tri[0]), b = vertex_of(tri[1]), c = vertex_of(tri[2]);
            if (mesh.add_face(a, b, c) == Mesh::null_face())
                throw InvalidInput("not a manifold patch at MF " + std::to_string(t.value));
        }

        // The TEs of the TF (a TE used twice, a seam, counts once).
        std::vector<EdgeId> edges;
        for (LoopId l : brep_.face_loops[f])
            for (const EdgeUse& u : brep_.loop_uses[l]) edges.push_back(u.edge);
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

        // Split the old TE edges at the new points; the chain of each TE as keys.
        std::vector<std::vector<std::uint32_t>> lists;
        std::set<std::pair<std::uint32_t, std::uint32_t>> constrained_pairs;
        for (EdgeId e : edges) {
            auto chain = brep_.edge_chain[e];
            const auto& smp = samples_[e.value];
            for (std::size_t k = 0; k + 1 < smp.size(); ++k)
                constrained_pairs.insert(std::minmax(smp[k].gid, smp[k + 1].gid));
            std::vector<std::uint32_t> list;
            std::size_t s = 0;
            for (std::size_t i = 0; i < chain.size(); ++i) {
                auto it = key_of_mv.find(chain[i].value);
                if (it == key_of_mv.end())
                    throw InvalidInput("TE " + std::to_string(e.value) + " is not on the patch");
                VD vi = handle[it->second];
                list.push_back(it->second);
                while (s < smp.size() && smp[s].seg < i) ++s;
                if (s < smp.size() && smp[s].seg == i && smp[s].u == 0) {
                    gid[vi] = smp[s].gid;
                    ++s;
                }
                if (i + 1 == chain.size()) break;
                std::size_t s_end = s;
                while (s_end < smp.size() && smp[s_end].seg == i) ++s_end;
                if (s_end == s) continue;
                VD vj = handle[key_of_mv.at(chain[i + 1].value)];
                auto [h, found] = CGAL::halfedge(vi, vj, mesh);
                if (!found) throw InvalidInput("TE " + std::to_string(e.value) + " segment is not a patch edge");
                for (; s < s_end; ++s) {
                    const Point& q = gpoints_[smp[s].gid];
                    HD hnew = CGAL::Euler::split_edge(h, mesh);  // source(h) -> m; h is now m -> vj
                    VD m = mesh.target(hnew);
                    mesh.point(m) = p3(q);
                    gid[m] = smp[s].gid;
                    key[m] = static_cast<std::uint32_t>(handle.size());
                    handle.push_back(m);
                    list.push_back(key[m]);
                    if (!mesh.is_border(hnew)) CGAL::Euler::split_face(hnew, mesh.next(h), mesh);
                    HD oh = mesh.opposite(h);
                    if (!mesh.is_border(oh)) CGAL::Euler::split_face(oh, mesh.next(mesh.opposite(hnew)), mesh);
                }
            }
            lists.push_back(std::move(list));
        }

        // Collapse every old TE vertex that is not a new point along its TE.
        for (auto& list : lists) {
            std::vector<char> alive(list.size(), 1);
            for (std::size_t i = 1; i + 1 < list.size(); ++i) {
                VD v = handle[list[i]];
                if (gid[v] != kNone) continue;
                std::size_t p = i - 1;
                while (!alive[p]) --p;
                std::size_t q = i + 1;
                std::array<VD, 2> cand = {handle[list[p]], handle[list[q]]};
                if (CGAL::squared_distance(mesh.point(v), mesh.point(cand[1])) <
                    CGAL::squared_distance(mesh.point(v), mesh.point(cand[0])))
                    std::swap(cand[0], cand[1]);
                int chosen = -1;
                HD ch;
                for (int pass = 0; pass < 2 && chosen < 0; ++pass)
                    for (int c = 0; c < 2 && chosen < 0; ++c) {
                        auto [h, found] = CGAL::halfedge(v, cand[c], mesh);
                        if (!found || !CGAL::Euler::does_satisfy_link_condition(mesh.edge(h), mesh)) continue;
                        if (pass == 0 && folds(mesh, v, cand[c])) continue;
                        chosen = c;
                        ch = h;
                    }
                if (chosen < 0)
                    throw InvalidInput("cannot collapse an old TE vertex onto the new TE chain");
                VD w = cand[chosen];
                P3 wp = mesh.point(w);
                std::uint32_t wg = gid[w], wk = key[w];
                VD s = CGAL::Euler::collapse_edge(mesh.edge(ch), mesh);
                mesh.point(s) = wp;
                gid[s] = wg;
                key[s] = wk;
                handle[wk] = s;
                alive[i] = 0;
            }
        }

        // Constraints: the edges between consecutive points of a new TE chain.
        auto ecm = mesh.add_property_map<ED, bool>("e:c", false).first;
        auto vcm = mesh.add_property_map<VD, bool>("v:c", false).first;
        auto mark = [&]() -> std::string {
            std::size_t found = 0;
            for (ED e : mesh.edges()) {
                std::uint32_t a = gid[mesh.vertex(e, 0)], b = gid[mesh.vertex(e, 1)];
                bool c = a != kNone && b != kNone && constrained_pairs.count(std::minmax(a, b));
                ecm[e] = c;
                found += c;
                if (!c && mesh.is_border(e)) return "a border edge is not on a new TE chain";
            }
            if (found != constrained_pairs.size()) return "a new TE chain edge is missing";
            for (VD v : mesh.vertices()) vcm[v] = gid[v] != kNone;
            return {};
        };
        if (std::string why = mark(); !why.empty()) throw InvalidInput(why);

        Mesh before = mesh;
        bool remeshed = false;
        try {
            PMP::isotropic_remeshing(mesh.faces(), sizes_.face_size[f], mesh,
                                     CGAL::parameters::number_of_iterations(options_.iterations)
                                         .edge_is_constrained_map(ecm)
                                         .vertex_is_constrained_map(vcm)
                                         .protect_constraints(true));
            if (!sizes_.point_size.empty()) {  // the constraints again: CGAL reuses removed edges' slots
                if (std::string why = mark(); !why.empty()) throw InvalidInput(why);
                refine_to_sizes(mesh, ecm, sized_patch(f));
            }
            std::string why = mark();
            for (VD v : mesh.vertices())
                if (gid[v] != kNone && mesh.point(v) != p3(gpoints_[gid[v]])) why = "a TE point moved";
            if (why.empty()) remeshed = true;
            else out.note = why;
        } catch (const std::exception& ex) {
            out.note = std::string("isotropic remeshing failed: ") + ex.what();
        }
        if (!remeshed) {
            mesh = std::move(before);
            gid = mesh.property_map<VD, std::uint32_t>("v:gid").first;
        }

        std::vector<std::uint32_t> ref(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), kNone);
        for (VD v : mesh.vertices()) {
            if (gid[v] != kNone) {
                ref[v.idx()] = gid[v];
            } else {
                ref[v.idx()] = kLocal | static_cast<std::uint32_t>(out.inner.size());
                const P3& p = mesh.point(v);
                out.inner.push_back({p.x(), p.y(), p.z()});
            }
        }
        for (FD t : mesh.faces()) {
            std::array<std::uint32_t, 3> tri{};
            int k = 0;
            for (VD v : CGAL::vertices_around_face(mesh.halfedge(t), mesh)) tri[k++] = ref[v.idx()];
            out.triangles.push_back(tri);
        }
    }

    // The old TF with the size wanted at each MV.
    SizedPatch sized_patch(FaceId f) const {
        SizedPatch out;
        for (MeshFaceId t : brep_.face_mesh_faces[f]) {
            const auto& tri = brep_.mesh.triangles[t];
            out.triangles.push_back({brep_.mesh.points[tri[0]], brep_.mesh.points[tri[1]], brep_.mesh.points[tri[2]]});
            out.sizes.push_back({sizes_.point_size[tri[0].value], sizes_.point_size[tri[1].value], sizes_.point_size[tri[2].value]});
        }
        return out;
    }

    // Would moving V onto W turn over a triangle around V (one not on the edge V-W)?
    static bool folds(const Mesh& mesh, VD v, VD w) {
        const P3& pw = mesh.point(w);
        for (HD h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
            if (mesh.is_border(h)) continue;
            VD a = mesh.source(h), b = mesh.target(mesh.next(h));  // triangle (a, v, b)
            if (a == w || b == w) continue;
            V3 n0 = CGAL::cross_product(mesh.point(v) - mesh.point(a), mesh.point(b) - mesh.point(a));
            V3 n1 = CGAL::cross_product(pw - mesh.point(a), mesh.point(b) - mesh.point(a));
            if (n0 * n1 <= 0) return true;
        }
        return false;
    }

    const Brep& brep_;
    const std::vector<std::vector<Sample>>& samples_;
    const std::vector<Point>& gpoints_;
    const SurfaceRemeshOptions& options_;
    const SurfaceSizes& sizes_;
};

}  // namespace

RemeshedSurface remesh_surface(const Brep& brep, const SurfaceRemeshOptions& options) {
    const bool given = !options.sizes.face_size.empty();
    if (!given && (!(options.size > 0) || !std::isfinite(options.size)))
        throw InvalidInput("surface remeshing: the size must be positive");
    const SurfaceSizes sizes = given ? options.sizes : uniform_sizes(brep, options.size);
    if (sizes.face_size.size() != brep.num_faces() || sizes.edge_size.size() != brep.num_edges() ||
        sizes.edge_cap.size() != brep.num_edges() || sizes.vertex_size.size() != brep.num_vertices())
        throw InvalidInput("surface remeshing: the sizes are not those of this BRep");
    auto bad = [](const auto& v) {
        return std::any_of(v.begin(), v.end(), [](double h) { return !(h > 0) || !std::isfinite(h); });
    };
    if (bad(sizes.face_size) || bad(sizes.edge_size) || bad(sizes.vertex_size) ||
        std::any_of(sizes.edge_cap.begin(), sizes.edge_cap.end(), [](double c) { return !(c > 0); }))
        throw InvalidInput("surface remeshing: every size must be positive and finite");
    if (!sizes.point_size.empty() && (sizes.point_size.size() != brep.mesh.num_vertices() || bad(sizes.point_size)))
        throw InvalidInput("surface remeshing: the point sizes are not one positive size per MV of this BRep");
    RemeshedSurface out;
    std::vector<Point> gpoints;

    // TVs first, by TV id.
    for (VertexId v : brep.vertex_ids()) {
        out.vertex_mesh_vertex.push_back(MeshVertexId(static_cast<std::uint32_t>(gpoints.size())));
        gpoints.push_back(brep.mesh.points[brep.vertex_mesh_vertex[v]]);
    }

    // 1. Every TE resampled once.
    std::vector<std::vector<Sample>> samples(brep.num_edges());
    for (EdgeId e : brep.edge_ids()) {
        auto chain = brep.edge_chain[e];
        const std::size_t m = chain.size() - 1;
        const bool cycle = chain.front() == chain.back();
        std::vector<double> s(m + 1, 0.0);
        for (std::size_t i = 0; i < m; ++i)
            s[i + 1] = s[i] + dist(brep.mesh.points[chain[i]], brep.mesh.points[chain[i + 1]]);
        const double L = s[m];
        const auto ends = brep.edge_ends[e];
        const std::vector<double> at =
            resample_positions(L, sizes.edge_size[e], sizes.vertex_size[ends[0]], sizes.vertex_size[ends[1]],
                               std::log(sizes.gradation), sizes.edge_cap[e], cycle ? 3 : 1);
        auto end_gid = [&](MeshVertexId mv) {
            VertexId tv = brep.mesh_vertex_vertex[mv];
            if (tv.valid()) return out.vertex_mesh_vertex[tv].value;
            gpoints.push_back(brep.mesh.points[mv]);  // a chain end that is not a TV: kept as well
            return static_cast<std::uint32_t>(gpoints.size() - 1);
        };
        auto& smp = samples[e.value];
        std::uint32_t g0 = end_gid(chain.front());
        smp.push_back({g0, 0, 0.0});
        std::size_t i = 0;
        for (double t : at) {
            while (i + 1 < m && s[i + 1] <= t) ++i;
            double len = s[i + 1] - s[i];
            double u = len > 0 ? (t - s[i]) / len : 0.0;
            const Point& a = brep.mesh.points[chain[i]];
            const Point& b = brep.mesh.points[chain[i + 1]];
            Sample x{static_cast<std::uint32_t>(gpoints.size()), static_cast<std::uint32_t>(i), u};
            Point q;
            if (u <= 1e-9) {
                x.u = 0;
                q = a;
            } else if (u >= 1 - 1e-9 && i + 1 < m) {
                x.seg = static_cast<std::uint32_t>(i + 1);
                x.u = 0;
                q = b;
            } else {
                for (int d = 0; d < 3; ++d) q[d] = a[d] + u * (b[d] - a[d]);
            }
            if (!smp.empty() && smp.back().seg == x.seg && smp.back().u == 0 && x.u == 0) continue;  // never twice
            gpoints.push_back(q);
            smp.push_back(x);
        }
        std::uint32_t g1 = cycle ? g0 : end_gid(chain.back());
        smp.push_back({g1, static_cast<std::uint32_t>(m), 0.0});
        for (const Sample& x : smp) out.edge_chain.push_item(MeshVertexId(x.gid));
        out.edge_chain.close_row();
    }

    // 2. Every TF remeshed inside its loops, on THREADS threads.
    const std::size_t nf = brep.num_faces();
    std::vector<PatchResult> results(nf);
    PatchRemesher remesher(brep, samples, gpoints, options, sizes);
    unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(nf, 1)));
    std::atomic<std::uint32_t> next{0};
    auto work = [&]() {
        for (std::uint32_t f; (f = next.fetch_add(1)) < nf;) results[f] = remesher.run(FaceId(f));
    };
    if (threads <= 1) {
        work();
    } else {
        std::vector<std::thread> pool;
        for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
        for (auto& t : pool) t.join();
    }

    // 3. One SurfaceMesh.
    for (FaceId f : brep.face_ids())
        if (!results[f.value].error.empty())
            throw InvalidInput("surface remeshing: TF " + std::to_string(f.value) + ": " + results[f.value].error);
    out.mesh.points.raw() = std::move(gpoints);
    out.mesh.tag_names = brep.mesh.tag_names;
    for (FaceId f : brep.face_ids()) {
        PatchResult& r = results[f.value];
        if (!r.note.empty())
            out.notes.push_back("TF " + std::to_string(f.value) + " kept its old triangles (boundary matched to the new TEs): " + r.note);
        const std::uint32_t base = static_cast<std::uint32_t>(out.mesh.points.size());
        for (const Point& p : r.inner) out.mesh.points.push_back(p);
        for (const auto& t : r.triangles) {
            std::array<MeshVertexId, 3> tri;
            for (int k = 0; k < 3; ++k) tri[k] = MeshVertexId(t[k] & kLocal ? base + (t[k] & ~kLocal) : t[k]);
            out.mesh.triangles.push_back(tri);
            out.triangle_face.push_back(f);
            out.mesh.surface_tag.push_back(brep.face_surface_tag[f]);
            out.mesh.triangle_regions.push_back(brep.face_regions[f]);
        }
        r = PatchResult{};
    }
    return out;
}

}  // namespace meshbrep
