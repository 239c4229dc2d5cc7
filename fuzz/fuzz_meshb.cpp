// libFuzzer harness "meshb": the Medit binary reader on the bytes (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(meshb)
