// Shape mask scene (see mask.inc): text with kerning, holes and an offset, turned
#include "mask.inc"
text { ttf "timrom.ttf" "AVo%g" 0.4, <0.05, 0.02, 0> scale 1.1 translate <-1.7, -0.3, 0> rotate <-20, 25, 0> }
