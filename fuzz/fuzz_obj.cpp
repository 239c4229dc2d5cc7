// libFuzzer harness "obj": the obj reader on the bytes (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(obj)
