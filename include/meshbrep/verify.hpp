// Verifier of BRep invariants, run by `extract` and by the tests: every MF on exactly one TF, every
// bounding ME on exactly one TE, TE chains contiguous, loops closed head to tail on their face,
// every TEU accounting for one side of one bounding ME; shells and regions consistent when present.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "meshbrep/brep.hpp"

namespace meshbrep {

struct VerifyReport {
    std::vector<std::string> problems;  // one line per violated invariant, naming the entity ids
    bool ok() const { return problems.empty(); }
};

VerifyReport verify(const Brep& brep);

// verify() in two halves, for running the first beside the shells and regions stage (which writes
// only the shell and region tables and face_regions, none of which the first half reads):
// complex() checks everything up to the loops, finish() the shell and region tables and returns
// the report. The problems are those of verify(), the region-table sizes listed after the rest.
class SplitVerifier {
public:
    SplitVerifier();
    ~SplitVerifier();
    void complex(const Brep& brep);
    VerifyReport finish(const Brep& brep);

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace meshbrep
