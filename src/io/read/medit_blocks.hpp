// The element blocks of the Medit (GMF) format that meshbrep reads, shared by the ASCII `.mesh`
// and the binary `.meshb` readers: the keyword, its binary code (libMeshb's GmfKwdCod) and the
// kind of its rows (vertex indices per row; a ref follows each row).
#pragma once

#include "io/cell_kinds.hpp"

namespace meshbrep::io {

struct MeditBlock {
    const char* keyword;
    int code;
    ElementKind kind;
};

inline const MeditBlock kMeditBlocks[] = {
    {"Triangles", 6, facet_kind(3, 3, "tri3")},
    {"Quadrilaterals", 7, facet_kind(4, 4, "quad4")},
    {"Tetrahedra", 8, cell_kind(CellType::tet, 4, "tet4")},
    {"Hexahedra", 10, cell_kind(CellType::hex, 8, "hex8")},
    {"Prisms", 9, cell_kind(CellType::wedge, 6, "wedge6")},
    {"Pyramids", 49, cell_kind(CellType::pyramid, 5, "pyramid5")},
    {"TrianglesP2", 24, facet_kind(3, 6, "tri6")},
    {"QuadrilateralsQ2", 27, facet_kind(4, 9, "quad9")},
    {"TetrahedraP2", 30, cell_kind(CellType::tet, 10, "tet10")},
    {"HexahedraQ2", 33, cell_kind(CellType::hex, 27, "hex27")},
    {"Edges", 5, skipped_kind(2, "line2")},
    {"EdgesP2", 25, skipped_kind(3, "line3")},
};

}  // namespace meshbrep::io
