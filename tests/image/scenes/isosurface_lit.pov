// Lit isosurfaces: normals from the function's differences (as POV-Ray's, of step `accuracy`)
// under a highlight, and the flat normals of the container where it closes them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0, 2, -6> look_at <0, 0, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 shadowless }
light_source { <6, 3, -4> color rgb 0.4 shadowless }
background { rgb <0.1, 0.1, 0.15> }
#declare F = finish { phong 0.7 phong_size 40 }
isosurface {
    function { f_torus(x, y, z, 0.6, 0.25) }
    contained_by { box { <-0.9, -0.3, -0.9>, <0.9, 0.3, 0.9> } }
    pigment { rgb <0.9, 0.3, 0.2> } finish { F }
    rotate <-50, 20, 0> translate -1.7 * x
}
isosurface {
    function { sqrt(x*x + y*y + z*z) - 0.7 + 0.06 * sin(9*x) * sin(9*y) * sin(9*z) }
    contained_by { box { -1, 1 } }
    max_gradient 2
    pigment { rgb <0.3, 0.8, 0.4> } finish { F }
}
isosurface {
    function { f_rounded_box(x, y, z, 0.2, 0.6, 0.6, 0.6) }
    contained_by { sphere { 0, 0.8 } }
    pigment { rgb <0.4, 0.5, 0.9> } finish { F }
    rotate <10, -30, 15> translate 1.7 * x
}
