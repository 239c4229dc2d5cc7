// The stages of transfer_fields (meshbrep/transfer.hpp), each in its own file: where the new nodes
// and cells lie in the old mesh (computed once, shared by every field), the values carried, the
// report's per-region figures.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "meshbrep/transfer.hpp"
#include "transfer/tet_locator.hpp"
#include "util/huge_pages.hpp"
#include "util/scratch.hpp"

namespace meshbrep::detail {

using Locators = std::map<Tag, TetLocator>;

// The stages' temporary tables are taken from one io::Scratch, given back at the end of each stage,
// so that the later stages reuse the pages the earlier ones touched.

// A locator per region of MESH, its tree built and its tets linked (face_links, on a second thread
// beside the trees).
Locators build_locators(const VolumeMesh& mesh, unsigned threads, io::Scratch& scratch);

// A new node's place in the old mesh: a tet of one of its regions (region tag, index in it).
struct NodeSite {
    Tag region = kNoTag;
    Located at;
};

// Each new node located among the old tets of the regions of its new cells (all regions for a
// node on no cell): the first tet holding it, by ascending tag, else the nearest of them.
std::vector<NodeSite> locate_nodes(const Locators& old_tets, const VolumeMesh& new_mesh, unsigned threads,
                                   io::Scratch& scratch);

// OLD (a node field of the old mesh) at the new nodes: barycentric, or the nearest corner's value
// for an integer field.
MeshField interpolate_nodes(const Locators& old_tets, const std::vector<NodeSite>& sites, const MeshField& old,
                            bool integer, unsigned threads);

// Where each new cell takes its values, as weights over old tets (summing to 1 per new cell), and
// the old cell holding its vertex centroid (the integer rule).
// The big tables are left uninitialised until written, so that their pages are first touched by
// the sampling threads.
struct CellSamples {
    template <class T>
    using Table = std::unique_ptr<T[], io::FreeDeleter>;
    // RULE: the 5-point rule on new cells that are all tets; position POS's samples are then
    // tet[5 POS + q], the old tet holding the rule's point q, with that point's weight (UINT32_MAX:
    // none), and FIRST, LAST and WEIGHT are not made.
    bool rule = false;
    std::vector<std::uint32_t> order;        // the new cells in the order they were sampled (Morton)
    Table<std::size_t> first, last;          // per position in ORDER: its cell's range in tet / weight
    Table<std::uint32_t> tet;                // an old tet: its position among every region's, Locators' order
    Table<double> weight;
    std::vector<CellId> tet_cell;            // per old tet (that position), its old cell
    std::vector<CellId> centroid_cell;       // per position in ORDER
};

// The 5-point rule (average) or the overlap volumes (conservative) of every new cell.
CellSamples sample_cells(const Locators& old_tets, const VolumeMesh& new_mesh, CellTransfer mode, unsigned threads,
                         io::Scratch& scratch);

// OLD (a cell field of the old mesh) on the new cells: the weighted mean of the non-NaN values
// (NaN when there is none), or the centroid cell's value for an integer field.
MeshField average_cells(const CellSamples& samples, const MeshField& old, bool integer, unsigned threads,
                        io::Scratch& scratch);

// Every tet's |volume|, as cell_tets splits MESH's cells, cell after cell.
std::vector<double> tet_volumes(const VolumeMesh& mesh);

// Per region and component, one constant added to the non-NaN values of NOW so that its integral
// over the region is OLD's there. The volumes: tet_volumes of either mesh.
void correct_integrals(const VolumeMesh& old_mesh, const std::vector<double>& old_volume, const MeshField& old,
                       const VolumeMesh& new_mesh, const std::vector<double>& new_volume, MeshField& now);

// The report rows of one field (every component and region of either mesh). The volumes:
// tet_volumes of either mesh.
void report_field(const std::string& name, bool cell, bool integer, const VolumeMesh& old_mesh,
                  const std::vector<double>& old_volume, const MeshField& old, const VolumeMesh& new_mesh,
                  const std::vector<double>& new_volume, const MeshField& now, unsigned threads,
                  std::vector<FieldRegionReport>& rows);

}  // namespace meshbrep::detail
