// Shape mask scene (see mask.inc): bicubic patches as POV-Ray draws them, the triangles of
// their halvings: a saddle halved to a flatness, a curled sheet halved a fixed number of
// times, and a coarse one of two triangles.
#include "mask.inc"
#declare Sheet = bicubic_patch { type 1 flatness 0.02 u_steps 4 v_steps 4
    < 0.0, 0.0, 2.0>, < 1.0, 0.0, 0.0>, < 2.0, 0.0, 0.0>, < 3.0, 0.0, -2.0>,
    < 0.0, 1.0, 0.0>, < 1.0, 1.0, 0.0>, < 2.0, 1.0, 0.0>, < 3.0, 1.0,  0.0>,
    < 0.0, 2.0, 0.0>, < 1.0, 2.0, 0.0>, < 2.0, 2.0, 0.0>, < 3.0, 2.0,  0.0>,
    < 0.0, 3.0, 2.0>, < 1.0, 3.0, 0.0>, < 2.0, 3.0, 0.0>, < 3.0, 3.0, -2.0> }
object { Sheet translate <-1.5, -1.5, 0> scale 0.45 rotate <-30, 40, 0> translate <-1.2, 0.4, 0> }
bicubic_patch { type 0 u_steps 3 v_steps 2
    <0, 0, 0>, <1, 1.5, 0>, <2, -1.5, 0>, <3, 0, 0>,
    <0, 0, 1>, <1, 2.5, 1>, <2, 0.5, 1>, <3, 0.5, 1>,
    <0, 1, 2>, <1, 2, 2>, <2, 1, 2>, <3, 1.5, 2>,
    <0, 0, 3>, <1, 0, 3>, <2, 0, 3>, <3, 0, 3>
    translate <-1.5, 0, -1.5> scale 0.4 rotate <-50, 20, 0> translate <1.1, 0.3, 0>
}
object { Sheet translate <-1.5, -1.5, 0> scale 0.35 rotate <20, -30, 10> translate <0, -0.9, 0> }
