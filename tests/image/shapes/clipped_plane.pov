// Shape mask scene (see mask.inc): planes clipped by finite objects: a tilted plane cut to a
// sphere (a disc) and a plane cut to a box less a cylinder.
#include "mask.inc"
plane { y, 0 clipped_by { sphere { 0, 0.9 } } rotate <-50, 0, 20> translate -1.1 * x }
plane { z, 0
        clipped_by { box { <-0.8, -0.7, -1>, <0.8, 0.7, 1> } }
        clipped_by { cylinder { -2 * z, 2 * z, 0.4 inverse } }
        rotate <0, 30, 10> translate 1.1 * x }
