// Tiny meshes built in code for the tests (each drawn or described where it is built), input
// scramblers (shuffle, random flips, rigid motion) and partition comparison by coordinates.
#pragma once

#include <array>
#include <set>
#include <string>
#include <vector>

#include "meshbrep/brep.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/mesh.hpp"

namespace meshbrep::test {

SurfaceMesh make_mesh(const std::vector<Point>& points, const std::vector<std::array<std::uint32_t, 3>>& triangles);

// Axis-aligned box [0,sx]x[0,sy]x[0,sz], each side split into a grid of quads (two triangles
// each), normals outward. box(1, 1, 1) is the 12-triangle cube.
SurfaceMesh box(int nx, int ny, int nz, Point size = {1, 1, 1});
inline SurfaceMesh cube() { return box(1, 1, 1); }
// Closed cylinder about z: radius r, height h, n segments around, m rows up; caps are fans about a
// centre vertex. Normals outward.
SurfaceMesh cylinder(int n, int m, double r = 1, double h = 2);
// UV sphere of radius r (n_lat bands, n_lon segments, pole fans), normals outward.
SurfaceMesh sphere(int n_lat, int n_lon, double r = 1);
// Torus about z (major radius R, minor r), consistently oriented.
SurfaceMesh torus(int n_major, int n_minor, double R = 3, double r = 1);
// Möbius strip (§10.1): n quads around, m quads across, triangles in regular order (quad by quad
// around the strip); the last row of quads is glued to the first one upside down.
SurfaceMesh moebius(int n, int m, double R = 3, double width = 1);
// Twisted ring (§10.2): a ring of square cross-section about z, n segments around, the section
// turning by 90 degrees over one revolution so that section n is section 0 with its corners shifted
// by one. Its 4 sides join into one strip, its 4 corner creases into one closed curve.
SurfaceMesh twisted_ring(int n, double R = 4, double half_width = 0.5);
// Spiral of Fig. 3: a ruled strip between the plane spiral S(t) = ((2+t) cos 2 pi t, (2+t) sin 2 pi t, 0),
// t in [0, turns], and the axis segment C from P=(0,0,0) to Q=(0,0,2); the point of C a string goes to
// runs P->Q, Q->P, P->Q, ... one pass per turn, so C is shared by every turn (a non-manifold ME
// chain) and the strip's one loop uses it once per turn. n strings per turn, m quads per string.
SurfaceMesh spiral(int turns, int n, int m);

// Scrambled copy of a mesh: triangles and vertices permuted and each triangle's corners rotated
// (when SHUFFLE), random triangles reversed (FLIP), moved by a random rotation and translation
// (MOVE). original[v] is the position of vertex v before the motion, to compare partitions.
struct Scrambled {
    SurfaceMesh mesh;
    std::vector<Point> original;
};
Scrambled scramble(const SurfaceMesh& mesh, unsigned seed, bool shuffle = true, bool flip = true, bool move = true);

// The TF partition as sets of triangles, each triangle as its sorted corner positions (LABEL[v]
// for vertex v; default: the BRep mesh's coordinates). Independent of ids and orientation.
using Triangle = std::array<Point, 3>;
using Partition = std::set<std::set<Triangle>>;
Partition partition(const Brep& brep, const std::vector<Point>* label = nullptr);

// The set of TE chains, each as the sorted list of its MEs' endpoint positions.
using Segment = std::array<Point, 2>;
std::set<std::set<Segment>> edge_partition(const Brep& brep, const std::vector<Point>* label = nullptr);

// Number of times TE is used in loop L, and with which orientations (same, reversed).
std::array<int, 2> uses_of(const Brep& brep, LoopId l, EdgeId te);

inline ExtractOptions options(double crease_deg, double corner_deg = 45) {
    ExtractOptions o;
    o.crease_deg = crease_deg;
    o.corner_deg = corner_deg;
    return o;
}

// TV, TE, TL, TF counts only (shells and regions are another stage's).
inline Summary faces_edges(const Brep& b) {
    Summary s = summary(b);
    s.ts = s.tr = 0;
    return s;
}

std::string data_path(const std::string& relative);  // MESHBREP_TEST_DATA / relative

}  // namespace meshbrep::test

#include <catch2/catch.hpp>
namespace Catch {
template <>
struct StringMaker<meshbrep::Summary> {
    static std::string convert(const meshbrep::Summary& s) {
        return "{tv " + std::to_string(s.tv) + ", te " + std::to_string(s.te) + ", tl " + std::to_string(s.tl) + ", tf " +
               std::to_string(s.tf) + ", ts " + std::to_string(s.ts) + ", tr " + std::to_string(s.tr) + "}";
    }
};
}  // namespace Catch
