// Shape mask scene (see mask.inc): difference of a union, cylinders drilled through
#include "mask.inc"
difference { union { box { -1, 1 } sphere { <0, 1, 0>, 0.8 } } cylinder { -2*x, 2*x, 0.45 } cylinder { -2*z, 2*z, 0.45 } rotate <-20, 25, 0> scale 0.8 }
