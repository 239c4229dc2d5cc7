// Features that travel with the mesh (the remeshing loop): a deformed mesh's crease and corner
// angles no longer show its features, so its BRep comes from a classification given by node ids,
// from the file's own entities (MSH 4.1 $Entities) or lent by a reference mesh with the same node
// ids (the undeformed mesh, or the previous cycle's output). Each MF takes the feature face of the
// triangle on its three nodes, each ME on a feature curve bounds TFs, each TV node is a TV.
// O((#MF + #curve MEs) log) for the lookups.
#pragma once

#include <string>

#include "meshbrep/extract.hpp"
#include "meshbrep/mesh.hpp"

namespace meshbrep {

// The features of SURFACE (the boundary of a volume mesh, SURFACE_NODE its MVs' input nodes)
// from FEATURES. INPUT names the mesh in messages. When features.strict, a boundary triangle,
// a curve edge or a TV node the two do not share is an InvalidInput naming it; otherwise an
// incomplete classification gives no features and the reason in NOTE.
SurfaceFeatures classify_surface(const NodeFeatures& features, const SurfaceMesh& surface,
                                 const IdVector<MeshVertexId, MeshVertexId>& surface_node, const std::string& input,
                                 std::string& note);

// The classification a reference lends, from its extracted BRep (a volume path result: its
// mesh_vertex_node maps MVs to input nodes): TFs as feature faces, TE chains as curve edges, TVs
// as corner nodes. strict is set.
NodeFeatures features_of(const ExtractResult& reference, const std::string& source);

// `--features-from`: extracts REFERENCE's BRep (from its own entities where it has them, else by
// OPTIONS' angles), checks it, and sets MESH's features to it. The two must have the same node
// count (their node ids are what they share). INPUT and REFERENCE_NAME name them in messages.
// Throws InvalidInput naming INPUT or REFERENCE_NAME. O(extract of REFERENCE).
void lend_features(VolumeMesh& mesh, const std::string& input, const VolumeMesh& reference,
                   const std::string& reference_name, const ExtractOptions& options);

}  // namespace meshbrep
