// libFuzzer harness "msh": the msh reader on the bytes (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(msh)
