// MAKE_TL (paper §6): the loops of each TF, head to tail, oriented so that the face lies to the left
// when looking against its normal. A TE may be used several times in one loop, either way round;
// a TF may have no loop. Fills loop_uses, loop_face and face_loops of BREP.
#pragma once

#include "meshbrep/brep.hpp"

namespace meshbrep {

void make_loops(Brep& brep);

}  // namespace meshbrep
