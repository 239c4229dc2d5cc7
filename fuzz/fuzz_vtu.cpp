// libFuzzer harness "vtu": the vtu reader on the bytes (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(vtu)
