// Self-intersection test of a PLC's facets (plc_check.cpp), exposed for the tests that compare its
// floating-point filter with the exact predicates alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "meshbrep/plc.hpp"

namespace meshbrep::detail {

// Pairs of facets (indices into plc.facets, smaller first, sorted) whose triangles intersect other
// than in the corners and edges they share; at most max_pairs. filter = false skips the
// floating-point separation filter (every box-overlapping pair goes to the exact tests).
std::vector<std::pair<std::uint32_t, std::uint32_t>> self_intersections(const Plc& plc, std::size_t max_pairs,
                                                                        bool filter = true);

}  // namespace meshbrep::detail
