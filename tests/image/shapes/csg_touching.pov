// Shape mask scene (see mask.inc): CSG where mesh booleans cannot work, so surfaces are
// classified by the shapes' inside tests: a sphere sweep (its mesh intersects itself) cut by
// a box, and a box less a box that shares its front face (the faces only touch).
#include "mask.inc"
difference {
  sphere_sweep { cubic_spline 6, <0.5, 1.0, 0>, 0.35, <-0.5, 1.0, 0>, 0.25, <-0.5, 0.0, 0>, 0.15,
                 <0.5, 0.0, 0>, 0.25, <0.5, 1.0, 0>, 0.15, <-0.5, 1.0, 0>, 0.1 }
  box { <-1, 0.5, -1>, <0, 2, 0> }
  rotate <-20, 30, 0> translate <-1.0, -0.4, 0>
}
difference {
  box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> }
  box { <-0.3, -0.3, -0.6>, <0.3, 0.8, 0> }
  rotate <-25, 35, 0> translate <1.2, 0, 0>
}
