// Shared by the BRep writers (MSH, VTU): checks that the BRep tables (and the optional volume
// cells) are consistent before anything is written, and maps surface MVs to output nodes. O(n).
#pragma once

#include <cstdint>
#include <vector>

#include "meshbrep/write_brep.hpp"

namespace meshbrep::io {

struct OutputNodes {
    const VolumeMesh* volume = nullptr;       // null: the output nodes are brep.mesh.points
    std::size_t count = 0;                    // number of output nodes
    std::vector<std::uint32_t> surface_node;  // surface MV -> output node
};

// Throws InvalidInput naming the first inconsistent table entry.
OutputNodes output_nodes(const Brep& brep, const VolumeCells* volume);

}  // namespace meshbrep::io
