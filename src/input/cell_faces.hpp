// The faces of each linear cell kind (Gmsh/VTK corner order), outward for a positively oriented
// cell; shared by the boundary extraction and the conservation checks. Tables only.
#pragma once

#include <span>

#include "meshbrep/mesh.hpp"

namespace meshbrep {

// Local faces of each cell kind, outward for a positively oriented cell (Gmsh/VTK corner order).
struct LocalFace {
    int n;
    int c[4];
};
constexpr LocalFace kTetFaces[] = {{3, {0, 2, 1}}, {3, {0, 1, 3}}, {3, {0, 3, 2}}, {3, {1, 2, 3}}};
constexpr LocalFace kHexFaces[] = {{4, {0, 3, 2, 1}}, {4, {4, 5, 6, 7}}, {4, {0, 1, 5, 4}},
                                   {4, {1, 2, 6, 5}}, {4, {2, 3, 7, 6}}, {4, {3, 0, 4, 7}}};
constexpr LocalFace kWedgeFaces[] = {{3, {0, 2, 1}}, {3, {3, 4, 5}}, {4, {0, 1, 4, 3}}, {4, {1, 2, 5, 4}},
                                     {4, {2, 0, 3, 5}}};
constexpr LocalFace kPyramidFaces[] = {{4, {0, 3, 2, 1}}, {3, {0, 1, 4}}, {3, {1, 2, 4}}, {3, {2, 3, 4}},
                                       {3, {3, 0, 4}}};

inline std::span<const LocalFace> local_faces(CellType t) {
    switch (t) {
        case CellType::tet: return kTetFaces;
        case CellType::hex: return kHexFaces;
        case CellType::wedge: return kWedgeFaces;
        case CellType::pyramid: return kPyramidFaces;
    }
    return {};
}

}  // namespace meshbrep
