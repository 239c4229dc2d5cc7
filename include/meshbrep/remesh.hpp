// Hands a BRep back to TetGen (DESIGN.md "remesh"): PLC -> checks -> TetGen (in a child process,
// so that its aborts and crashes become TetgenError) -> tet mesh whose cells carry the region tags
// and whose triangles carry the TF they lie on -> verification of the result.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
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

struct RemeshOptions {
    PlcOptions plc;
    bool refine_surface = false;  // false: keep the boundary triangulation exactly (TetGen -Y)
    double quality = 0;           // > 0: radius-edge ratio bound (TetGen -q)
    std::string tetgen;           // raw extra TetGen switches (validated charset)
    bool check = true;            // check_plc before TetGen
    // When set, called with the new mesh (region tags and TF markers set) on a second thread while
    // the mesh is verified, e.g. to write it (the CLI does). It may set the mesh's region_names and
    // must change nothing else; an exception it throws comes out of remesh() after verification.
    std::function<void(VolumeMesh&)> with_mesh;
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
    // CPU time: TetGen's (in its child) and meshbrep's around it (this process during remesh();
    // TetGen runs in the child, so all of it is "around").
    double cpu_tetgen = 0, cpu_around = 0;
    double cpu_plc = 0, cpu_check = 0, cpu_transfer = 0, cpu_verify = 0;  // parts of cpu_around
};

struct RemeshReport {
    std::string switches;
    std::size_t points = 0, tets = 0, triangles = 0, plc_facets = 0;
    std::vector<RegionReport> regions;
    // Quality: radius-edge ratio (circumradius / shortest edge; 0.612 for the regular tet) and
    // dihedral angles in degrees.
    double min_radius_edge = 0, median_radius_edge = 0, max_radius_edge = 0;
    double min_dihedral = 0, max_dihedral = 0;
    std::vector<std::string> checks;    // checks that passed, one line each
    std::vector<std::string> problems;  // verification failures, naming the TFs / TRs / tets
    std::vector<std::string> notes;
    RemeshTimings timings;
    bool ok() const { return problems.empty(); }
};

struct RemeshResult {
    // Tets; cell_tag = region tag (TR index + 1 when none); facets = the output triangles on TFs,
    // facet_tag = TF index + 1 (as MSH physical surface tag, Medit ref, TetGen face marker).
    VolumeMesh mesh;
    IdVector<CellId, RegionId> cell_region;
    IdVector<FacetId, FaceId> facet_face;
    RemeshReport report;
};

// TetGen switches remesh uses for these options (without the raw extras validated).
std::string remesh_switches(const Plc& plc, const RemeshOptions& options);

// Throws InvalidInput when the PLC check fails or the raw switches are not acceptable, TetgenError
// when TetGen fails. Verification failures are returned in report.problems.
RemeshResult remesh(const Brep& brep, const RemeshOptions& options = {});

// The verification remesh runs, usable on any result (report.problems / checks are appended).
void verify_remesh(const Brep& brep, const Plc& plc, bool boundary_kept, RemeshResult& result);

}  // namespace meshbrep
