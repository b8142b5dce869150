// Shape mask scene (see mask.inc): a box less a sphere
#include "mask.inc"
difference { box { -1, 1 } sphere { 0, 1.25 } rotate <30, 40, 0> }
