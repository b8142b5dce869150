// Shape mask scene (see mask.inc): a tilted torus
#include "mask.inc"
torus { 1.2, 0.35 rotate <-60, 0, 20> }
