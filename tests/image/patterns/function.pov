// Pattern test: function patterns. A plane of arithmetic, mod, select, abs and a comparison whose
// value passes 1 (POV-Ray keeps the fraction); a box of the gamma-correcting macro of the 3.7
// sample scenes (an average of three functions of a pigment function's channels, powered); a
// sphere of a declared function of two parameters mixed by a checker's pattern function; a sky
// of a function of the direction.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -7> look_at <0, 1.2, 0> right x*4/3 angle 62 }
light_source { <-4, 8, -6> color rgb 1 }
#macro Gamma_Pigment(Orig_Pig, New_G)
  #local Pig_fn = function { pigment { Orig_Pig } }
  pigment { average pigment_map {
    [function { pow(Pig_fn(x, y, z).x, New_G) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [function { pow(Pig_fn(x, y, z).y, New_G) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [function { pow(Pig_fn(x, y, z).z, New_G) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }] } }
#end
#declare Wave = function(a, b) { sin(a * 4) * cos(b * 3) * 0.5 + 0.5 }
#declare Chk = function { pattern { checker scale 0.5 } }
sky_sphere { pigment { function { abs(y) * 2 + 0.1 * (x > 0) }
  color_map { [0 rgb <0.9, 0.6, 0.4>] [1 rgb <0.2, 0.3, 0.8>] } } }
plane { y, 0
  pigment { function { mod(abs(x), 1.5) * 0.6 + select(z - 1, 0.2, 0.7) }
            color_map { [0 rgb <0.9, 0.9, 0.7>] [0.5 rgb <0.7, 0.2, 0.1>] [1 rgb <0.1, 0.3, 0.2>] } }
  finish { ambient 0.15 diffuse 0.8 } }
box { <-1, 0, -1>, <1, 2, 1>
  texture { Gamma_Pigment(pigment { onion color_map { [0 rgb <0.9, 0.7, 0.2>] [1 rgb <0.2, 0.1, 0.6>] }
                                    scale 0.4 rotate z*30 translate <0.2, 0, 0> }, 2.2) }
  rotate y*-30 translate <-2.3, 0, 0.5> }
sphere { <0, 1, 0>, 1
  pigment { function { Wave(x, y) * (1 - Chk(x, y, z)) + (atan2(y, x) / (2 * pi) + 0.5) * Chk(x, y, z) }
            color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb <0.9, 0.8, 0.3>] } }
  finish { phong 0.4 } }
sphere { <2.3, 1, 0.3>, 1
  pigment { function { max(y, 0) * 1.3 + 0.2 * (x > 2.3 & y < 1) }
            color_map { [0 rgb <0.2, 0.7, 0.2>] [1 rgb <0.8, 0.2, 0.6>] } } }
