// Shape mask scene (see mask.inc): a sphere cut by a plane
#include "mask.inc"
intersection { sphere { 0, 1.3 } plane { <1, 1, -0.5>, 0.3 } }
