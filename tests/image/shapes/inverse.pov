// Shape mask scene (see mask.inc): a box intersected with an inverse sphere
#include "mask.inc"
intersection { box { -1, 1 } sphere { 0, 1.2 inverse } rotate <-25, 30, 0> }
