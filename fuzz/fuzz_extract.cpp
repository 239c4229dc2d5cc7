// libFuzzer harness "extract": bytes -> surface reader (by content) -> extract_soup -> verify (body in harness.hpp).
#include "harness.hpp"

MESHBREP_FUZZ_ENTRY(extract)
