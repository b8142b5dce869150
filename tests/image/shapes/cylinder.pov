// Shape mask scene (see mask.inc): a closed cylinder at a slant
#include "mask.inc"
cylinder { <-1.3, -0.6, 0>, <1.2, 0.7, 0.4>, 0.6 }
