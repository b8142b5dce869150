// Shape mask scene (see mask.inc): clipped_by on a sphere (by a box: an open shell, its inside
// seen through the cut) and on a quartic helix clipped by a cylinder and two planes, both
// moved by the transforms written after clipped_by and not by those before.
#include "mask.inc"
sphere {
    0, 1
    translate 0.3 * y
    clipped_by { box { <-2, -2, -2>, <2, 0.7, 0.2> } }
    rotate <-30, 20, 0>
    translate <-1.1, 0, 0>
}
poly {
    4,
    < 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
      0, 0, 0, 0, 0, 0, -0.1666, 0, 1, 0,
      0, 0, 0, 0, 0, 0, 0, 0.5, 0, -1,
      0, 0, 0, 0, 0 >
    clipped_by {
        cylinder { <0, 0, -1>, <0, 0, 3>, 0.8 }
        plane { z, 1.4142 }
        plane { -z, 0 }
    }
    rotate -90 * x
    translate <1, -0.6, 0>
}
