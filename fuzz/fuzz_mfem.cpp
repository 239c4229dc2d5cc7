// libFuzzer harness "mfem": the mfem reader on the bytes (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(mfem)
