// libFuzzer harness "abaqus": the abaqus reader on the bytes (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(abaqus)
