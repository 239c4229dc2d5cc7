// interface_pairs (interfaces.hpp): the TFs with a region on both sides, grouped by their tags.
#include "meshbrep/interfaces.hpp"

#include <cmath>
#include <map>

#include "meshbrep/plc.hpp"
#include "util/number_text.hpp"

namespace meshbrep {
namespace {

// A tag as the user wrote it: an integer in full, else as fmt prints it.
std::string tag_text(double t) {
    return t == std::floor(t) && std::abs(t) < 9e15 ? std::to_string(static_cast<long long>(t)) : fmt(t);
}

}  // namespace

std::vector<InterfacePair> interface_pairs(const Brep& brep) {
    std::map<std::pair<double, double>, InterfacePair> by_pair;
    for (FaceId f : brep.face_ids()) {
        const RegionPair sides = brep.face_regions[f];
        if (!sides.front.valid() || !sides.back.valid()) continue;
        const double a = region_attribute(brep, sides.front), b = region_attribute(brep, sides.back);
        InterfacePair& p = by_pair[{std::min(a, b), std::max(a, b)}];
        p.faces.push_back(f);
        for (MeshFaceId t : brep.face_mesh_faces[f]) {
            const auto& tri = brep.mesh.triangles[t];
            const Point &p0 = brep.mesh.points[tri[0]], &p1 = brep.mesh.points[tri[1]], &p2 = brep.mesh.points[tri[2]];
            const double u[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]}, v[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
            const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
            p.area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            ++p.triangles;
        }
    }
    std::vector<InterfacePair> out;
    for (auto& [key, p] : by_pair) {
        p.low = key.first, p.high = key.second;
        p.name = tag_text(p.low) + "|" + tag_text(p.high);
        out.push_back(std::move(p));
    }
    return out;
}

}  // namespace meshbrep
