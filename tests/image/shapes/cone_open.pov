// Shape mask scene (see mask.inc): an open frustum
#include "mask.inc"
cone { <-1.3, 0, 0>, 0.9, <1.2, 0.3, 0>, 0.35 open rotate 35*y }
