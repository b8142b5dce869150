// Shape mask scene (see mask.inc): julia_fractal in both algebras: a quaternion z² and z³ (as
// in scenes/objects/fractal1.pov) and a hypercomplex z² (fractal4.pov), transformed as whole
// objects.
#include "mask.inc"
julia_fractal {
    <-0.083, 0.0, -0.83, -0.025>
    quaternion sqr
    max_iteration 8
    precision 100
    scale 0.55 rotate <0, 30, 0> translate <-1.4, 0.75, 0>
}
julia_fractal {
    <-0.03, 0.5, -0.2, -0.5>
    quaternion cube
    max_iteration 8
    precision 100
    scale 0.6 rotate <20, 0, 0> translate <1.3, 0.8, 0>
}
julia_fractal {
    <-0.745, 0, 0.113, 0.05>
    hypercomplex
    max_iteration 9
    precision 100
    scale <0.45, 0.8, 0.45> rotate <0, 0, 90> translate <-1.1, -0.9, 0>
}
