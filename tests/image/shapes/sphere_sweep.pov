// Shape mask scene (see mask.inc): sphere sweeps along a linear spline (a corner and a
// shrinking radius), a Catmull-Rom cubic_spline and a b_spline.
#include "mask.inc"
sphere_sweep { linear_spline 4, <-2, -0.9, 0>, 0.25, <-1.4, 0.6, 0>, 0.15, <-0.9, -0.2, 0.3>, 0.3,
               <-0.7, 0.9, 0>, 0.1 }
sphere_sweep { cubic_spline 6, <0.5, 1.0, 0>, 0.35, <-0.5, 1.0, 0>, 0.25, <-0.5, 0.0, 0>, 0.15,
               <0.5, 0.0, 0>, 0.25, <0.5, 1.0, 0>, 0.15, <-0.5, 1.0, 0>, 0.1
               tolerance 0.01 rotate <-20, 30, 0> translate <0.6, -0.3, 0> }
sphere_sweep { b_spline 5, <0, -0.6, 0>, 0.1, <0.6, 0.4, 0.4>, 0.35, <1.2, -0.5, 0>, 0.3,
               <1.5, 0.6, -0.3>, 0.2, <2.0, 0.1, 0>, 0.05
               translate <0.2, -0.4, 0> }
