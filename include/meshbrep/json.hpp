// BRep JSON of DESIGN.md ("schema_version": 1): summary, options, mesh (coordinates in shortest
// round-trip form, i.e. full double precision; for polygon input also triangle_polygon, the input
// polygon of each triangle), vertices, edges, loops, faces, shells, regions.
// Ids are positions in their arrays; null stands for "outside" / "no tag". Streams, O(size).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/spatial_order.hpp"

namespace meshbrep {

struct JsonOptions {
    double crease_deg = 30.0;  // written under "options", as used to build the BRep
    double corner_deg = 45.0;
    std::vector<std::string> notes;  // written under "notes"
    // Polygon input: the input polygon of every MF, written as mesh.triangle_polygon, and the
    // order the MFs were built in (ExtractResult::order), as options.order. Null: neither (volume input).
    const IdVector<MeshFaceId, PolygonId>* triangle_polygon = nullptr;
    TriangleOrder order = TriangleOrder::input;
    // ExtractResult::features: written as options.features when the features were given with the
    // mesh (empty or "angles": not written, the angles above made them).
    std::string features;
};

void write_brep_json(std::ostream& out, const Brep& brep, const JsonOptions& options = {});
// Throws IoError(path, 0, ...) when the file cannot be written.
void write_brep_json(const std::string& path, const Brep& brep, const JsonOptions& options = {});

}  // namespace meshbrep
