// The BRep rebuilt on a remeshed surface with the old one's features, and checked to be the old
// one (resurface.hpp). O(#MF log #MF).
#include "meshbrep/resurface.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include "meshbrep/errors.hpp"
#include "meshbrep/plc.hpp"
#include "meshbrep/shell_checks.hpp"
#include "util/number_text.hpp"
#include "util/parallel.hpp"
#include "util/stopwatch.hpp"
#include "util/vec3.hpp"

namespace meshbrep {

namespace {

// How far the new surface is from the old one per TF, and each region's volume change against
// what boundaries that close allow (into OUT's face_distance .. region_change); throws
// InvalidInput naming the region whose volume moved by more.
void measure_distance(Resurfaced& out, const Brep& old, const SurfaceMesh& new_mesh, const IdVector<MeshFaceId, FaceId>& new_face,
                      const IdVector<RegionId, double>& new_volume, unsigned threads) {
    out.face_distance = face_distances(old, new_mesh, new_face, threads);
    for (FaceId f : old.face_ids()) {
        if (out.face_distance[f.value].hausdorff() > out.max_distance || !out.max_distance_face.valid())
            out.max_distance = out.face_distance[f.value].hausdorff(), out.max_distance_face = f;
    }
    // A boundary that moves by at most d sweeps at most d x its area, up to the growth of the area
    // of the offset surfaces, (1 + d k)^2 for curvature k; a chord of length H on a curve of radius
    // 1/k is d = H^2 k / 8 from it, so d k = 8 (d / H)^2: the factor 2 covers d up to H / 3, and
    // the larger of the two areas is used. The rounding of the two volume sums (some 1e-15 of them)
    // is far inside it.
    std::vector<double> bound(new_volume.size(), 0.0);
    for (FaceId f : old.face_ids()) {
        const FaceDistance& d = out.face_distance[f.value];
        const double swept = 2 * d.hausdorff() * std::max(d.old_area, d.new_area);
        for (RegionId r : {old.face_regions[f].front, old.face_regions[f].back})
            if (r.valid() && r.value < bound.size()) bound[r.value] += swept;
    }
    for (RegionId r : new_volume.ids()) {
        const double was_volume = old.region_volume.size() > r.value ? old.region_volume[r] : 0.0;
        out.region_volume_change.push_back(was_volume != 0 ? new_volume[r] / was_volume - 1 : 0.0);
        const double tol = bound[r.value] + 1e-12 * std::abs(was_volume);
        out.region_change.push_back({was_volume, new_volume[r], tol});
        if (!(std::abs(new_volume[r] - was_volume) <= tol))
            throw InvalidInput("TR " + std::to_string(r.value) + " (tag " + fmt(region_attribute(old, r)) +
                               "): surface remeshing changed its volume from " + fmt(was_volume) + " to " +
                               fmt(new_volume[r]) + ", more than its boundary's distance allows (" + fmt(tol) + ")");
    }
}

}  // namespace

Resurfaced rebuild_on_surface(const RemeshedSurface& s, const Brep& old, const ExtractOptions& options, bool defer_distance) {
    SurfaceMesh mesh = s.mesh;
    SurfaceFeatures& f = mesh.features;
    f.source = "the BRep before surface remeshing";
    f.face.resize(mesh.num_triangles());
    for (MeshFaceId t : mesh.triangle_ids()) f.face[t] = s.triangle_face[t].value;
    for (EdgeId e : s.edge_chain.ids()) {
        const auto chain = s.edge_chain[e];
        for (std::size_t i = 0; i + 1 < chain.size(); ++i)
            f.curve_edges.push_back({std::min(chain[i], chain[i + 1]), std::max(chain[i], chain[i + 1])});
    }
    std::sort(f.curve_edges.begin(), f.curve_edges.end());
    f.curve_edges.erase(std::unique(f.curve_edges.begin(), f.curve_edges.end()), f.curve_edges.end());
    for (MeshVertexId v : s.vertex_mesh_vertex) f.corners.push_back(v);
    std::sort(f.corners.begin(), f.corners.end());
    f.corners.erase(std::unique(f.corners.begin(), f.corners.end()), f.corners.end());

    Resurfaced out;
    out.result = extract_surface(mesh, options);
    Brep& b = out.result.brep;
    if (!out.result.verify.ok())
        throw InvalidInput("the BRep on the remeshed surface fails verification: " + out.result.verify.problems.front());
    const Summary was = summary(old), is = summary(b);
    if (!(was == is))
        throw InvalidInput("the remeshed surface has " + std::to_string(is.tv) + " TV, " + std::to_string(is.te) + " TE, " +
                           std::to_string(is.tf) + " TF, " + std::to_string(is.ts) + " TS, " + std::to_string(is.tr) +
                           " TR where the BRep has " + std::to_string(was.tv) + ", " + std::to_string(was.te) + ", " +
                           std::to_string(was.tf) + ", " + std::to_string(was.ts) + ", " + std::to_string(was.tr));
    // Each new TF lies on one old TF, one to one, with the same regions and surface tag.
    out.old_face.resize(b.num_faces());
    std::vector<std::uint8_t> taken(old.num_faces(), 0);
    for (FaceId t : b.face_ids()) {
        const FaceId o = s.triangle_face[b.face_mesh_faces[t][0]];
        if (taken[o.value]++) throw InvalidInput("the remeshed surface splits TF " + std::to_string(o.value));
        out.old_face[t] = o;
        if (!(b.face_regions[t] == old.face_regions[o]))
            throw InvalidInput("TF " + std::to_string(o.value) + " separates other regions after surface remeshing");
        const Tag was_tag = o.value < old.face_surface_tag.size() ? old.face_surface_tag[o] : kNoTag;
        if (b.face_surface_tag[t] != was_tag)
            throw InvalidInput("TF " + std::to_string(o.value) + " lost its surface tag in surface remeshing");
    }
    // The regions keep their tags (the region ids follow the sides copied from the old TFs).
    if (b.num_regions() != old.num_regions()) throw InvalidInput("surface remeshing changed the region count");
    b.region_tag = old.region_tag;
    b.region_volume.resize(b.num_regions());
    for (RegionId r : b.region_ids()) b.region_volume[r] = region_volume_from_shells(b, r);
    if (defer_distance) {
        // The distance and the volume bounds later, on copies (the old BRep is usually gone by the
        // time they are measured: DeferredDistance).
        auto state = std::make_shared<DeferredDistance>();
        state->threads = options.threads;
        state->measure = [old_copy = old, mesh = s.mesh, face = s.triangle_face, volumes = b.region_volume](
                             Resurfaced& into, unsigned threads) {
            measure_distance(into, old_copy, mesh, face, volumes, threads);
        };
        out.deferred = std::move(state);
    } else {
        measure_distance(out, old, s.mesh, s.triangle_face, b.region_volume, options.threads);
    }
    return out;
}

std::string add_region_volumes(const Brep& brep, const SurfaceSizingOptions& options, PlcOptions& plc) {
    if (plc.max_volume > 0) return "volume: no bound from the sizes (--max-volume given)";
    const auto size = region_sizes(brep, options);
    std::map<Tag, double> by_tag;  // one bound per tag (region_sizes is per tag)
    for (RegionId r : brep.region_ids()) by_tag[Tag(region_attribute(brep, r))] = size[r];
    std::string line = "volume: maximum tet volume from each region's size, H^3 / (6 sqrt 2):";
    std::size_t listed = 0;
    for (const auto& [tag, h] : by_tag) {
        const bool user = std::any_of(plc.region_max_volume.begin(), plc.region_max_volume.end(),
                                      [t = tag](const auto& tv) { return tv.first == t; });
        if (++listed <= 12)
            line += (listed > 1 ? ", tag " : " tag ") + std::to_string(tag) + " " +
                    (user ? "--region-max-volume" : fmt(regular_tet_volume(h)) + " (H " + fmt(h) + ")");
        if (!user) plc.region_max_volume.push_back({tag, regular_tet_volume(h)});
    }
    if (listed > 12) line += ", ... (" + std::to_string(listed) + " tags)";
    return line;
}

std::string apply_size_field(const std::string& input, const VolumeMesh& vm, const std::string& name,
                             const IdVector<MeshVertexId, MeshVertexId>& mesh_vertex_node,
                             SurfaceSizingOptions& options, PlcOptions& plc) {
    const auto it = vm.node_fields.find(name);
    if (it == vm.node_fields.end()) {
        std::string have;
        for (const auto& [n, f] : vm.node_fields) have += (have.empty() ? "" : ", ") + n;
        throw InvalidInput(input + ": --size-field " + name + ": no node field of that name (the file has " +
                           (have.empty() ? std::string("none") : have) + ")");
    }
    const MeshField& f = it->second;
    if (f.components != 1)
        throw InvalidInput(input + ": --size-field " + name + ": has " + std::to_string(f.components) +
                           " components, a size needs 1");
    for (std::size_t v = 0; v < f.values.size(); ++v)
        if (!(f.values[v] > 0 && std::isfinite(f.values[v])))
            throw InvalidInput(input + ": --size-field " + name + ": the node at index " + std::to_string(v) + " (0-based, in the order read) has " +
                               (std::isnan(f.values[v]) ? std::string("no value") : "the value " + fmt(f.values[v])) +
                               ", a size must be positive and finite");
    options.vertex_size.assign(mesh_vertex_node.size(), std::numeric_limits<double>::quiet_NaN());
    double lo = INFINITY, hi = 0;
    for (std::size_t mv = 0; mv < mesh_vertex_node.size(); ++mv) {
        const MeshVertexId node = mesh_vertex_node.raw()[mv];
        if (!node.valid() || node.value >= f.values.size()) continue;
        options.vertex_size[mv] = f.values[node.value];
    }
    for (double v : f.values) lo = std::min(lo, v), hi = std::max(hi, v);
    std::string line = "size field: " + name + " from " + fmt(lo) + " to " + fmt(hi);
    bool all_tets = vm.num_cells() > 0;
    for (CellId c : vm.cell_ids()) all_tets = all_tets && vm.cell_type[c] == CellType::tet;
    if (!all_tets) return line + "; on the surface only (TetGen's background sizes need a tet input)";
    auto bg = std::make_shared<BackgroundSizes>();
    bg->points = vm.points.raw();
    bg->size = f.values;
    bg->tets.reserve(vm.num_cells());
    for (CellId c : vm.cell_ids()) {
        const auto n = vm.cell_nodes[c];
        bg->tets.push_back({n[0].value, n[1].value, n[2].value, n[3].value});
    }
    plc.background = std::move(bg);
    return line + "; inside interpolated by TetGen from the input's " + std::to_string(vm.num_cells()) + " tets (-m)";
}

Resurfaced resurface(const Brep& brep, double size, const ExtractOptions& options) {
    SurfaceSizingOptions sizing;
    sizing.size = size;
    return resurface(brep, sizing, options);
}

Resurfaced resurface(const Brep& brep, SurfaceSizingOptions sizing, const ExtractOptions& options, bool keep_volumes,
                     bool defer_distance) {
    if (!(sizing.size > 0)) sizing.size = median_edge_length(brep);
    if (const std::string problem = surface_sizing_problem(brep, sizing); !problem.empty()) throw InvalidInput(problem);
    SurfaceSizes sizes = surface_sizes(brep, sizing);
    RemeshedSurface rs = remesh_surface(brep, {.size = sizing.size, .sizes = sizes, .threads = options.threads});
    VolumeKeeping kept;
    if (keep_volumes) kept = keep_region_volumes(rs, brep, sizes);
    Resurfaced out = rebuild_on_surface(rs, brep, options, defer_distance);
    out.volumes = std::move(kept);
    out.sizes = std::move(sizes);
    const double h = sizing.size;
    out.size = h;
    out.old_triangles = brep.mesh.num_triangles();
    out.notes = rs.notes;
    return out;
}

DeferredDistance::~DeferredDistance() {
    if (thread.joinable()) thread.join();
}

void DeferredDistance::start() {
    if (done || thread.joinable()) return;
    // Beside other work (TetGen's child): one core less. The result does not depend on it.
    const unsigned all = detail::thread_count(threads);
    thread = std::thread([this, all] { measure_timed(all > 1 ? all - 1 : 1); });
}

void DeferredDistance::run() {
    if (thread.joinable()) thread.join();
    else if (!done) measure_timed(threads);
    done = true;
}

void DeferredDistance::measure_timed(unsigned with_threads) {
    const Stopwatch watch;
    try {
        measure(result, with_threads);
    } catch (...) {
        error = std::current_exception();
    }
    seconds = watch.seconds();
}

void finish_distance(Resurfaced& re) {
    if (!re.deferred) return;
    const std::shared_ptr<DeferredDistance> state = std::move(re.deferred);
    re.distance_beside = state->thread.joinable();
    state->run();
    re.distance_seconds = state->seconds;
    if (state->error) std::rethrow_exception(state->error);
    Resurfaced& r = state->result;
    re.face_distance = std::move(r.face_distance);
    re.max_distance = r.max_distance;
    re.max_distance_face = r.max_distance_face;
    re.region_volume_change = std::move(r.region_volume_change);
    re.region_change = std::move(r.region_change);
}

double surface_size(const std::string& size) {
    if (size.empty() || size == "auto") return 0;
    std::size_t used = 0;
    double h = 0;
    try {
        h = std::stod(size, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != size.size() || !(h > 0) || !std::isfinite(h))
        throw InvalidInput("--size: must be a length > 0 or auto, got '" + size + "'");
    return h;
}

std::string surface_mode(const std::string& surface, bool refine_surface, const std::string& size) {
    if (!surface.empty() && surface != "keep" && surface != "remesh" && surface != "refine")
        throw InvalidInput("--surface: must be keep, remesh or refine, got '" + surface + "'");
    const std::string mode = surface.empty() ? (refine_surface ? "refine" : size.empty() ? "keep" : "remesh") : surface;
    if (refine_surface && mode != "refine") throw InvalidInput("--refine-surface: contradicts --surface " + mode);
    if (mode == "remesh" && size.empty()) throw InvalidInput("--surface remesh: needs --size H (or auto)");
    surface_size(size);
    return mode;
}

double median_edge_length(const Brep& brep) {
    std::vector<double> len;
    len.reserve(brep.mesh_edges.size());
    for (MeshEdgeId e : brep.mesh_edges.ends.ids()) {
        const auto& ends = brep.mesh_edges.ends[e];
        len.push_back(norm(sub(brep.mesh.points[ends[0]], brep.mesh.points[ends[1]])));
    }
    if (len.empty()) return 0;
    std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
    return len[len.size() / 2];
}

}  // namespace meshbrep
