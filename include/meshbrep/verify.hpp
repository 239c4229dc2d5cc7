// Verifier of BRep invariants, run by `extract` and by the tests: every MF on exactly one TF, every
// bounding ME on exactly one TE, TE chains contiguous, loops closed head to tail on their face,
// every TEU accounting for one side of one bounding ME; shells and regions consistent when present.
#pragma once

#include <string>
#include <vector>

#include "meshbrep/brep.hpp"

namespace meshbrep {

struct VerifyReport {
    std::vector<std::string> problems;  // one line per violated invariant, naming the entity ids
    bool ok() const { return problems.empty(); }
};

VerifyReport verify(const Brep& brep);

}  // namespace meshbrep
