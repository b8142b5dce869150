// Shape mask scene (see mask.inc): an infinite quadric cylinder (x² + z² = 0.64, along y) cut
// by a box in an intersection, and an ellipsoid quadric beside it.
#include "mask.inc"
intersection {
    quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.64 }
    box { <-2, -1, -2>, <2, 0.8, 2> }
    rotate <30, 0, -25>
    translate -0.9 * x
}
quadric { <4, 1, 2.25>, <0, 0, 0>, <0, 0, 0>, -1 rotate 40 * z translate 1.3 * x }
