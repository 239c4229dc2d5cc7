// Hands a BRep back to TetGen (DESIGN.md "remesh"): PLC -> checks -> TetGen (in a child process,
// so that its aborts and crashes become TetgenError) -> tet mesh whose cells carry the region tags
// and whose triangles carry the surface tag of the TF they lie on -> verification of the result.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/mesh.hpp"
#include "meshbrep/plc.hpp"

namespace meshbrep {

// ---- TetGen, run in a forked child (the caller survives exit/abort/crash in TetGen) ----

// Wall-clock seconds inside tetrahedralize(), the same in the child's CPU time, and the whole run
// (fork, input, TetGen, transfer back).
struct TetgenTimings {
    double tetgen = 0, tetgen_cpu = 0, total = 0;
};

// TetGen's output with 0-based indices. Tets are positively oriented (right-handed, VTK/Gmsh order).
struct TetgenMesh {
    std::vector<Point> points;                          // the PLC's used points come first, in order
    std::vector<std::array<std::uint32_t, 4>> tets;
    std::vector<double> tet_attribute;                  // region attribute per tet (with switch A)
    std::vector<std::array<std::uint32_t, 3>> triangles;  // faces on input facets
    std::vector<int> triangle_marker;                   // the facet marker (TF index + 1)
    std::vector<MeshVertexId> input_point;              // output point i < size: the PLC point (MV) it is
    TetgenTimings timings;
    std::string log;             // what TetGen printed
};

// Runs TetGen's library (tetrahedralize) with these switches on the PLC. Throws TetgenError with
// TetGen's code and reason (-1: it crashed or exited, with the signal / status and its last words).
// `started`, when given, is called with the child's pid right after the fork (the child cannot have
// been reaped before it returns), e.g. to work beside TetGen and stop it with a signal.
TetgenMesh run_tetgen(const Plc& plc, const std::string& switches, const std::function<void(int pid)>& started = {});

// ---- remesh ----

// Memory a remesh takes per output tet, in bytes, conservatively: TetGen 1.5's child grows by
// about 210 bytes a tet at its peak and this process holds some 120 more for the result and its
// verification (docs/performance.md, "Remesh memory"); and what TetGen's child may take besides.
inline constexpr std::uint64_t kTetgenBytesPerTet = 512;
inline constexpr std::uint64_t kTetgenBaseBytes = std::uint64_t(64) << 20;

// The tets that fit in about half of the memory available now (MemAvailable of /proc/meminfo, else
// the physical memory) at kTetgenBytesPerTet: RemeshOptions::max_tets when it is 0.
std::size_t default_max_tets();

// The address space TetGen's child may add for at most max_tets tets from a PLC of that many
// facets (the child's RLIMIT_AS is its size at the fork plus this).
std::uint64_t tetgen_memory_budget(std::size_t max_tets, std::size_t facets);

struct RemeshResult;

struct RemeshOptions {
    PlcOptions plc;
    bool refine_surface = false;  // false: keep the boundary triangulation exactly (TetGen -Y)
    double quality = 0;           // 0: no bound; >= 1.0: radius-edge ratio bound (TetGen -q)
    std::string tetgen;           // raw extra TetGen switches (validated charset)
    bool check = true;            // check_plc before TetGen
    // The most tets the output may have (0: default_max_tets()). Refused before TetGen when the
    // volume bounds already need more; TetGen runs with the memory that many tets take
    // (tetgen_memory_budget) and is stopped when it needs more; a result with more is refused.
    std::size_t max_tets = 0;
    // Smallest dihedral angle the tets should have, in degrees (0: no improvement). After TetGen,
    // flips of inside faces and edges and smoothing of inside points raise every tet outside
    // [bound, 180 - bound] as far as they can; the boundary and interface triangles stay as they
    // are. The report says how many tets are still outside and why.
    double min_dihedral = 10;
    // Names of the region tags (e.g. the input's $PhysicalNames of dimension 3): the output mesh's
    // region_names. Surface names come from the BRep's mesh (tag_names) and the generated tags.
    std::map<Tag, std::string> region_names;
    // When set, called with the result (the mesh with its tags and names, its maps to the BRep and
    // the TE chains) on a second thread while the mesh is verified, e.g. to write it with
    // write_remesh (the CLI does). It must change nothing; an exception it throws comes out of
    // remesh() after verification.
    std::function<void(const RemeshResult&)> with_mesh;
    // When set, called on the calling thread right after TetGen's child process has started (no
    // thread of remesh's is alive across that fork), to start work that runs while TetGen does and
    // needs none of its results (the CLI measures the remeshed surface's distance). It must return
    // at once; remesh forks no other process after it.
    std::function<void()> beside_tetgen;
};

struct RegionReport {
    RegionId region;
    double attribute = 0;       // region tag (TR index + 1 when none)
    std::size_t tets = 0;
    double volume = 0;          // sum of its tets
    double brep_volume = 0;     // from its shells
};

// Where remesh's time goes, in seconds: wall clock (seconds_*) and CPU time (cpu_*).
struct RemeshTimings {
    double seconds_plc = 0, seconds_check = 0, seconds_tetgen = 0, seconds_tetgen_total = 0,
           seconds_verify = 0;
    // The self-intersection test runs beside TetGen: its wall time there, and what it added after
    // TetGen had finished (included in seconds_check).
    double seconds_check_beside = 0, seconds_check_after = 0;
    // with_mesh's own wall and CPU time (it runs beside the verification, inside seconds_verify).
    double seconds_with_mesh = 0, cpu_with_mesh = 0;
    double seconds_improve = 0, cpu_improve = 0;  // the improvement after TetGen
    // CPU time: TetGen's (in its child) and meshbrep's around it (this process during remesh();
    // TetGen runs in the child, so all of it is "around").
    double cpu_tetgen = 0, cpu_around = 0;
    double cpu_plc = 0, cpu_check = 0, cpu_transfer = 0, cpu_verify = 0;  // parts of cpu_around
};

// What the improvement after TetGen did (RemeshOptions::min_dihedral).
struct ImprovementReport {
    double bound = 0;  // degrees; 0: not run
    std::size_t bad_before = 0, bad_after = 0;  // tets with a dihedral angle outside [bound, 180 - bound]
    double min_sine_before = 1, min_sine_after = 1;  // the smallest sine of a dihedral angle
    std::size_t edge_removals = 0, face_flips = 0, smoothed = 0, inserted = 0, collapsed = 0;
    std::size_t bad_fixed_corners = 0;  // bad tets left with all four corners on output triangles
    // When some are left: the body's smallest angle at an edge of the boundary / interface
    // triangles within one region (degrees; the sum of its tets' dihedral angles there), and the bad
    // tets on an edge whose angle is under the bound, which no tet mesh of the body can avoid.
    double smallest_wedge = 0;
    std::size_t bad_at_wedges = 0;
    int passes = 0;
};

struct RemeshReport {
    std::string switches;
    std::size_t points = 0, tets = 0, triangles = 0, plc_facets = 0;
    std::vector<RegionReport> regions;
    // Quality: radius-edge ratio (circumradius / shortest edge; 0.612 for the regular tet) and
    // dihedral angles in degrees.
    double min_radius_edge = 0, median_radius_edge = 0, max_radius_edge = 0;
    double min_dihedral = 0, max_dihedral = 0;
    std::size_t tets_under_10 = 0;     // tets whose smallest dihedral angle is under 10 degrees
    std::size_t tets_under_bound = 0;  // ... under RemeshOptions::min_dihedral
    ImprovementReport improvement;
    std::vector<std::string> checks;    // checks that passed, one line each
    std::vector<std::string> problems;  // verification failures, naming the TFs / TRs / tets
    std::vector<std::string> notes;
    RemeshTimings timings;
    std::size_t max_tets = 0;  // the limit the run had
    std::uint64_t tetgen_resident = 0;  // what TetGen's child added at most to its resident memory, bytes
    bool ok() const { return problems.empty(); }
};

// The surface tag each TF carries in the output (design.md "The remeshing loop"): its input
// surface tag, else a tag of its own per pair of region tags it separates, above the largest input
// surface tag (and above 0), named "A|B" with A <= B the region tags (region_attribute), "A|outside"
// on the boundary. The names are those of the input tags (brep.mesh.tag_names) and the generated
// ones.
struct FaceTags {
    IdVector<FaceId, Tag> tag;
    std::map<Tag, std::string> names;
};
FaceTags output_face_tags(const Brep& brep);

struct RemeshResult {
    // Tets; cell_tag = region tag (TR index + 1 when none); facets = the output triangles on TFs,
    // facet_tag = face_tag of their TF (MSH physical surface tag, Medit ref, VTU surface_tag,
    // TetGen face marker; 0 on a triangle without a TF); mesh.surface_names = the names of those
    // tags, mesh.region_names = RemeshOptions::region_names.
    VolumeMesh mesh;
    IdVector<CellId, RegionId> cell_region;
    IdVector<FacetId, FaceId> facet_face;
    IdVector<FaceId, Tag> face_tag;  // per TF: the surface tag its output triangles carry
    // The BRep in the output's points, for writers that carry it (MSH 4.1 $Entities): the output
    // point of each TV (invalid when the TV is on no output triangle), and each TE's chain of
    // output points from its first TV to its last (a cycle repeats its first point). With the
    // boundary kept it is the TE's MV chain; with the boundary refined, the input MEs' pieces found
    // among the output triangles' edges. A row is empty when the TE is on no output triangle or its
    // chain could not be followed (a note says which).
    IdVector<VertexId, MeshVertexId> vertex_node;
    CsrList<EdgeId, MeshVertexId> edge_nodes;
    RemeshReport report;
};

// The first option of these that remesh refuses, as a message naming it ("--quality: ..."), or
// empty: quality 0 or >= 1.0, finite positive volumes (max_volume 0: none), acceptable raw switches.
std::string remesh_options_problem(const RemeshOptions& options);

// TetGen switches remesh uses for these options (without the raw extras validated).
std::string remesh_switches(const Plc& plc, const RemeshOptions& options);

// Throws InvalidInput when an option is out of range (quality, volumes, an unknown region tag), the
// PLC check fails, the raw switches are not acceptable, or the tets exceed max_tets (as estimated
// before TetGen, or counted after); TetgenError when TetGen fails (code 1 when it needed more
// memory than max_tets allows). Verification failures are returned in report.problems.
RemeshResult remesh(const Brep& brep, const RemeshOptions& options = {});

// The verification remesh runs, usable on any result (report.problems / checks are appended).
void verify_remesh(const Brep& brep, const Plc& plc, bool boundary_kept, RemeshResult& result);

}  // namespace meshbrep
