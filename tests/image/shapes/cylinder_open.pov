// Shape mask scene (see mask.inc): an open cylinder: its inside shows
#include "mask.inc"
cylinder { <0, -0.8, 0>, <0, 0.8, 0>, 1 open rotate <-50, 0, 15> }
