// The extraction pipeline (DESIGN.md data flow): weld or boundary extraction, mesh edges, orient
// (§3), TF (§4), TE/TV (§5), TL (§6), shells and regions (§7), verify (§9), each stage timed.
#include "meshbrep/extract.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "meshbrep/boundary.hpp"
#include "meshbrep/edges.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/faces.hpp"
#include "meshbrep/loops.hpp"
#include "meshbrep/orient.hpp"
#include "meshbrep/regions.hpp"
#include "meshbrep/shell_checks.hpp"
#include "meshbrep/surface_shells.hpp"
#include "util/parallel.hpp"
#include "meshbrep/features.hpp"
#include "util/stopwatch.hpp"

namespace meshbrep {

namespace {

// Appends each stage's wall time to TIMINGS as the stage ends.
class StageTimer {
public:
    explicit StageTimer(std::vector<StageTime>& timings) : timings_(timings) {}
    void lap(const char* stage) { timings_.push_back({stage, watch_.lap()}); }

private:
    std::vector<StageTime>& timings_;
    Stopwatch watch_;
};

// OPTIONS checked, with the thread count resolved (0: every hardware thread), once per call.
ExtractOptions checked(const ExtractOptions& options) {
    const ExtractOptions& o = options;
    if (!(o.crease_deg >= 0 && o.crease_deg <= 180)) throw InvalidInput("crease angle must be in 0..180 degrees");
    if (!(o.corner_deg >= 0 && o.corner_deg <= 180)) throw InvalidInput("corner angle must be in 0..180 degrees");
    if (o.threads > 1024) throw InvalidInput("thread count " + std::to_string(o.threads) + " is more than 1024");
    ExtractOptions out = options;
    out.threads = detail::thread_count(options.threads);
    return out;
}

void check_mesh(const SurfaceMesh& mesh) {
    for (MeshVertexId v : mesh.vertex_ids())
        for (double c : mesh.points[v])
            if (!std::isfinite(c)) throw InvalidInput("vertex " + std::to_string(v.value) + " has a non-finite coordinate");
    const std::size_t nf = mesh.num_triangles();
    if (!mesh.triangle_regions.empty() && mesh.triangle_regions.size() != nf)
        throw InvalidInput("sides given for " + std::to_string(mesh.triangle_regions.size()) + " of " +
                           std::to_string(nf) + " triangles");
    if (!mesh.surface_tag.empty() && mesh.surface_tag.size() != nf)
        throw InvalidInput("surface tags given for " + std::to_string(mesh.surface_tag.size()) + " of " + std::to_string(nf) + " triangles");
    const SurfaceFeatures& f = mesh.features;
    if (f.empty()) return;
    if (f.face.size() != nf)
        throw InvalidInput("feature faces given for " + std::to_string(f.face.size()) + " of " + std::to_string(nf) + " triangles");
    const std::size_t nv = mesh.num_vertices();
    for (const auto& e : f.curve_edges)
        if (e[0].value >= nv || e[1].value >= nv || !(e[0] < e[1]))
            throw InvalidInput("a feature curve edge names vertices " + std::to_string(e[0].value) + ", " +
                               std::to_string(e[1].value) + " (of " + std::to_string(nv) + ", smaller first)");
    for (MeshVertexId v : f.corners)
        if (v.value >= nv) throw InvalidInput("a feature vertex names vertex " + std::to_string(v.value) + " of " + std::to_string(nv));
    if (!std::is_sorted(f.curve_edges.begin(), f.curve_edges.end()) || !std::is_sorted(f.corners.begin(), f.corners.end()))
        throw InvalidInput("feature curve edges and vertices must be sorted");
}

// Everything after welding / boundary extraction; OPTIONS are checked() ones. REGION_TAG and REGION_VOLUME: per TR when the
// sides are known (null: derive the TR count from the sides, without tags or volumes).
ExtractResult run(SurfaceMesh mesh, const ExtractOptions& options, const IdVector<RegionId, Tag>* region_tag,
                  const IdVector<RegionId, double>* region_volume, ExtractResult result) {
    check_mesh(mesh);
    const unsigned threads = options.threads;
    Brep& brep = result.brep;
    brep.mesh = std::move(mesh);
    if (!brep.mesh.features.empty()) result.features = brep.mesh.features.source;
    StageTimer clock(result.timings);

    // which way each MF runs each of its MEs: for orient and faces, which read it instead of the
    // triangles; dropped after them (verify reads the triangles themselves)
    EdgeDirections directions;
    brep.mesh_edges = build_mesh_edges(brep.mesh, threads, &directions);
    clock.lap("adjacency");

    const bool sides = brep.mesh.has_triangle_regions();
    const OrientResult orient = sides ? check_orientation(brep.mesh, brep.mesh_edges)
                                      : orient_triangulation(brep.mesh, brep.mesh_edges, &directions);
    brep.orientable = orient.orientable();
    clock.lap("orient");
    if (orient.flipped)
        result.notes.push_back("orientation: " + std::to_string(orient.flipped) + " of " +
                               std::to_string(brep.mesh.num_triangles()) + " triangles reversed to agree with their neighbours");
    if (orient.non_orientable_through_crossings)
        result.notes.push_back("orientation: " + std::to_string(orient.non_orientable_through_crossings) +
                               " surfaces are not orientable through the sheets crossing at their non-manifold edges "
                               "(each of their pieces is)");
    if (orient.non_orientable_pieces)
        result.notes.push_back("orientation: " + std::to_string(orient.non_orientable_pieces) + " of " +
                               std::to_string(orient.pieces) + " surface pieces are not orientable" +
                               (sides ? " as given (neighbouring triangles disagree)"
                                      : "; TEs are forced where oriented neighbours disagree"));

    make_faces(brep, {.threads = threads, .crease_deg = options.crease_deg}, &directions);
    EdgeDirections().swap(directions);
    clock.lap("faces");
    make_edges(brep, {.corner_deg = options.corner_deg});
    clock.lap("edges");
    make_loops(brep);
    clock.lap("loops");

    // Shells and regions write only their own tables (and face_regions): the first half of the
    // verification, which reads none of them, runs beside them on a second thread. The same split
    // verifier on one thread, so the report is the same for any thread count.
    auto regions = [&] {
        if (sides) {
            IdVector<RegionId, Tag> tags;
            IdVector<RegionId, double> volumes;
            if (region_tag && region_volume) {
                tags = *region_tag;
                volumes = *region_volume;
            } else {
                std::uint32_t n = 0;
                for (const RegionPair& p : brep.mesh.triangle_regions) {
                    if (p.front.valid()) n = std::max(n, p.front.value + 1);
                    if (p.back.valid()) n = std::max(n, p.back.value + 1);
                }
                tags.resize(n, kNoTag);
                volumes.resize(n, 0.0);
            }
            make_regions_known(brep, tags, volumes);
        } else {
            SurfaceRegionsReport shells = make_regions_from_surface_reported(brep, {.group_levels = options.group_levels});
            for (const std::string& n : shells.notes) result.notes.push_back("shells: " + n);
        }
    };
    SplitVerifier verifier;
    if (threads > 1) {
        detail::run_both(threads, regions, [&] { verifier.complex(brep); });
        clock.lap("regions");  // with the first half of verify beside it
    } else {
        regions();
        clock.lap("regions");
        verifier.complex(brep);
    }
    result.verify = verifier.finish(brep);
    clock.lap("verify");
    return result;
}

// Runs CHECK (one of the check_conservation overloads, into result.verify), times it and adds the
// ledger to the notes.
template <class Check>
void conserve(ExtractResult& result, Check check) {
    const Stopwatch watch;
    result.conservation = check();
    result.timings.push_back({"balance", watch.seconds()});
    for (std::string& line : conservation_lines(result.conservation)) result.notes.push_back(std::move(line));
}

}  // namespace

ExtractResult extract_surface(const SurfaceMesh& mesh, const ExtractOptions& options) {
    ExtractResult result;
    if (options.order == TriangleOrder::morton)
        result.notes.push_back("order: Morton order is for polygon input; a surface mesh keeps its triangles' order");
    result = run(mesh, checked(options), nullptr, nullptr, std::move(result));
    conserve(result, [&] { return check_conservation(mesh, result.brep, result.verify); });
    return result;
}

namespace {

// The soup path; OWNED (SOUP itself, or null) has its points emptied once they are welded, and its
// polygon table and tags after the weld: the rest of the pipeline needs only the polygons' sizes
// (conservation), and for a large STL the unwelded corners are a large part of the peak memory.
ExtractResult soup_path(const PolygonSoup& soup, PolygonSoup* owned, const ExtractOptions& given) {
    const ExtractOptions options = checked(given);
    ExtractResult result;
    // Morton order: the weld and every stage after it take the polygons in that order; the weld
    // reports them, and triangle_polygon maps to them, by their input ids.
    std::vector<PolygonId> order;
    result.order = polygon_order(options.order);
    if (result.order == TriangleOrder::morton) {
        const Stopwatch watch;
        order = morton_polygon_order(soup);  // validates the soup: errors name the input's corners
        result.timings.push_back({"order", watch.seconds()});
    }
    const Stopwatch watch;
    WeldOptions weld = options.weld;
    weld.threads = options.threads;
    SoupResult welded = order.empty() ? (owned ? surface_from_soup(std::move(*owned), weld) : surface_from_soup(soup, weld))
                        : owned     ? surface_from_soup(std::move(*owned), weld, order)
                                    : surface_from_soup(soup, weld, order);
    std::vector<PolygonId>().swap(order);
    result.timings.push_back({"weld", watch.seconds()});
    const SoupReport& r = welded.report;
    if (welded.mesh.num_triangles() == 0 && r.degenerate_dropped)
        throw InvalidInput((options.input_name.empty() ? std::string() : options.input_name + ": ") +
                           "nothing left after dropping " + std::to_string(r.degenerate_dropped) +
                           " degenerate triangles (zero area or repeated vertex)");
    if (r.welded_points)
        result.notes.push_back("weld: " + std::to_string(r.welded_points) + " of " + std::to_string(r.input_points) +
                               " points merged with coincident ones");
    if (r.degenerate_dropped)
        result.notes.push_back("weld: " + std::to_string(r.degenerate_dropped) + " degenerate triangles dropped (zero area or repeated vertex)");
    if (r.duplicate_merged)
        result.notes.push_back("weld: " + std::to_string(r.duplicate_merged) + " duplicate triangles merged");
    if (r.unused_points)
        result.notes.push_back("weld: " + std::to_string(r.unused_points) + " points used by no triangle removed");
    if (r.nonsimple_polygons) {
        std::string ids;
        for (std::size_t i = 0; i < r.nonsimple_polygon_ids.size() && i < 10; ++i)
            ids += (i ? ", " : "") + std::to_string(r.nonsimple_polygon_ids[i].value);
        result.notes.push_back("weld: " + std::to_string(r.nonsimple_polygons) + " polygons are not simple in their plane "
                               "and were triangulated as a fan from their first corner: polygons " + ids +
                               (r.nonsimple_polygons > 10 ? ", ..." : ""));
    }
    // The balance needs only the polygons' sizes: an owned soup's polygon table goes too (for an
    // STL a sizeable part of the peak memory), before the stages that follow allocate their tables.
    const PolygonSizes polygon_sizes(soup);
    if (owned) {
        owned->polygons = {};
        owned->polygon_tag = {};
    }
    result = run(std::move(welded.mesh), options, nullptr, nullptr, std::move(result));
    conserve(result, [&] { return check_conservation(polygon_sizes, r, welded.triangle_polygon, result.brep, result.verify); });
    result.triangle_polygon = std::move(welded.triangle_polygon);
    return result;
}

}  // namespace

ExtractResult extract_soup(const PolygonSoup& soup, const ExtractOptions& options) {
    return soup_path(soup, nullptr, options);
}

ExtractResult extract_soup(PolygonSoup&& soup, const ExtractOptions& options) {
    return soup_path(soup, &soup, options);
}

ExtractResult extract_volume(const VolumeMesh& mesh, const ExtractOptions& given) {
    const ExtractOptions options = checked(given);
    ExtractResult result;
    const Stopwatch watch;
    VolumeBoundary boundary = extract_boundary(mesh, options.threads);
    result.timings.push_back({"boundary", watch.seconds()});
    for (const auto& note : boundary.report.notes) result.notes.push_back("boundary: " + note);
    if (options.order == TriangleOrder::morton)
        result.notes.push_back("order: Morton order is for polygon input; a volume mesh's boundary keeps its cells' order");
    if (!mesh.features.empty()) {
        std::string note;
        boundary.surface.features =
            classify_surface(mesh.features, boundary.surface, boundary.surface_node, options.input_name, note);
        if (!note.empty()) result.notes.push_back("features: " + note);
    }
    IdVector<CellId, RegionId> cell_region = std::move(boundary.cell_region);
    IdVector<MeshVertexId, MeshVertexId> surface_node = std::move(boundary.surface_node);
    result = run(std::move(boundary.surface), options, &boundary.region_tag, &boundary.region_volume, std::move(result));
    result.cell_region = std::move(cell_region);
    result.mesh_vertex_node = std::move(surface_node);
    // cross-check: each region's volume from its cells against the one its shells enclose
    for (RegionId r : result.brep.region_ids()) {
        const double cells = result.brep.region_volume[r];
        const double shells = region_volume_from_shells(result.brep, r);
        if (std::abs(cells - shells) > 1e-9 * std::max(std::abs(cells), std::abs(shells)))
            result.notes.push_back("regions: TR " + std::to_string(r.value) + " has volume " + std::to_string(cells) +
                                   " from its cells but its shells enclose " + std::to_string(shells) +
                                   " (overlapping or tangled cells?)");
    }
    conserve(result, [&] { return check_conservation(mesh, boundary.report, result.cell_region, result.brep, result.verify); });
    return result;
}

}  // namespace meshbrep
