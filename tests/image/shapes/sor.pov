// Shape mask scene (see mask.inc): a closed and an open surface of revolution.
#include "mask.inc"
sor { 6, <0, -0.2>, <0.6, 0>, <0.3, 0.5>, <0.7, 0.9>, <0.2, 1.4>, <0.4, 1.6>
      translate <-0.9, -0.7, 0> }
sor { 5, <0.5, -1>, <0.4, 0>, <0.8, 0.6>, <0.3, 1.2>, <0.5, 2> open
      rotate <-40, 0, 30> translate <0.9, -0.3, 0> }
