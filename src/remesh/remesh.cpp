// remesh: BRep -> PLC -> checks -> TetGen -> tet mesh with region tags and TF markers, then the
// verification of DESIGN.md (positive tets, region volumes, TF coverage, interface sides,
// conformity) and quality figures. Around TetGen: O(#tets) (faces bucketed by their smallest corner,
// grouped by a small hash table per bucket), plus O(#MF log #MF) for the boundary-kept comparison.
#include "meshbrep/remesh.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <span>
#include <sstream>
#include <thread>

#include <sys/syscall.h>
#include <unistd.h>

#include "util/stopwatch.hpp"
#include "remesh/improve.hpp"
#include "remesh/tet_quality.hpp"
#include "remesh/tetgen_run.hpp"
#include "util/huge_pages.hpp"
#include "util/small_sort.hpp"
#include "meshbrep/errors.hpp"
#include "util/number_text.hpp"
#include "util/vec3.hpp"

namespace meshbrep {
namespace {

bool valid_switch_chars(const std::string& s) {
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '/' || c == '-' || c == '+'))
            return false;
    return true;
}

double cos_of(double scos) { return std::copysign(std::sqrt(std::abs(scos)), scos); }

double degrees_of(double cosv) { return std::acos(std::clamp(cosv, -1.0, 1.0)) * 180.0 / M_PI; }

}  // namespace

std::string remesh_switches(const Plc& plc, const RemeshOptions& options) {
    std::string s = "pzQA";
    // Refining, TetGen would merge adjacent facets of one marker that are nearly coplanar and
    // retriangulate them, which moves a curved TF (and the volumes it bounds) off the BRep: M keeps
    // every facet, so the boundary triangles are only ever split.
    if (!options.refine_surface) s += "Y";
    else s += "M";
    // Appended piecewise: `"q" + fmt(...)` trips GCC 12's false -Wrestrict (bug 105329).
    if (options.quality > 0) s.append("q").append(fmt(options.quality));
    // A size over the volume (TetGen -m with the background mesh); TetGen refines toward it only
    // under a quality bound, so without one its default (radius-edge 2.0).
    if (plc.background) s.append(options.quality > 0 ? "m" : "qm");
    if (plc.max_volume > 0) s.append("a").append(fmt(plc.max_volume));
    if (plc.has_region_max_volume()) s += "a";
    s += options.tetgen;
    return s;
}

namespace {

// A number in a file ("MemAvailable:  123 kB" after `key`, or the whole file when key is empty);
// 0 when there is none.
std::uint64_t number_in_file(const char* path, const std::string& key) {
    std::FILE* f = std::fopen(path, "r");
    if (!f) return 0;
    char line[256];
    std::uint64_t v = 0;
    while (std::fgets(line, sizeof line, f)) {
        if (!key.empty() && std::strncmp(line, key.c_str(), key.size()) != 0) continue;
        char* end = nullptr;
        const unsigned long long x = std::strtoull(line + key.size(), &end, 10);
        if (end != line + key.size()) v = x;
        break;
    }
    std::fclose(f);
    return v;
}

// The memory this process may still take: MemAvailable (else the physical memory), and no more
// than its control group (cgroup v2) has left.
std::uint64_t available_memory() {
    std::uint64_t avail = number_in_file("/proc/meminfo", "MemAvailable:") << 10;
    if (avail == 0) {
        const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
        if (pages > 0 && page > 0) avail = std::uint64_t(pages) * std::uint64_t(page);
    }
    const std::uint64_t cg_max = number_in_file("/sys/fs/cgroup/memory.max", ""),
                        cg_used = number_in_file("/sys/fs/cgroup/memory.current", "");
    if (cg_max > 0) avail = std::min(avail, cg_max > cg_used ? cg_max - cg_used : 0);
    return avail;
}

}  // namespace

std::size_t default_max_tets() {
    const std::uint64_t n = available_memory() / 2 / kTetgenBytesPerTet;
    return std::size_t(std::clamp<std::uint64_t>(n, 1000, std::uint64_t(1) << 31));
}

std::uint64_t tetgen_memory_budget(std::size_t max_tets, std::size_t facets) {
    const double bytes = (double(max_tets) + double(facets)) * double(kTetgenBytesPerTet) + double(kTetgenBaseBytes);
    return bytes >= 1.8e19 ? UINT64_MAX : std::uint64_t(bytes);
}

std::string remesh_options_problem(const RemeshOptions& options) {
    // Raw TetGen switches: a safe charset, and none that changes what TetGen reads or returns
    // (refine an existing mesh, read files, renumber from 1, drop the output mapped back to TRs and TFs).
    if (!valid_switch_chars(options.tetgen))
        return "--tetgen: switches may hold letters, digits and . / - + only: '" + options.tetgen + "'";
    for (char c : options.tetgen)
        if (std::string("rwcdonNEFIgGkz").find(c) != std::string::npos)
            return std::string("--tetgen: switch '") + c + "' is not supported by remesh";
    // TetGen's radius-edge bound does not terminate reliably below about 1.0 (its manual: the
    // bound should be >= 1.0; at 0.5 it ran for minutes and took tens of GB).
    if (!(options.quality == 0 || (options.quality >= 1.0 && std::isfinite(options.quality))))
        return "--quality: the radius-edge bound must be 0 (none) or at least 1.0 (TetGen does not terminate "
               "reliably below), got " + fmt(options.quality);
    // A tet's smallest dihedral angle is at most the regular tet's 70.5 degrees; bounds near it are
    // out of reach, 60 is already far beyond what any mesher guarantees.
    if (!(options.min_dihedral >= 0 && options.min_dihedral <= 60))
        return "--min-dihedral: the bound must be an angle from 0 (none) to 60 degrees, got " + fmt(options.min_dihedral);
    if (!(options.plc.max_volume >= 0 && std::isfinite(options.plc.max_volume)))
        return "--max-volume: the maximum tet volume must be positive and finite (0: none), got " +
               fmt(options.plc.max_volume);
    for (const auto& [tag, v] : options.plc.region_max_volume)
        if (!(v > 0 && std::isfinite(v)))
            return "--region-max-volume: the maximum tet volume of tag " + std::to_string(tag) +
                   " must be positive and finite, got " + fmt(v);
    return "";
}

namespace {

void check_options(const RemeshOptions& options) {
    if (std::string problem = remesh_options_problem(options); !problem.empty()) throw InvalidInput(problem);
}

std::string gigabytes(std::uint64_t bytes) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2g GB", double(bytes) / double(std::uint64_t(1) << 30));
    return b;
}

// "--max-tets N" as the messages name the limit (the default says where it comes from).
std::string max_tets_option(const RemeshOptions& options, std::size_t max_tets) {
    return "--max-tets " + std::to_string(max_tets) + (options.max_tets ? "" : " (the default: half the available memory)");
}

// The fewest tets the output can have: each region's volume over its maximum tet volume (no tet is
// larger), and a quarter of the facets (each is a face of a tet). O(#MF).
std::size_t fewest_tets(const Brep& brep, const Plc& plc) {
    double volume_bound = 0;
    if (plc.max_volume > 0 || plc.has_region_max_volume()) {
        const auto vol = region_volumes_from_surface(brep);
        for (const auto& r : plc.regions) {
            double a = r.max_volume > 0 ? r.max_volume : plc.max_volume;
            if (r.max_volume > 0 && plc.max_volume > 0) a = std::min(a, plc.max_volume);
            if (a > 0) volume_bound += std::abs(vol[r.region]) / a;
        }
    }
    const double facets = std::ceil(double(plc.facets.size()) / 4);
    const double n = std::max(std::ceil(volume_bound * (1 - 1e-12)), facets);  // not 99999.99...
    return n >= 1e18 ? std::size_t(1e18) : std::size_t(n);
}

// Regions from a surface alone (sides found by containment) with no input tag and no side to the
// outside: perhaps a void the surface encloses, which TetGen would fill. Named in a note per region.
void note_enclosed_untagged(const Brep& brep, const Plc& plc, std::vector<std::string>& notes) {
    if (brep.mesh.has_triangle_regions()) return;
    for (const auto& pr : plc.regions) {
        const RegionId r = pr.region;
        if (r.value < brep.region_tag.size() && brep.region_tag[r] != kNoTag) continue;
        std::vector<RegionId> around;
        bool enclosed = brep.region_shells.row_size(r) > 0;
        for (ShellId sh : brep.region_shells[r])
            for (const FaceUse& use : brep.shell_uses[sh]) {
                const RegionPair rp = brep.face_regions[use.face];
                const RegionId other = rp.front == r ? rp.back : rp.front;
                if (!other.valid()) enclosed = false;
                else if (other != r && std::find(around.begin(), around.end(), other) == around.end()) around.push_back(other);
            }
        if (!enclosed || around.empty()) continue;
        std::sort(around.begin(), around.end());
        std::string in;
        for (RegionId o : around)
            in += (in.empty() ? "" : ", ") + std::to_string(o.value) + " (tag " + fmt(region_attribute(brep, o)) + ")";
        notes.push_back("region " + std::to_string(r.value) + " (tag " + fmt(pr.attribute) +
                        ", from the surface alone) is enclosed by region " + in +
                        ": if it is a void (space the input leaves empty), leave it out with --skip-regions " +
                        fmt(pr.attribute));
    }
}

// The self-intersection test of the PLC, on a second thread while TetGen runs in its child (it
// does not need TetGen's result, and TetGen leaves this process idle). When it finds an
// intersection it kills the child, and its finding is reported instead of whatever TetGen did.
class CrossingTest {
public:
    CrossingTest(const Brep& brep, const Plc& plc) : brep_(brep), plc_(plc) {}
    CrossingTest(const CrossingTest&) = delete;
    CrossingTest& operator=(const CrossingTest&) = delete;
    ~CrossingTest() {
        if (thread_.joinable()) thread_.join();
        if (child_ >= 0) ::close(child_);
    }

    // TetGen's child has started: test beside it.
    void start(int pid) {
        child_ = int(::syscall(SYS_pidfd_open, pid, 0));  // -1 on old kernels: then TetGen is not stopped
        thread_ = std::thread([this] { run(); });
    }

    // Waits for the test (or runs it, when TetGen never started); throws what it found.
    void finish(RemeshTimings& t) {
        const Stopwatch waited;
        if (thread_.joinable()) thread_.join();
        else if (found_.ok() && !error_) run();
        if (child_ >= 0) ::close(child_), child_ = -1;
        t.seconds_check_after = waited.seconds();
        t.seconds_check_beside = seconds_ - t.seconds_check_after;
        t.seconds_check += t.seconds_check_after;
        t.cpu_check += cpu_;
        if (error_) std::rethrow_exception(error_);
        if (!found_.ok()) throw InvalidInput("cannot remesh: " + found_.summary());
    }
    double cpu_seconds() const { return cpu_; }

private:
    void run() {
        const Stopwatch watch;
        const double cpu_start = thread_cpu_now();
        try {
            found_ = check_plc(brep_, plc_, PlcChecks::intersections_only);
        } catch (...) {
            error_ = std::current_exception();
        }
        seconds_ = watch.seconds();
        cpu_ = thread_cpu_now() - cpu_start;
        // A pidfd: the signal never reaches a reused pid.
        if ((!found_.ok() || error_) && child_ >= 0) ::syscall(SYS_pidfd_send_signal, child_, SIGKILL, nullptr, 0);
    }

    const Brep& brep_;
    const Plc& plc_;
    PlcCheck found_;
    std::exception_ptr error_;
    std::thread thread_;
    int child_ = -1;
    double seconds_ = 0, cpu_ = 0;
};

// TetGen's arrays go straight into the output mesh's tables (tets and triangles as they come:
// 0-based, positively oriented); only the attributes need a table of their own.
detail::TetgenArrays place_in_mesh(VolumeMesh& m, io::MappedArray<double>& attr, const detail::TetgenCounts& n) {
    auto& items = m.cell_nodes.items();
    auto& fitems = m.facet_nodes.items();
    io::resize_whole_huge(m.points.raw(), n.points);
    io::resize_whole_huge(items, 4 * n.tets);
    io::resize_whole_huge(fitems, 3 * n.triangles);
    io::resize_whole_huge(m.facet_tag.raw(), n.triangles);
    attr = io::MappedArray<double>(n.attributes * n.tets);
    static_assert(sizeof(MeshVertexId) == 4 && sizeof(Tag) == sizeof(int) && sizeof(Point) == 24);
    return detail::TetgenArrays{m.points.raw().data(), items.data(), attr.data(), fitems.data(),
                                m.facet_tag.raw().data()};
}

// The improvement after TetGen (improve.hpp) on the tets as TetGen gave them, before they are
// mapped: the counts and attributes follow the new tets. Not run with several attributes per tet
// (remesh gives TetGen one) or without bad tets.
void improve_mesh(VolumeMesh& m, io::MappedArray<double>& attr, detail::TetgenCounts& counts,
                  const RemeshOptions& options, RemeshReport& rep) {
    const std::size_t na = counts.attributes;
    if (!(options.min_dihedral > 0) || na > 1 || counts.tets == 0) return;
    std::vector<double> region(na ? counts.tets : 0);
    for (std::size_t t = 0; t < region.size(); ++t) region[t] = attr[t];
    rep.improvement = detail::improve_tets(m.points.raw(), m.cell_nodes.items(), region, m.facet_nodes.items(),
                                           {.min_dihedral = options.min_dihedral, .max_radius_edge = options.quality});
    counts.tets = m.cell_nodes.items().size() / 4;
    counts.points = m.points.size();
    if (na) {
        attr = io::MappedArray<double>(counts.tets);
        std::copy(region.begin(), region.end(), attr.data());
    }
}

// Tets: type, CSR offsets, and from the region attribute (TR index + 1) the TR and its tag; an
// attribute no meshed TR has is a problem.
void map_tets(const Brep& brep, const Plc& plc, const detail::TetgenCounts& counts,
              const io::MappedArray<double>& attr, RemeshResult& result) {
    VolumeMesh& m = result.mesh;
    const std::size_t nt = counts.tets, na = counts.attributes;
    io::reserve_whole_huge(m.cell_type.raw(), nt);
    m.cell_type.raw().assign(nt, CellType::tet);
    io::resize_whole_huge(m.cell_tag.raw(), nt);
    io::resize_whole_huge(result.cell_region.raw(), nt);
    auto& offs = m.cell_nodes.offsets();
    io::resize_whole_huge(offs, nt + 1);
    for (std::size_t t = 0; t <= nt; ++t) offs[t] = std::uint32_t(4 * t);
    const std::size_t nr = brep.num_regions();
    std::vector<Tag> tag_of(nr + 1, kNoTag);
    std::vector<RegionId> region_of(nr + 1);
    for (RegionId r : brep.region_ids())
        if (plc.meshed[r]) region_of[r.value + 1] = r, tag_of[r.value + 1] = Tag(region_attribute(brep, r));
    std::size_t unknown_attr = 0;
    for (std::size_t t = 0; t < nt; ++t) {
        const double a = na ? attr[t * na] : 0.0;
        std::size_t k = a >= 1 && a <= double(nr) ? std::size_t(a) : 0;
        if (double(k) != a) k = 0;
        unknown_attr += !region_of[k].valid();
        result.cell_region[CellId(std::uint32_t(t))] = region_of[k];
        m.cell_tag[CellId(std::uint32_t(t))] = tag_of[k];
    }
    if (unknown_attr)
        result.report.problems.push_back(std::to_string(unknown_attr) + " tets carry a region attribute no region has");
}

// Output triangles: CSR offsets and, from the facet marker (TF index + 1), the TF each lies on.
void map_facets(const Brep& brep, const detail::TetgenCounts& counts, RemeshResult& result) {
    VolumeMesh& m = result.mesh;
    const std::size_t nf = counts.triangles;
    auto& foffs = m.facet_nodes.offsets();
    foffs.resize(nf + 1);
    io::resize_whole_huge(result.facet_face.raw(), nf);
    std::size_t bad_marker = 0;
    for (std::size_t f = 0; f < nf; ++f) {
        foffs[f + 1] = std::uint32_t(3 * (f + 1));
        const int mk = m.facet_tag[FacetId(std::uint32_t(f))];
        if (mk >= 1 && std::size_t(mk) <= brep.num_faces()) result.facet_face[FacetId(std::uint32_t(f))] = FaceId(std::uint32_t(mk - 1));
        else ++bad_marker;
    }
    if (bad_marker) result.report.problems.push_back(std::to_string(bad_marker) + " output triangles carry no TF marker");
}

// The facets' surface tags (face_tag of their TF, 0 without one) and names, the region names.
void tag_facets(const Brep& brep, const RemeshOptions& options, RemeshResult& result) {
    FaceTags tags = output_face_tags(brep);
    VolumeMesh& m = result.mesh;
    for (FacetId f : m.facet_ids()) {
        const FaceId tf = result.facet_face[f];
        m.facet_tag[f] = tf.valid() ? tags.tag[tf] : 0;
    }
    result.face_tag = std::move(tags.tag);
    m.surface_names = std::move(tags.names);
    m.region_names = options.region_names;
}

// The TVs and TEs in the output's points. TetGen keeps the PLC's points (output point i <
// input_point.size() is MV input_point[i]); with the boundary kept each ME of a TE is an output
// edge, so a chain maps point by point. With the boundary refined TetGen may split an ME at points
// on it (Steiner points, numbered after the input's): from its first end the chain goes on to the
// neighbour (through an edge of an output triangle) that is its other end, else to the Steiner point
// nearest to the ME's line ahead on it (within 1e-6 of its length), until the other end.
void map_edges(const Brep& brep, const Plc& plc, const std::vector<MeshVertexId>& input_point, bool boundary_kept,
               RemeshResult& result) {
    const VolumeMesh& m = result.mesh;
    const std::size_t ne = brep.num_edges(), nv = brep.num_vertices(), nf = brep.num_faces();
    std::vector<std::uint32_t> node_of(brep.mesh.points.size(), UINT32_MAX);
    for (std::size_t i = 0; i < input_point.size(); ++i)
        if (input_point[i].value < node_of.size()) node_of[input_point[i].value] = std::uint32_t(i);
    // A TE is in the output when a TF it bounds is (has facets in the PLC).
    std::vector<bool> tf_kept(nf, false), te_kept(ne, false);
    for (int mk : plc.facet_marker)
        if (mk >= 1 && std::size_t(mk) <= nf) tf_kept[std::size_t(mk - 1)] = true;
    for (std::size_t f = 0; f < nf && brep.face_loops.size() == nf; ++f)
        if (tf_kept[f])
            for (LoopId l : brep.face_loops[FaceId(std::uint32_t(f))])
                for (const EdgeUse& u : brep.loop_uses[l]) te_kept[u.edge.value] = true;
    // Neighbours of each output point through the output triangles' edges (refined boundary only).
    std::vector<std::uint32_t> start, next;
    if (!boundary_kept) {
        start.assign(m.points.size() + 1, 0);
        for (FacetId f : m.facet_ids())
            for (MeshVertexId v : m.facet_nodes[f]) start[v.value + 1] += 2;
        for (std::size_t i = 0; i < m.points.size(); ++i) start[i + 1] += start[i];
        next.resize(start.back());
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (FacetId f : m.facet_ids()) {
            const auto c = m.facet_nodes[f];
            for (std::size_t k = 0; k < c.size(); ++k) {
                const std::uint32_t a = c[k].value, b = c[(k + 1) % c.size()].value;
                next[fill[a]++] = b;
                next[fill[b]++] = a;
            }
        }
    }
    const std::uint32_t num_input = std::uint32_t(input_point.size());
    // Appends the output points of ME (a, b) after a's; false when they cannot be followed.
    std::vector<MeshVertexId> chain;
    auto follow = [&](std::uint32_t a, std::uint32_t b) {
        const Point pa = m.points.raw()[a], d = sub(m.points.raw()[b], pa);
        const double len2 = dot(d, d);
        std::uint32_t u = a;
        double tu = 0;
        for (std::size_t steps = 0; u != b; ++steps) {
            if (steps > m.points.size()) return false;
            std::uint32_t best = UINT32_MAX;
            double best_dist = 1e-12 * len2, best_t = 0;  // squared, relative to |ab|
            for (std::uint32_t k = start[u]; k < start[u + 1] && best != b; ++k) {
                const std::uint32_t w = next[k];
                if (w == b) {
                    best = b;
                    break;
                }
                if (w < num_input) continue;
                const Point pw = sub(m.points.raw()[w], pa);
                const double t = dot(pw, d) / len2;
                if (!(t > tu && t < 1)) continue;
                Point off = pw;
                for (int c = 0; c < 3; ++c) off[c] -= t * d[c];
                const double dist = dot(off, off);
                if (dist <= best_dist) best = w, best_dist = dist, best_t = t;
            }
            if (best == UINT32_MAX) return false;
            chain.push_back(MeshVertexId(best));
            u = best, tu = best_t;
        }
        return true;
    };
    result.vertex_node.raw().assign(nv, MeshVertexId());
    result.edge_nodes.clear();
    std::size_t lost = 0;
    std::uint32_t first_lost = 0;
    for (std::size_t e = 0; e < ne; ++e) {
        const auto mv = brep.edge_chain[EdgeId(std::uint32_t(e))];
        chain.clear();
        bool ok = te_kept[e] && !mv.empty();
        for (std::size_t i = 0; ok && i < mv.size(); ++i) ok = node_of[mv[i].value] != UINT32_MAX;
        if (ok) {
            chain.push_back(MeshVertexId(node_of[mv[0].value]));
            for (std::size_t i = 0; ok && i + 1 < mv.size(); ++i) {
                if (boundary_kept) chain.push_back(MeshVertexId(node_of[mv[i + 1].value]));
                else ok = follow(node_of[mv[i].value], node_of[mv[i + 1].value]);
            }
            if (!ok && !lost++) first_lost = std::uint32_t(e);
        }
        if (te_kept[e])
            for (VertexId v : brep.edge_ends[EdgeId(std::uint32_t(e))])
                if (v.valid() && node_of[brep.vertex_mesh_vertex[v].value] != UINT32_MAX)
                    result.vertex_node[v] = MeshVertexId(node_of[brep.vertex_mesh_vertex[v].value]);
        if (ok) result.edge_nodes.push_row(chain);
        else result.edge_nodes.close_row();
    }
    if (lost)
        result.report.notes.push_back(std::to_string(lost) + " TEs could not be followed along the refined boundary (first: TE " +
                                      std::to_string(first_lost) + "): their curves carry no line elements");
}

// verify_remesh, with the caller's use of the mesh (writing it) beside it on a second thread:
// the verification only reads the mesh.
void verify_beside_with_mesh(const Brep& brep, const Plc& plc, const RemeshOptions& options, RemeshResult& result) {
    RemeshTimings& t = result.report.timings;
    std::exception_ptr with_mesh_error;
    std::thread with_mesh_thread;
    if (options.with_mesh)
        with_mesh_thread = std::thread([&] {
            const Stopwatch watch;
            const double cpu_start = thread_cpu_now();
            try {
                options.with_mesh(result);
            } catch (...) {
                with_mesh_error = std::current_exception();
            }
            t.seconds_with_mesh = watch.seconds();
            t.cpu_with_mesh = thread_cpu_now() - cpu_start;
        });
    try {
        verify_remesh(brep, plc, !options.refine_surface, result);
    } catch (...) {
        if (with_mesh_thread.joinable()) with_mesh_thread.join();
        throw;
    }
    if (with_mesh_thread.joinable()) with_mesh_thread.join();
    if (with_mesh_error) std::rethrow_exception(with_mesh_error);
}

}  // namespace

FaceTags output_face_tags(const Brep& brep) {
    const std::size_t nf = brep.num_faces();
    FaceTags out;
    out.tag.raw().assign(nf, kNoTag);
    const bool tagged = brep.face_surface_tag.size() == nf;
    Tag largest = 0;
    for (std::size_t f = 0; f < nf && tagged; ++f) {
        const Tag t = brep.face_surface_tag[FaceId(std::uint32_t(f))];
        if (t == kNoTag) continue;
        out.tag[FaceId(std::uint32_t(f))] = t;
        largest = std::max(largest, t);
        if (auto it = brep.mesh.tag_names.find(t); it != brep.mesh.tag_names.end()) out.names.emplace(t, it->second);
    }
    // The TFs without a tag, by the pair of region tags they separate (outside last).
    constexpr std::int64_t kOutside = INT64_MAX;
    auto side = [&](RegionId r) { return r.valid() ? std::int64_t(region_attribute(brep, r)) : kOutside; };
    std::map<std::pair<std::int64_t, std::int64_t>, Tag> pairs;
    for (std::size_t f = 0; f < nf; ++f)
        if (out.tag[FaceId(std::uint32_t(f))] == kNoTag) {
            const RegionPair rp = brep.face_regions[FaceId(std::uint32_t(f))];
            const std::int64_t a = side(rp.front), b = side(rp.back);
            pairs.emplace(std::pair(std::min(a, b), std::max(a, b)), kNoTag);
        }
    Tag next = largest;
    for (auto& [ab, t] : pairs) {
        if (next == std::numeric_limits<Tag>::max()) throw InvalidInput("remesh: no surface tag left above the input's");
        t = ++next;
        auto name = [&](std::int64_t x) { return x == kOutside ? std::string("outside") : std::to_string(x); };
        out.names.emplace(t, name(ab.first) + "|" + name(ab.second));
    }
    for (std::size_t f = 0; f < nf; ++f)
        if (out.tag[FaceId(std::uint32_t(f))] == kNoTag) {
            const RegionPair rp = brep.face_regions[FaceId(std::uint32_t(f))];
            const std::int64_t a = side(rp.front), b = side(rp.back);
            out.tag[FaceId(std::uint32_t(f))] = pairs[{std::min(a, b), std::max(a, b)}];
        }
    return out;
}

RemeshResult remesh(const Brep& brep, const RemeshOptions& options) {
    check_options(options);
    RemeshResult result;
    auto& rep = result.report;
    RemeshTimings& t = rep.timings;
    const double cpu0 = cpu_now();
    Stopwatch watch;
    Plc plc = build_plc(brep, options.plc);
    rep.plc_facets = plc.facets.size();
    // The tet limit: refused here when the sizes asked for already need more tets.
    const std::size_t max_tets = options.max_tets ? options.max_tets : default_max_tets();
    rep.max_tets = max_tets;
    if (const std::size_t fewest = fewest_tets(brep, plc); fewest > max_tets)
        throw InvalidInput("the mesh needs at least " + std::to_string(fewest) + " tets (" +
                           (plc.max_volume > 0 || plc.has_region_max_volume()
                                ? "each region's volume over its --max-volume / --region-max-volume"
                                : "a quarter of the " + std::to_string(plc.facets.size()) + " boundary triangles") +
                           "), more than " + max_tets_option(options, max_tets) +
                           " allows; raise --max-tets or coarsen the sizes");
    note_enclosed_untagged(brep, plc, rep.notes);
    t.seconds_plc = watch.lap();
    t.cpu_plc = cpu_now() - cpu0;
    if (options.check) {
        const double c0 = cpu_now();
        const PlcCheck check = check_plc(brep, plc, PlcChecks::without_intersections);
        t.seconds_check = watch.seconds();
        t.cpu_check = cpu_now() - c0;
        if (!check.ok()) throw InvalidInput("cannot remesh: " + check.summary());
    }
    rep.switches = remesh_switches(plc, options);
    // TetGen runs with one attribute per TR (TR index + 1), so that two TRs with one tag (disjoint
    // parts) stay apart; cells get the tags back in map_tets.
    for (auto& r : plc.regions) r.attribute = double(r.region.value) + 1;

    CrossingTest crossings(brep, plc);
    double c1 = cpu_now();
    io::MappedArray<double> attr;
    detail::TetgenRun tm;
    const std::uint64_t budget = tetgen_memory_budget(max_tets, plc.facets.size());
    try {
        try {
            tm = detail::run_tetgen_into(
                plc, rep.switches,
                [&](int pid) {
                    if (options.check) crossings.start(pid);
                    if (options.beside_tetgen) options.beside_tetgen();
                },
                [&](const detail::TetgenCounts& n) {
                    // Too many tets: refused before they are copied (TetGen's child is stopped).
                    if (n.tets > max_tets)
                        throw InvalidInput("TetGen made " + std::to_string(n.tets) + " tets, more than " +
                                           max_tets_option(options, max_tets) +
                                           " allows; raise --max-tets or coarsen the sizes");
                    return place_in_mesh(result.mesh, attr, n);
                },
                budget);
        } catch (const detail::TetgenMemoryLimit&) {
            throw TetgenError(1, "TetGen needed more memory than " + max_tets_option(options, max_tets) +
                                     " allows (about " + gigabytes(budget) + "); raise --max-tets or coarsen the sizes");
        }
    } catch (...) {
        if (options.check) crossings.finish(t);  // an intersection explains TetGen's failure better
        throw;
    }
    rep.tetgen_resident = tm.peak_resident;
    if (options.check) {
        crossings.finish(t);
        rep.checks.push_back("PLC: closed shells, finite coordinates, no duplicate, zero-area or intersecting facets");
    }
    t.cpu_transfer = cpu_now() - c1 - crossings.cpu_seconds();
    c1 = cpu_now();
    t.seconds_tetgen = tm.timings.tetgen;
    t.seconds_tetgen_total = tm.timings.total;

    watch.restart();
    improve_mesh(result.mesh, attr, tm.counts, options, rep);
    t.seconds_improve = watch.lap();
    t.cpu_improve = cpu_now() - c1;
    c1 = cpu_now();
    map_tets(brep, plc, tm.counts, attr, result);
    map_facets(brep, tm.counts, result);
    tag_facets(brep, options, result);
    map_edges(brep, plc, tm.input_point, !options.refine_surface, result);
    for (auto& r : plc.regions) r.attribute = region_attribute(brep, r.region);
    verify_beside_with_mesh(brep, plc, options, result);
    t.seconds_verify = watch.seconds();
    t.cpu_verify = cpu_now() - c1;
    t.cpu_tetgen = tm.timings.tetgen_cpu;
    t.cpu_around = cpu_now() - cpu0;
    return result;
}

namespace {

// Conformity of the output (verification step 4): the tets' faces sorted; each appears once
// (boundary) or twice (interior), marked triangles lie on tets and separate their TF's regions.
struct Conformity {
    std::size_t overshared = 0, unmarked_boundary = 0, unmarked_interface = 0, stray_marked = 0, wrong_sides = 0,
                duplicate_marked = 0;
    std::string first_wrong;
};

Conformity check_conformity(const Brep& brep, const Plc& plc, const RemeshResult& result) {
    const VolumeMesh& m = result.mesh;
    const auto& P = m.points;
    const std::size_t nt = m.num_cells(), nf = m.num_facets();
    Conformity out;
    // Records (face key, owner): owner = tet index, or 1<<31 | output triangle. Bucketed by the
    // smallest corner (counting sort), then each small bucket grouped by the other two corners.
    const std::size_t np = P.size();
    std::vector<std::uint32_t> start(np + 1, 0);
    static constexpr int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    const auto& cn = m.cell_nodes.items();
    for (std::size_t t = 0; t < nt; ++t) {
        const MeshVertexId* c = cn.data() + 4 * t;
        for (const auto& fc : kFace) ++start[std::min({c[fc[0]].value, c[fc[1]].value, c[fc[2]].value}) + 1];
    }
    for (FacetId f : m.facet_ids()) {
        const auto c = m.facet_nodes[f];
        ++start[std::min({c[0].value, c[1].value, c[2].value}) + 1];
    }
    for (std::size_t v = 0; v < np; ++v) start[v + 1] += start[v];
    struct Rec {
        std::uint64_t first;   // the face's two larger corners
        std::uint32_t second;  // owner
    };
    // Every slot is written below; fresh pages (malloc's recycled ones may still be shared with
    // TetGen's exiting child, and would be copied on their first write).
    const io::MappedArray<Rec> rec_buf(start[np]);
    const std::span<Rec> recs(rec_buf.data(), start[np]);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        auto put = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t owner) {
            const auto k = detail::sorted3(a, b, c);
            recs[fill[k[0]]++] = {std::uint64_t(k[1]) << 32 | k[2], owner};
        };
        for (std::size_t t = 0; t < nt; ++t) {
            const MeshVertexId* c = cn.data() + 4 * t;
            for (const auto& fc : kFace) put(c[fc[0]].value, c[fc[1]].value, c[fc[2]].value, std::uint32_t(t));
        }
        for (std::size_t f = 0; f < nf; ++f) {
            const auto c = m.facet_nodes[FacetId(std::uint32_t(f))];
            put(c[0].value, c[1].value, c[2].value, std::uint32_t(f) | 0x80000000u);
        }
    }
    // Within each bucket, the records of one key are grouped through a small hash table (no sort:
    // a bucket holds some 25 records, whose insertion sort mispredicts most of its branches), each
    // group in record order (= by owner: tets, then triangles, as they went in).
    // plain references, not a structured binding: clang 14 (the fuzz build) cannot capture those
    std::size_t &overshared = out.overshared, &unmarked_boundary = out.unmarked_boundary,
                &unmarked_interface = out.unmarked_interface, &stray_marked = out.stray_marked,
                &wrong_sides = out.wrong_sides, &duplicate_marked = out.duplicate_marked;
    std::string& first_wrong = out.first_wrong;
    auto outside_or_unmeshed = [&](RegionId r) { return !r.valid() || !plc.meshed[r]; };
    std::pair<std::uint64_t, std::uint64_t> first_wrong_key{UINT64_MAX, UINT64_MAX};  // (bucket, key): the order of a sort
    auto judge = [&](std::uint64_t bucket, std::uint64_t key, const std::uint32_t* owners, int n) {
        std::uint32_t tets[3];
        int ntet = 0, ntri = 0;
        std::uint32_t tri = 0;
        for (int q = 0; q < n; ++q) {
            if (owners[q] & 0x80000000u) tri = owners[q] & 0x7fffffffu, ++ntri;
            else if (ntet < 3) tets[ntet++] = owners[q];
            else ++ntet;
        }
        if (ntet > 2) ++overshared;
        else if (ntri > 1) ++duplicate_marked;
        else if (ntri == 0) {
            if (ntet == 1) ++unmarked_boundary;
            else if (ntet == 2 && result.cell_region[CellId(tets[0])] != result.cell_region[CellId(tets[1])])
                ++unmarked_interface;
        } else if (ntet == 0) {
            ++stray_marked;
        } else {
            // Marked triangle: the regions on its sides are the TF's (unmeshed = outside).
            const FaceId tf = result.facet_face[FacetId(tri)];
            if (tf.valid()) {
                const RegionPair rp = brep.face_regions[tf];
                RegionId want[2] = {outside_or_unmeshed(rp.front) ? RegionId() : rp.front,
                                    outside_or_unmeshed(rp.back) ? RegionId() : rp.back};
                RegionId have[2] = {result.cell_region[CellId(tets[0])],
                                    ntet == 2 ? result.cell_region[CellId(tets[1])] : RegionId()};
                const bool same = (want[0] == have[0] && want[1] == have[1]) || (want[0] == have[1] && want[1] == have[0]);
                if (!same) {
                    if (std::pair(bucket, key) < first_wrong_key) {
                        first_wrong_key = {bucket, key};
                        first_wrong = "TF " + std::to_string(tf.value) + " (output triangle " + std::to_string(tri) + ")";
                    }
                    ++wrong_sides;
                }
            }
        }
    };
    {
        std::vector<std::uint64_t> slot_key;
        std::vector<std::int32_t> slot_head, slot_tail, next;
        std::vector<std::int32_t> groups;  // slots in use, in order of first record
        std::vector<std::uint32_t> owners;
        for (std::size_t v = 0; v < np; ++v) {
            const std::size_t s = start[v], n = start[v + 1] - s;
            if (n == 0) continue;
            if (n == 1) {
                judge(v, recs[s].first, &recs[s].second, 1);
                continue;
            }
            int bits = 2;
            while ((std::size_t(1) << bits) < 2 * n) ++bits;
            const std::size_t size = std::size_t(1) << bits;
            if (slot_key.size() < size) slot_key.resize(size), slot_head.resize(size, -1), slot_tail.resize(size);
            if (next.size() < n) next.resize(n);
            groups.clear();
            for (std::size_t k = 0; k < n; ++k) {
                const std::uint64_t key = recs[s + k].first;
                std::size_t h = std::size_t((key * 0x9E3779B97F4A7C15ull) >> (64 - bits));
                while (slot_head[h] >= 0 && slot_key[h] != key) h = (h + 1) & (size - 1);
                next[k] = -1;
                if (slot_head[h] < 0) {
                    slot_key[h] = key, slot_head[h] = slot_tail[h] = std::int32_t(k);
                    groups.push_back(std::int32_t(h));
                } else {
                    next[std::size_t(slot_tail[h])] = std::int32_t(k), slot_tail[h] = std::int32_t(k);
                }
            }
            for (std::int32_t h : groups) {
                owners.clear();
                for (std::int32_t k = slot_head[std::size_t(h)]; k >= 0; k = next[std::size_t(k)])
                    owners.push_back(recs[s + std::size_t(k)].second);
                judge(v, slot_key[std::size_t(h)], owners.data(), int(owners.size()));
                slot_head[std::size_t(h)] = -1;
            }
        }
    }
    return out;
}

}  // namespace

void verify_remesh(const Brep& brep, const Plc& plc, bool boundary_kept, RemeshResult& result) {
    auto& rep = result.report;
    const VolumeMesh& m = result.mesh;
    const auto& P = m.points;
    const std::size_t nt = m.num_cells(), nf = m.num_facets();
    rep.points = P.size();
    rep.tets = nt;
    rep.triangles = nf;

    // Step 4 (the face sort, the biggest part) runs on a second thread while steps 1-3 run here; its
    // findings are reported in the same order either way, so the report does not depend on it.
    Conformity conf;
    std::exception_ptr conf_error;
    auto run_conformity = [&] {
        try {
            conf = check_conformity(brep, plc, result);
        } catch (...) {
            conf_error = std::current_exception();
        }
    };
    std::thread conf_thread;
    if (std::thread::hardware_concurrency() > 1) conf_thread = std::thread(run_conformity);
    else run_conformity();

    // 1. Positive volumes and quality.
    const io::MappedArray<double> rer_buf(nt);
    const std::span<double> rer(rer_buf.data(), nt);
    double scos_min = 1, scos_max = -1;
    // Smallest dihedral angle under A <=> its sign(cos) cos^2 above cos^2 A (A < 90 degrees).
    const double kCos10Squared = std::pow(std::cos(10 * M_PI / 180), 2);
    const double bound = rep.improvement.bound;
    const double bound_scos = bound > 0 ? std::pow(std::cos(bound * M_PI / 180), 2) : 2.0;
    std::size_t under10 = 0, under_bound = 0;
    std::size_t nonpositive = 0;
    std::uint32_t first_bad = 0;
    std::vector<double> reg_vol(brep.num_regions(), 0.0), reg_e2(brep.num_regions(), 0.0);
    std::vector<std::size_t> reg_tets(brep.num_regions(), 0);
    Point origin = P.empty() ? Point{0, 0, 0} : P.raw()[0];
    constexpr std::size_t kAhead = 8;  // tets whose corners are fetched ahead (they are scattered)
    for (std::size_t t = 0; t < nt; ++t) {
        if (t + kAhead < nt)
            for (MeshVertexId v : m.cell_nodes[CellId(std::uint32_t(t + kAhead))]) __builtin_prefetch(P.raw().data() + v.value);
        const auto c = m.cell_nodes[CellId(std::uint32_t(t))];
        const Point a = sub(P[c[0]], origin), b = sub(P[c[1]], origin), cc = sub(P[c[2]], origin),
                 d = sub(P[c[3]], origin);
        const detail::TetQuality q = detail::tet_quality(a, b, cc, d);
        const double v = q.det / 6.0;
        if (!(v > 0)) {
            if (!nonpositive) first_bad = std::uint32_t(t);
            ++nonpositive;
        }
        const RegionId r = result.cell_region[CellId(std::uint32_t(t))];
        if (r.valid()) reg_vol[r.value] += v, reg_e2[r.value] += q.max_e2, ++reg_tets[r.value];
        rer[t] = q.radius_edge;
        under10 += q.max_scos > kCos10Squared;
        under_bound += q.max_scos > bound_scos;
        scos_min = std::min(scos_min, q.min_scos);
        scos_max = std::max(scos_max, q.max_scos);
    }
    if (nonpositive)
        rep.problems.push_back(std::to_string(nonpositive) + " tets without positive volume (first: tet " +
                               std::to_string(first_bad) + ")");
    else
        rep.checks.push_back("every tet has positive volume");
    if (nt) {
        const auto mid = rer.begin() + std::ptrdiff_t(nt / 2);
        std::nth_element(rer.begin(), mid, rer.end());
        rep.median_radius_edge = *mid;
        rep.min_radius_edge = *std::min_element(rer.begin(), rer.end());
        rep.max_radius_edge = *std::max_element(rer.begin(), rer.end());
        rep.min_dihedral = degrees_of(cos_of(scos_max));
        rep.max_dihedral = degrees_of(cos_of(scos_min));
    }
    rep.tets_under_10 = under10;
    rep.tets_under_bound = under_bound;

    // Rounding bounds (u = 2^-53; D the diagonal of the output's bounding box, which holds both
    // origins the volumes are summed about; M the largest coordinate). In exact arithmetic TetGen's
    // tets fill exactly the surface of its boundary triangles, and these are the PLC's facets or
    // pieces of them (facets are never merged: M with refine), so what is left is rounding:
    //  - a tet's det from coordinates rounded by 2uD after the shift to the origin: <= 16 u D l^2
    //    (l its longest edge); n tets summed add <= n u V (all positive);
    //  - the BRep's volume: each triangle's a.(b x c) about the box centre is rounded by <= 4 u |a||b||c|,
    //    and n of them summed add <= n u sum |a.(b x c)|;
    //  - a point TetGen puts on a facet or a TE is off it by <= u M, which moves <= u M times the area
    //    of the triangles around it: <= 3 u M A over a region of boundary area A;
    //  - a triangle's area from coordinates rounded by u M: <= 6 u M l, n summed add <= n u A.
    // The factor 2 covers the constants dropped in these estimates. These scale with the mesh, so
    // millions of split triangles pass, while a boundary that really moved (by far more than u M)
    // does not.
    constexpr double u = std::numeric_limits<double>::epsilon() / 2;
    double D = 0, M = 0;
    if (!P.empty()) {
        Point lo = P.raw()[0], hi = lo;
        for (const Point& p : P)
            for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
        D = norm(sub(hi, lo));
        for (int k = 0; k < 3; ++k) M = std::max({M, std::abs(lo[k]), std::abs(hi[k])});
    }
    std::vector<double> tf_area(brep.num_faces(), 0.0), out_area(brep.num_faces(), 0.0), tf_len(brep.num_faces(), 0.0);
    std::vector<std::size_t> tf_n(brep.num_faces(), 0);
    std::vector<double> reg_area(brep.num_regions(), 0.0), reg_cone(brep.num_regions(), 0.0),
        reg_cone_err(brep.num_regions(), 0.0);
    std::vector<std::size_t> reg_facets(brep.num_regions(), 0);
    std::vector<bool> tf_kept(brep.num_faces(), false);
    {
        Point centre{0, 0, 0};
        if (!plc.points.empty()) {
            Point lo = plc.points.raw()[0], hi = lo;
            for (const Point& p : plc.points)
                for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
            centre = mul(add(lo, hi), 0.5);
        }
        for (std::size_t i = 0; i < plc.facets.size(); ++i) {
            const auto& f = plc.facets[i];
            const std::size_t tf = std::size_t(plc.facet_marker[i] - 1);
            const Point &p0 = plc.points[f[0]], &p1 = plc.points[f[1]], &p2 = plc.points[f[2]];
            const double area = 0.5 * norm(cross(sub(p1, p0), sub(p2, p0)));
            tf_kept[tf] = true;
            tf_area[tf] += area;
            tf_len[tf] += std::sqrt(std::max({dot(sub(p1, p0), sub(p1, p0)), dot(sub(p2, p1), sub(p2, p1)),
                                              dot(sub(p0, p2), sub(p0, p2))}));
            ++tf_n[tf];
            const Point a = sub(p0, centre), b = sub(p1, centre), c = sub(p2, centre);
            const double cone = std::abs(dot(a, cross(b, c))) / 6, err = 4 * norm(a) * norm(b) * norm(c);
            const RegionPair rp = brep.face_regions[FaceId(std::uint32_t(tf))];
            for (RegionId r : {rp.front, rp.back})
                if (r.valid()) reg_area[r.value] += area, reg_cone[r.value] += cone, reg_cone_err[r.value] += err, ++reg_facets[r.value];
        }
    }

    // 2. Region volumes against the BRep's (from its shells).
    const auto bvol = region_volumes_from_surface(brep);
    bool vol_ok = true;
    double worst_tol = 0;  // the largest relative tolerance used, for the report
    rep.regions.clear();
    for (const auto& pr : plc.regions) {
        RegionReport rr;
        const std::uint32_t r = pr.region.value;
        rr.region = pr.region;
        rr.attribute = pr.attribute;
        rr.tets = reg_tets[r];
        rr.volume = reg_vol[r];
        rr.brep_volume = bvol[pr.region];
        rep.regions.push_back(rr);
        const double tol = 2 * u *
                           (double(reg_tets[r]) * std::abs(rr.volume) + 16 * D * reg_e2[r] / 6 + reg_cone_err[r] +
                            double(reg_facets[r]) * reg_cone[r] + 3 * M * reg_area[r]);
        if (rr.brep_volume != 0) worst_tol = std::max(worst_tol, tol / std::abs(rr.brep_volume));
        if (!(std::abs(rr.volume - rr.brep_volume) <= tol)) {
            vol_ok = false;
            rep.problems.push_back("region " + std::to_string(r) + " (tag " + fmt(pr.attribute) + "): tets' volume " +
                                   fmt(rr.volume) + " differs from the BRep's " + fmt(rr.brep_volume) + " by " +
                                   fmt(std::abs(rr.volume - rr.brep_volume)) + ", more than rounding (" + fmt(tol) + ")");
        }
    }
    if (vol_ok)
        rep.checks.push_back("each region's volume equals its BRep volume (to rounding, at most " + fmt(worst_tol) +
                             " relative)");

    // 3. TF coverage by area.
    for (FacetId f : m.facet_ids()) {
        const FaceId tf = result.facet_face[f];
        if (!tf.valid()) continue;
        const auto c = m.facet_nodes[f];
        const Point e0 = sub(P[c[1]], P[c[0]]), e1 = sub(P[c[2]], P[c[1]]), e2 = sub(P[c[0]], P[c[2]]);
        out_area[tf.value] += 0.5 * norm(cross(e0, sub(P[c[2]], P[c[0]])));
        tf_len[tf.value] += std::sqrt(std::max({dot(e0, e0), dot(e1, e1), dot(e2, e2)}));
        ++tf_n[tf.value];
    }
    std::vector<std::uint32_t> uncovered;
    for (std::size_t tf = 0; tf < brep.num_faces(); ++tf) {
        const double tol = 2 * u * (double(tf_n[tf]) * tf_area[tf] + 6 * M * tf_len[tf]);
        if ((tf_kept[tf] || out_area[tf] > 0) && !(std::abs(out_area[tf] - tf_area[tf]) <= tol))
            uncovered.push_back(std::uint32_t(tf));
    }
    if (uncovered.empty()) rep.checks.push_back("every TF is covered by its output triangles (area, to rounding)");
    else {
        std::string s = std::to_string(uncovered.size()) + " TFs not covered exactly by their output triangles:";
        for (std::size_t i = 0; i < uncovered.size() && i < 6; ++i)
            s += " TF " + std::to_string(uncovered[i]) + " (" + fmt(out_area[uncovered[i]]) + " of " +
                 fmt(tf_area[uncovered[i]]) + ", off by " + fmt(out_area[uncovered[i]] - tf_area[uncovered[i]]) + ")";
        rep.problems.push_back(s);
    }

    // 4. Conformity, computed beside steps 1-3 on a second core (see check_conformity).
    if (conf_thread.joinable()) conf_thread.join();
    if (conf_error) std::rethrow_exception(conf_error);
    const auto& [overshared, unmarked_boundary, unmarked_interface, stray_marked, wrong_sides, duplicate_marked, first_wrong] = conf;
    const bool conforming = !overshared && !unmarked_boundary && !unmarked_interface && !stray_marked && !duplicate_marked;
    if (conforming) rep.checks.push_back("conforming: every interior face is shared by 2 tets; the boundary faces are exactly the marked triangles");
    else {
        std::ostringstream s;
        s << "not conforming:";
        if (overshared) s << " " << overshared << " faces shared by 3+ tets;";
        if (unmarked_boundary) s << " " << unmarked_boundary << " boundary faces without a TF marker;";
        if (unmarked_interface) s << " " << unmarked_interface << " faces between two regions without a TF marker;";
        if (stray_marked) s << " " << stray_marked << " marked triangles on no tet;";
        if (duplicate_marked) s << " " << duplicate_marked << " triangles marked twice;";
        rep.problems.push_back(s.str());
    }
    if (wrong_sides) rep.problems.push_back(std::to_string(wrong_sides) + " output triangles separate other regions than their TF's (first: " + first_wrong + ")");
    else rep.checks.push_back("every boundary / interface triangle separates the same two regions as its TF");

    // 5. Boundary kept: the output triangles are exactly the PLC's facets.
    if (boundary_kept) {
        std::vector<std::uint32_t> local(plc.points.size(), UINT32_MAX);
        // Output point i < #used is the i-th used PLC point, in first-use order.
        std::uint32_t next = 0;
        for (const auto& f : plc.facets)
            for (MeshVertexId v : f)
                if (local[v.value] == UINT32_MAX) local[v.value] = next++;
        bool same_points = next <= P.size();
        for (std::size_t v = 0; v < plc.points.size() && same_points; ++v)
            if (local[v] != UINT32_MAX && P.raw()[local[v]] != plc.points.raw()[v]) same_points = false;
        // The two sorted lists of sorted corner triples, packed in 63 bits when the indices allow.
        auto same_triangles = [&](auto key) {
            std::vector<decltype(key(0, 0, 0))> a, b;
            a.reserve(plc.facets.size());
            b.reserve(nf);
            for (const auto& f : plc.facets) a.push_back(key(local[f[0].value], local[f[1].value], local[f[2].value]));
            for (FacetId f : m.facet_ids()) {
                const auto c = m.facet_nodes[f];
                b.push_back(key(c[0].value, c[1].value, c[2].value));
            }
            std::sort(a.begin(), a.end());
            std::sort(b.begin(), b.end());
            return a == b;
        };
        auto packed = [](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
            const auto k = detail::sorted3(x, y, z);
            return std::uint64_t(k[0]) << 42 | std::uint64_t(k[1]) << 21 | k[2];
        };
        const bool same = same_points && (P.size() < (std::size_t(1) << 21) ? same_triangles(packed) : same_triangles(detail::sorted3));
        if (same) rep.checks.push_back("boundary kept: the output triangles are exactly the input MFs");
        else rep.problems.push_back("boundary not kept: the output triangles differ from the input MFs (" +
                                    std::to_string(nf) + " vs " + std::to_string(plc.facets.size()) + ")");
    }
}

}  // namespace meshbrep
