// libFuzzer harness "vtk": the vtk reader on the bytes (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(vtk)
