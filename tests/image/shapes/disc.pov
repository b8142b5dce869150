// Shape mask scene (see mask.inc): a disc with a hole
#include "mask.inc"
disc { <0, 0, 0>, <0.3, 1, -0.6>, 1.5, 0.6 }
