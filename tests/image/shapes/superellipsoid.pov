// Shape mask scene (see mask.inc): a box-like and a star-like superellipsoid.
#include "mask.inc"
superellipsoid { <0.25, 0.5> scale 0.8 rotate <30, 40, 0> translate -1.1 * x }
superellipsoid { <2.2, 1.6> scale <0.9, 0.7, 0.9> rotate <-20, 10, 30> translate 1.1 * x }
