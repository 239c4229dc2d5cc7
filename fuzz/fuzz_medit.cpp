// libFuzzer harness "medit": the medit reader on the bytes (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(medit)
