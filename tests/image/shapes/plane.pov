// Shape mask scene (see mask.inc): a plane to the horizon, tilted
#include "mask.inc"
plane { <0.15, 1, 0>, -0.8 }
