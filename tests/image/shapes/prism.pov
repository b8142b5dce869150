// Shape mask scene (see mask.inc): a linear prism with a hole (two curves, even-odd), a
// quadratic one and a conic cubic one.
#include "mask.inc"
prism { -0.3, 0.3, 10, <-0.6, -0.6>, <0.6, -0.6>, <0.6, 0.6>, <-0.6, 0.6>, <-0.6, -0.6>,
        <-0.3, -0.3>, <0.3, -0.3>, <0.3, 0.3>, <-0.3, 0.3>, <-0.3, -0.3>
        rotate <-70, 0, 10> translate <-1.4, 0.3, 0> }
prism { quadratic_spline -0.4, 0.4, 6, <0, 0.6>, <0.6, 0>, <0, -0.6>, <-0.6, 0>, <0, 0.6>, <0.6, 0>
        rotate <-50, 30, 0> translate <0, 0.4, 0> }
prism { conic_sweep cubic_spline 0.3, 1.2, 7, <0, 0.6>, <0.6, 0>, <0, -0.6>, <-0.6, 0>, <0, 0.6>,
        <0.6, 0>, <0, -0.6> rotate <-20, 0, 0> translate <1.4, -0.9, 0> }
