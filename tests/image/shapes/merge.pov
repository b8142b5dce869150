// Shape mask scene (see mask.inc): a merge
#include "mask.inc"
merge { sphere { <-0.4, 0, 0>, 0.9 } sphere { <0.6, 0.3, 0>, 0.8 } }
