// Shape mask scene (see mask.inc): a union of overlapping shapes
#include "mask.inc"
union { sphere { <-0.7, 0, 0>, 0.8 } box { <0, -0.7, -0.5>, <1.5, 0.5, 0.5> } cylinder { <-1.5, -1, 0>, <1.5, -1, 0>, 0.15 } rotate 20*y }
