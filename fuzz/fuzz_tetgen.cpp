// libFuzzer harness "tetgen": TetGen .node with its .ele/.face after #@ele / #@face lines (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(tetgen)
