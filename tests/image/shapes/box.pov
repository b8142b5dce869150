// Shape mask scene (see mask.inc): a rotated box
#include "mask.inc"
box { <-1, -0.8, -0.6>, <1, 0.8, 0.6> rotate <20, 35, 0> }
