// Shape mask scene (see mask.inc): a sphere cut to a box
#include "mask.inc"
intersection { sphere { 0, 1.3 } box { -1, 1 } rotate <30, 40, 0> }
