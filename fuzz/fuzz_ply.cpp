// libFuzzer harness "ply": the ply reader on the bytes (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(ply)
