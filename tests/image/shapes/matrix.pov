// Shape mask scene (see mask.inc): a sheared, scaled box through matrix and transform
#include "mask.inc"
#declare T = transform { scale <1, 0.6, 1> rotate 30*y }
box { -1, 1 matrix <1, 0, 0, 0.5, 1, 0, 0, 0, 1, 0, 0, 0> transform { T } }
