// Shell verification (paper §9, DESIGN.md formulas) on each TS's mesh subcomplex: components,
// orientability, closedness, Euler characteristic, boundary cycles and genus. O(size of the shell).
#pragma once

#include "meshbrep/brep.hpp"

namespace meshbrep {

ShellCheck check_shell(const Brep& brep, ShellId shell);

// Fills brep.shell_checks for every shell.
void check_shells(Brep& brep);

}  // namespace meshbrep
