// The BRep rebuilt on a remeshed surface with the old one's features, and checked to be the old
// one (resurface.hpp). O(#MF log #MF).
#include "meshbrep/resurface.hpp"

#include <algorithm>
#include <cmath>

#include "meshbrep/errors.hpp"
#include "meshbrep/shell_checks.hpp"
#include "util/vec3.hpp"

namespace meshbrep {

Resurfaced rebuild_on_surface(const RemeshedSurface& s, const Brep& old, const ExtractOptions& options) {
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
    for (RegionId r : b.region_ids()) {
        b.region_volume[r] = region_volume_from_shells(b, r);
        const double was_volume = old.region_volume.size() > r.value ? old.region_volume[r] : 0.0;
        out.region_volume_change.push_back(was_volume != 0 ? b.region_volume[r] / was_volume - 1 : 0.0);
    }
    return out;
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
