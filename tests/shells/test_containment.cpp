// shell_containment on nested and side-by-side boxes: the containers of each tested shell, by ray
// parity with exact predicates.
#include <catch2/catch.hpp>

#include "meshbrep/containment.hpp"
#include "shell_fixtures.hpp"

using namespace meshbrep;
using namespace shells_test;

namespace {

// Boxes as separate candidate shells (their triangles 12 each, in order); each is tested from
// beside its triangles k0 and k1, on the inside (the fixture boxes have outward normals).
ContainmentResult run(const Soup& s, std::size_t nboxes, bool inside = true, std::uint32_t k0 = 0, std::uint32_t k1 = 5) {
    SurfaceMesh m;
    for (auto p : s.points) m.points.push_back(p);
    for (auto t : s.tris) m.triangles.push_back({MeshVertexId(t[0]), MeshVertexId(t[1]), MeshVertexId(t[2])});
    CsrList<ShellId, MeshFaceId> cand;
    CsrList<ShellId, RayOrigin> orig;
    for (std::uint32_t b = 0; b < nboxes; ++b) {
        for (std::uint32_t k = 0; k < 12; ++k) cand.push_item(MeshFaceId(12 * b + k));
        cand.close_row();
        orig.push_item({MeshFaceId(12 * b + k0), !inside});
        orig.push_item({MeshFaceId(12 * b + k1), !inside});
        orig.close_row();
    }
    return shell_containment(m, cand, orig);
}

std::vector<std::uint32_t> row(const ContainmentResult& r, std::uint32_t s) {
    std::vector<std::uint32_t> out;
    for (auto x : r.containers[ShellId(s)]) out.push_back(x.value);
    return out;
}

}  // namespace

TEST_CASE("three nested boxes and one beside them", "[containment]") {
    //  +-----------------+  +---+
    //  | 0 +---------+   |  | 3 |
    //  |   | 1 +---+ |   |  +---+
    //  |   |   | 2 | |   |
    Soup s = box(0, 0, 0, 10, 10, 10);
    s.add(box(2, 2, 2, 8, 8, 8));
    s.add(box(4, 4, 4, 6, 6, 6));
    s.add(box(12, 0, 0, 13, 1, 1));
    auto r = run(s, 4);
    CHECK(r.undecided == 0);
    CHECK(r.recasts == 0);
    CHECK(row(r, 0).empty());
    CHECK(row(r, 1) == std::vector<std::uint32_t>{0});
    CHECK(row(r, 2) == std::vector<std::uint32_t>{0, 1});
    CHECK(row(r, 3).empty());
    // from the outer side of each box: the point beside box 1's outside is still inside box 0
    auto o = run(s, 4, false);
    CHECK(row(o, 0).empty());
    CHECK(row(o, 1) == std::vector<std::uint32_t>{0});
    CHECK(row(o, 2) == std::vector<std::uint32_t>{0, 1});
}

TEST_CASE("boxes sharing a face do not contain each other", "[containment]") {
    // welded: box 1 loses its two x = 1 triangles (duplicates of box 0's triangles 10, 11), so the
    // shared face is two MFs in both candidates; rays cast from beside them ignore their own MF
    Soup w = box(meshbrep::test::unit_cube);
    w.add(box(meshbrep::test::right_cube));
    w = welded(w);
    REQUIRE(w.tris.size() == 22);
    SurfaceMesh m;
    for (auto p : w.points) m.points.push_back(p);
    for (auto t : w.tris) m.triangles.push_back({MeshVertexId(t[0]), MeshVertexId(t[1]), MeshVertexId(t[2])});
    CsrList<ShellId, MeshFaceId> cand;
    for (std::uint32_t k = 0; k < 12; ++k) cand.push_item(MeshFaceId(k));
    cand.close_row();
    for (std::uint32_t k = 10; k < 22; ++k) cand.push_item(MeshFaceId(k));
    cand.close_row();
    CsrList<ShellId, RayOrigin> orig;
    orig.push_item({MeshFaceId(10), false});  // box 0 from inside: against the outward normal
    orig.close_row();
    orig.push_item({MeshFaceId(11), true});  // box 1 from inside: box 0's normal points into it
    orig.close_row();
    auto r = shell_containment(m, cand, orig);
    CHECK(r.undecided == 0);
    CHECK(row(r, 0).empty());
    CHECK(row(r, 1).empty());
    // from the other side of the shared face: inside the other box
    CsrList<ShellId, RayOrigin> flip;
    flip.push_item({MeshFaceId(10), true});
    flip.close_row();
    flip.push_item({MeshFaceId(11), false});
    flip.close_row();
    auto f = shell_containment(m, cand, flip);
    CHECK(row(f, 0) == std::vector<std::uint32_t>{1});
    CHECK(row(f, 1) == std::vector<std::uint32_t>{0});
}
