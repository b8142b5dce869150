// Shape mask scene (see mask.inc): a triangle
#include "mask.inc"
triangle { <-1.6, -1, 0>, <1.5, -0.8, 0.5>, <0.1, 1.3, -0.3> }
