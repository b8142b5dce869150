// Shape mask scene (see mask.inc): a smooth triangle
#include "mask.inc"
smooth_triangle { <-1.2, -1.1, 0.2>, <0, 0, -1>, <1.6, -0.2, 0>, <0.3, 0.2, -1>, <-0.4, 1.2, -0.4>, <0, 1, -1> }
