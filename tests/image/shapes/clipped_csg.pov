// Shape mask scene (see mask.inc): clipped_by on CSG and on a mesh. A union cut by a plane
// (the surface of both children kept below it, open above), a difference cut by a sphere, and
// a mesh square with a round window cut by an inverted sphere.
#include "mask.inc"
union {
    sphere { 0, 0.7 }
    box { <0, -0.4, -0.4>, <1.1, 0.4, 0.4> }
    clipped_by { plane { <0.3, 1, 0>, 0.15 } }
    rotate <-30, 0, 0>
    translate <-1.6, 0.2, 0>
}
difference {
    box { -0.6, 0.6 }
    cylinder { -x, x, 0.3 }
    clipped_by { sphere { 0, 0.75 } }
    rotate <-20, 35, 0>
    translate <0.2, 0.5, 0>
}
mesh {
    triangle { <0, 0, 0>, <1.2, 0, 0>, <0, 1.2, 0> }
    triangle { <1.2, 0, 0>, <1.2, 1.2, 0>, <0, 1.2, 0> }
    clipped_by { sphere { <0.6, 0.6, 0>, 0.4 inverse } }
    rotate <0, 20, 0>
    translate <0.9, -1.2, 0>
}
