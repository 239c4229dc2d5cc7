// The catalogue of solids the tests build in code: one corner numbering and one list of outward
// sides for a box, and the named boxes of the solids several test families share. Every fixture
// family (soups, hand-filled BReps for the shells, remesh and writer tests) builds its boxes from
// here, each in its own representation.
//
//        6-------7        corner i of box [lo, hi] = (x_{i&1}, y_{(i>>1)&1}, z_{(i>>2)&1}),
//       /|      /|        x_0 = lo[0], x_1 = hi[0], and so on. Each side lists its corners
//      4-------5 |        counter-clockwise seen from outside (its normal points out of the
//      | 2-----|-3        box), in the order -z, +z, -y, +y, -x, +x.
//      |/      |/
//      0-------1
#pragma once

#include <array>

#include "meshbrep/mesh.hpp"

namespace meshbrep::test {

inline Point box_corner(const Point& lo, const Point& hi, int i) {
    return {i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]};
}

// Corner indices of the six sides, counter-clockwise seen from outside: -z, +z, -y, +y, -x, +x.
inline constexpr std::array<std::array<int, 4>, 6> kBoxSides = {
    {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
// The side of kBoxSides on axis a (0 = x), at its low (s = 0) or high (s = 1) end.
inline constexpr int box_side_index(int axis, int s) { return 2 * (2 - axis) + s; }

// The six sides as corner points, in the order of kBoxSides.
inline std::array<std::array<Point, 4>, 6> box_sides(const Point& lo, const Point& hi) {
    std::array<std::array<Point, 4>, 6> out{};
    for (int s = 0; s < 6; ++s)
        for (int c = 0; c < 4; ++c) out[s][c] = box_corner(lo, hi, kBoxSides[s][c]);
    return out;
}

struct Box {
    Point lo, hi;
};

// The named boxes: the unit cube; two cubes side by side sharing the face x = 1; a box [0,3]^3
// around a box [1,2]^3 (nested cubes, or a box with a void).
//   +-----+-----+
//   |  L  |  R  |    unit_cube = L, right_cube = R
//   +-----+-----+    x = 0, 1, 2
inline constexpr Box unit_cube{{0, 0, 0}, {1, 1, 1}};
inline constexpr Box right_cube{{1, 0, 0}, {2, 1, 1}};
inline constexpr Box outer_box{{0, 0, 0}, {3, 3, 3}};
inline constexpr Box inner_box{{1, 1, 1}, {2, 2, 2}};

}  // namespace meshbrep::test
