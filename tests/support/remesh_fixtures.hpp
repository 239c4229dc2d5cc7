// Hand-built BReps for the remesh tests: axis-aligned boxes whose sides are TFs (two MFs each),
// with the regions on both sides given, one shell per region. Only the tables remesh reads are
// filled (mesh, TF <-> MF, face_regions, shells, regions).
#pragma once

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "catalogue.hpp"
#include "util/vec3.hpp"
#include "meshbrep/brep.hpp"
#include "meshbrep/remesh.hpp"

namespace meshbrep::test {

// A report's verification problems, one per line (for INFO when a check fails).
inline std::string problems(const RemeshReport& r) {
    std::string s;
    for (const auto& p : r.problems) s += p + "\n";
    return s;
}

struct BoxBrepBuilder {
    Brep b;
    std::map<Point, MeshVertexId> index;
    std::vector<std::vector<std::pair<FaceId, bool>>> region_uses;  // per region: (TF, reversed)
    int subdivisions = 1;  // each side of a TF cut into n x n squares, 2 MFs each

    MeshVertexId vertex(const Point& p) {
        auto [it, fresh] = index.try_emplace(p, MeshVertexId(std::uint32_t(b.mesh.points.size())));
        if (fresh) b.mesh.points.push_back(p);
        return it->second;
    }
    RegionId region(Tag tag) {
        b.region_tag.push_back(tag);
        region_uses.emplace_back();
        return RegionId(std::uint32_t(b.region_tag.size() - 1));
    }
    // One TF: the parallelogram a b c d, its normal turned to point towards `front` side `toward`.
    FaceId quad(Point a, Point bb, Point c, Point d, std::array<double, 3> toward, RegionId front, RegionId back) {
        if (dot(cross(sub(bb, a), sub(c, a)), toward) < 0) std::swap(bb, d);
        (void)c;  // a parallelogram: c = b + d - a
        const FaceId f(std::uint32_t(b.face_regions.size()));
        const Point ab = sub(bb, a), ad = sub(d, a);
        auto at = [&](int i, int j) {
            const double s = double(i) / subdivisions, t = double(j) / subdivisions;
            return vertex({a[0] + s * ab[0] + t * ad[0], a[1] + s * ab[1] + t * ad[1], a[2] + s * ab[2] + t * ad[2]});
        };
        for (int i = 0; i < subdivisions; ++i)
            for (int j = 0; j < subdivisions; ++j) {
                const MeshVertexId p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
                for (auto tri : {std::array<MeshVertexId, 3>{p00, p10, p11}, std::array<MeshVertexId, 3>{p00, p11, p01}}) {
                    b.face_mesh_faces.push_item(MeshFaceId(std::uint32_t(b.mesh.triangles.size())));
                    b.mesh.triangles.push_back(tri);
                    b.mesh_face_face.push_back(f);
                }
            }
        b.face_mesh_faces.close_row();
        b.face_regions.push_back({front, back});
        b.face_surface_tag.push_back(kNoTag);
        if (back.valid()) region_uses[back.value].push_back({f, false});
        if (front.valid()) region_uses[front.value].push_back({f, true});
        return f;
    }
    // The six sides of box [lo, hi] facing `outside` (all of them, or those not in `skip_axis_side`:
    // axis*2 + (0 lo / 1 hi)).
    void box(Point lo, Point hi, RegionId inside, RegionId outside, std::vector<int> skip = {}) {
        const auto sides = box_sides(lo, hi);
        for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side) {
                if (std::find(skip.begin(), skip.end(), axis * 2 + side) != skip.end()) continue;
                const auto& q = sides[box_side_index(axis, side)];
                std::array<double, 3> out{0, 0, 0};
                out[axis] = side ? 1 : -1;
                quad(q[0], q[1], q[2], q[3], out, outside, inside);
            }
    }
    Brep finish() {
        for (std::size_t r = 0; r < region_uses.size(); ++r) {
            std::vector<FaceUse> uses;
            for (auto [f, rev] : region_uses[r]) uses.push_back({f, rev});
            const ShellId s = b.shell_uses.push_row(uses);
            b.shell_region.push_back(RegionId(std::uint32_t(r)));
            b.region_shells.push_row(std::vector<ShellId>{s});
            b.region_volume.push_back(0);
        }
        return b;
    }
};

// Gives TF i the surface tag tags[i] (kNoTag: none) and the tags their names.
inline Brep with_surface_tags(Brep b, const std::vector<Tag>& tags, const std::map<Tag, std::string>& names = {}) {
    for (std::size_t f = 0; f < tags.size() && f < b.face_surface_tag.size(); ++f) b.face_surface_tag[FaceId(std::uint32_t(f))] = tags[f];
    b.mesh.tag_names = names;
    return b;
}

// Unit cube [0,1]^3, one region with tag 7, one TF per side.
inline Brep cube_brep(Tag tag = 7) {
    BoxBrepBuilder bb;
    const RegionId r = bb.region(tag);
    bb.box(unit_cube.lo, unit_cube.hi, r, RegionId());
    return bb.finish();
}

// Two unit cubes side by side along x, tags 1 and 2, the interface x = 1 one TF (normal +x:
// front = region 1 (tag 2), back = region 0 (tag 1), DESIGN.md smaller-id rule).
//
//   +-----+-----+
//   |  1  |  2  |    x in [0,1] and [1,2]
//   +-----+-----+
inline Brep two_cubes_brep(int subdivisions = 1) {
    BoxBrepBuilder bb;
    bb.subdivisions = subdivisions;
    const RegionId a = bb.region(1), c = bb.region(2);
    bb.box(unit_cube.lo, unit_cube.hi, a, RegionId(), {1});
    bb.box(right_cube.lo, right_cube.hi, c, RegionId(), {0});
    bb.quad({1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}, {1, 0, 0}, c, a);
    return bb.finish();
}

// Box [0,3]^3 (tag 1) around a cavity [1,2]^3 filled by a second region (tag 2).
inline Brep nested_cubes_brep() {
    BoxBrepBuilder bb;
    const RegionId outer = bb.region(1), inner = bb.region(2);
    bb.box(outer_box.lo, outer_box.hi, outer, RegionId());
    bb.box(inner_box.lo, inner_box.hi, inner, outer);
    return bb.finish();
}

// Unit cube (tag 1) and a bar (tag 2) poking through its side x = 1: a self-intersecting surface.
inline Brep overlapping_boxes_brep() {
    BoxBrepBuilder bb;
    const RegionId a = bb.region(1), c = bb.region(2);
    bb.box({0, 0, 0}, {1, 1, 1}, a, RegionId());
    bb.box({0.5, 0.25, 0.25}, {1.5, 0.75, 0.75}, c, RegionId());
    return bb.finish();
}

}  // namespace meshbrep::test
