// libFuzzer harness "stl": the stl reader on the bytes (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(stl)
