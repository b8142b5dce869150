// Shape mask scene (see mask.inc): a sphere
#include "mask.inc"
sphere { <0.2, 0.1, 0>, 1.2 }
