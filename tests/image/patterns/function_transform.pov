// Pattern test: a transform function (function { transform { T } }, as transforms.inc's
// vtransform declares one), its x component taken in a function pattern: the GLSL of the
// function row of the matrix against the point.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 angle 50 }
light_source { <3, 5, -4> rgb 1 }
#declare T = transform { rotate <0, 0, 30> scale <2, 1, 1> translate <0.3, 0, 0> }
#declare F = function { transform { T } }
plane { z, 0
    pigment { function { abs(sin(3 * F(x, y, z).x)) }
              color_map { [0 rgb <1, 0.3, 0>] [1 rgb <0, 0.3, 1>] } }
    finish { ambient 1 diffuse 0 } }
