// Shape mask scene (see mask.inc): lathes of a linear, a quadratic and a cubic spline, and a
// Bézier ring.
#include "mask.inc"
lathe { 4, <0, 0>, <0.5, 0>, <0.3, 0.6>, <0.5, 1.2> translate <-1.6, -0.6, 0> }
lathe { quadratic_spline 5, <0, -0.2>, <0, 0>, <0.6, 0.3>, <0.2, 0.8>, <0.5, 1.3>
        rotate -30 * x translate <-0.5, -0.6, 0> }
lathe { cubic_spline 6, <0, -1>, <0.1, 0>, <0.6, 0.4>, <0.3, 0.8>, <0.45, 1.2>, <0, 2>
        translate <0.5, -0.6, 0> }
lathe { bezier_spline 8, <0.3, 0>, <0.3, 0.4>, <0.6, 0.4>, <0.6, 0>, <0.6, 0>, <0.6, -0.4>,
        <0.3, -0.4>, <0.3, 0> rotate <60, 0, 20> translate <1.6, 0.2, 0> }
