// The BRep on a remeshed surface (the remeshing loop): the new triangles of remesh_surface take
// the old BRep's TFs, TEs and TVs as given features, the BRep is rebuilt on them and verified, and
// it must be the old one: the same counts, every new TF on the regions and surface tag of its old
// TF. The regions keep their tags; their volumes are those the new shells enclose. How far the new
// surface is from the old one is measured per TF (surface_distance.hpp), and each region's volume
// change must stay within what boundaries that close allow.
#pragma once

#include <exception>
#include <functional>
#include <memory>
#include <thread>
#include <string>
#include <vector>

#include "meshbrep/extract.hpp"
#include "meshbrep/plc.hpp"
#include "meshbrep/surface_distance.hpp"
#include "meshbrep/surface_remesh.hpp"
#include "meshbrep/surface_sizing.hpp"

namespace meshbrep {

struct DeferredDistance;

struct Resurfaced {
    ExtractResult result;                       // the BRep on the new surface, verified
    IdVector<FaceId, FaceId> old_face;          // the old TF of each new TF
    std::vector<double> region_volume_change;   // per TR: new volume / old - 1
    // Per old TF: the two-sided Hausdorff distance (an upper bound) between its new and old triangles.
    std::vector<FaceDistance> face_distance;
    double max_distance = 0;
    FaceId max_distance_face;  // the old TF where it is largest (none without TFs)
    // Per TR: its volume before and after, and the most it may change: 2 x the sum over its TFs of
    // distance x area (resurface.cpp says why).
    struct RegionChange {
        double old_volume = 0, new_volume = 0, bound = 0;
    };
    std::vector<RegionChange> region_change;
    double size = 0;                 // the base edge length the TFs were remeshed to (resurface)
    SurfaceSizes sizes;              // the size of every TF, TE and TV (resurface)
    VolumeKeeping volumes;           // what keep_region_volumes did (resurface; empty when off)
    std::size_t old_triangles = 0;   // the old surface's triangle count (resurface)
    std::vector<std::string> notes;  // TFs that kept their old triangles, and why (remesh_surface)
    // With defer_distance: the measure still running (face_distance .. region_change are filled
    // by finish_distance).
    std::shared_ptr<DeferredDistance> deferred;
    double distance_seconds = 0;  // the distance measure's wall time (finish_distance; 0 in line)
    bool distance_beside = false;  // it ran on a thread of its own (started before finish_distance)
};

// The distance measure of a Resurfaced made with defer_distance: its inputs (copies), and the
// thread that measures them once started. No thread exists before start(), so a caller can fork
// (TetGen's child) first and start it after: a thread alive across a fork can leave the child hung
// on a lock it held (seen under ASan).
struct DeferredDistance {
    DeferredDistance() = default;
    DeferredDistance(const DeferredDistance&) = delete;
    DeferredDistance& operator=(const DeferredDistance&) = delete;
    ~DeferredDistance();  // joins a started measure
    void start();         // measure on a thread of its own, with one thread less than THREADS
                          // (it runs beside other work); once, later calls do nothing
    void run();           // measure on this thread (after start: waits for it)

    std::function<void(Resurfaced&, unsigned threads)> measure;
    unsigned threads = 0;  // ExtractOptions::threads (0: every core)
    Resurfaced result;  // face_distance .. region_change, once measured
    std::exception_ptr error;
    double seconds = 0;  // the measure's wall time
    std::thread thread;
    bool done = false;

private:
    void measure_timed(unsigned with_threads);  // measure into result, error and seconds
};

// Measures a deferred distance (waits for it when started) and moves its results into RE; throws
// what rebuild_on_surface would (InvalidInput: a region's volume changed by more than its
// boundary's distance allows). Nothing when RE has none.
void finish_distance(Resurfaced& re);

// Throws InvalidInput when the rebuilt BRep is not the old one (naming what differs), or when a
// region's volume changed by more than its bound (naming the region).
// DEFER_DISTANCE: the distance and the volume bounds left to out.deferred (the caller starts it,
// e.g. once TetGen's child has started, and calls finish_distance before it trusts the result).
Resurfaced rebuild_on_surface(const RemeshedSurface& surface, const Brep& old, const ExtractOptions& options,
                              bool defer_distance = false);

// `--size H|auto` (the CLI and the Python module): every TF of BREP remeshed to edge length SIZE
// (0: auto, the median edge length) by remesh_surface, and the BRep rebuilt on it. Same errors.
Resurfaced resurface(const Brep& brep, double size, const ExtractOptions& options);
// The same with sizes per TF and TE (surface_sizes): per region, a Hausdorff bound, a gradation;
// SIZING.size 0 is auto. Throws InvalidInput on sizing options out of range too.
// KEEP_VOLUMES: the regions' volumes restored on the remeshed surface (keep_region_volumes).
Resurfaced resurface(const Brep& brep, SurfaceSizingOptions sizing, const ExtractOptions& options,
                     bool keep_volumes = true, bool defer_distance = false);

// remesh's options for the surface, checked as the CLI checks them: SIZE is "" (none), "auto" or a
// length > 0 (returned; 0 for auto and none); SURFACE "" (the default: keep, or remesh with a size),
// "keep", "remesh" or "refine"; REFINE_SURFACE the same as "refine". Throws InvalidInput with the
// CLI's message ("--size: must be ...", "--surface remesh: needs --size H (or auto)", ...).
double surface_size(const std::string& size);
std::string surface_mode(const std::string& surface, bool refine_surface, const std::string& size);

// Adds to PLC each region's maximum tet volume from its size (regular_tet_volume: the volume the
// surface's size asks for), for the regions whose tag has no region_max_volume, and none at all
// when PLC has a max_volume (the user's bounds win). Returns the line the report prints.
std::string add_region_volumes(const Brep& brep, const SurfaceSizingOptions& options, PlcOptions& plc);

// A node field NAME of the input VM as the sizes (`--size-field`): the field's value at each MV of the BRep (through the MVs'
// input nodes) into OPTIONS.vertex_size, and, when every cell is a tet, the input's tets with the
// field as TetGen's background sizes into PLC (else a note: the volume is sized by the regions'
// sizes only). Throws InvalidInput naming the file when there is no such node field, it has more
// than one component, or a value is missing, not finite or not positive (naming the node).
std::string apply_size_field(const std::string& input, const VolumeMesh& vm, const std::string& name,
                             const IdVector<MeshVertexId, MeshVertexId>& mesh_vertex_node,
                             SurfaceSizingOptions& options, PlcOptions& plc);

// The median length of the MEs of a BRep's surface (the size of `--size auto`).
double median_edge_length(const Brep& brep);

}  // namespace meshbrep
