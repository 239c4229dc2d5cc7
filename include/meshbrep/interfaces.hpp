// The surfaces between materials, grouped by the pair of region tags they separate: what
// `extract --interfaces` writes. A TF is an interface when it has a region on both sides; its pair
// is (smaller tag, larger tag) of those regions (region_attribute: the TR index + 1 where the input
// had no tags), named "A|B". Written oriented from A to B: every triangle's normal points into
// the region tagged B.
#pragma once

#include <string>
#include <vector>

#include "meshbrep/brep.hpp"

namespace meshbrep {

struct InterfacePair {
    double low = 0, high = 0;     // the two region tags, low <= high
    std::string name;             // "low|high"
    std::vector<FaceId> faces;    // its TFs, ascending
    std::size_t triangles = 0;
    double area = 0;
};

// Every pair with at least one TF, in ascending (low, high).
std::vector<InterfacePair> interface_pairs(const Brep& brep);

// The formats write_interfaces knows, by extension: .stl (ASCII, one solid per pair, named after
// it), .obj (a group per pair), .vtu (triangles with cell data pair, face, back_tag = low,
// front_tag = high), .msh (MSH 2.2 ASCII: a physical surface per pair, numbered from 1 in the order
// of PAIRS and named after it; the elementary tag is the TF id + 1). Only the points the
// interfaces use are written. Throws IoError; an unknown extension is an IoError naming it.
bool is_interfaces_output(const std::string& path);
void write_interfaces(const std::string& path, const Brep& brep, const std::vector<InterfacePair>& pairs);

}  // namespace meshbrep
