// Shape mask scene (see mask.inc): isosurfaces of functions.inc's internal functions, of a
// declared user function and of a pattern function, closed by box and sphere containers
// where the function is below its threshold, and one left open.
#include "mask.inc"
#include "functions.inc"
#declare Wobble = function(a, b, c) { sqrt(a*a + b*b + c*c) - 0.6 + 0.08 * sin(8*a) * sin(8*b) }
#declare Bumps = function { pattern { bozo scale 0.25 } }
// A rounded box cut by its container: the caps are the container's faces.
isosurface {
    function { f_rounded_box(x, y, z, 0.15, 0.6, 0.5, 0.5) }
    contained_by { box { <-0.7, -0.6, -0.6>, <0.7, 0.35, 0.6> } }
    rotate <-25, 30, 0> translate <-1.4, 0.6, 0>
}
// A cylinder through a sphere container, capped on the sphere.
isosurface {
    function { sqrt(x*x + z*z) - 0.45 }
    contained_by { sphere { 0, 0.75 } }
    rotate <40, 0, 30> translate <0.2, 0.7, 0>
}
// A declared function with a threshold.
isosurface {
    function { Wobble(x, y, z) }
    threshold 0.1
    contained_by { box { -1, 1 } }
    max_gradient 2
    translate <1.6, 0.6, 0>
}
// Noise: a sphere roughened by a pattern function.
isosurface {
    function { f_sphere(x, y, z, 0.55) - Bumps(x, y, z) * 0.25 }
    contained_by { box { -0.9, 0.9 } }
    max_gradient 3
    translate <-1.2, -0.9, 0>
}
// An open slanted plane: its container's faces are not drawn (closed, it would be a wedge).
isosurface {
    function { y - 0.3 * x }
    contained_by { box { -0.6, 0.6 } }
    open
    rotate <-35, 20, 0> translate <1.3, -0.9, 0>
}
