// Shell verification (paper §9, DESIGN.md formulas) on each TS's mesh subcomplex: components,
// orientability, closedness, Euler characteristic, boundary cycles and genus. O(size of the shell)
// with the BRep's mesh edges (built here when a hand-filled BRep has none).
#pragma once

#include "meshbrep/brep.hpp"

namespace meshbrep {

ShellCheck check_shell(const Brep& brep, ShellId shell);

// Fills brep.shell_checks for every shell.
void check_shells(Brep& brep);

// Signed volume enclosed by a shell's uses (divergence theorem): positive when its uses face out of
// a region around it (an outer shell), negative for a void or inclusion, 0 for a sheet used twice.
double shell_volume(const Brep& brep, ShellId shell);
// Sum of shell_volume over the region's shells: the region's volume, to compare with its cells.
double region_volume_from_shells(const Brep& brep, RegionId region);

}  // namespace meshbrep
