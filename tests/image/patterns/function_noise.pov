// Pattern test: functions.inc's noise functions in function patterns (advanced/benchmark's
// floor, balcony): f_ridged_mf as a pigment and as a normal, f_ridge with a part octave,
// f_noise3d and f_noise_generator with the original generator.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0, 3, -7> look_at <0, 0.6, 0> right x*4/3 angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
#declare RMF = function { f_ridged_mf(x, y, z, 0.1, 3.1, 8, 0.7, 0.8, 2) }
plane { y, 0
        pigment { function { RMF(x, y, z) * 0.6 } color_map { [0 rgb <0.9, 0.8, 0.6>] [1 rgb <0.3, 0.2, 0.1>] } scale 1.5 }
        finish { diffuse 0.7 specular 0.1 } }
sphere { <-1.7, 1, 0>, 1
         pigment { rgb <0.6, 0.7, 0.9> }
         normal { function { f_ridge(x, y, z, 2.2, 3.5, 0.5, 0.2, 0.4, 2) } 0.5 scale 0.4 }
         finish { phong 0.6 } }
box { <-0.9, 0, -0.9>, <0.9, 1.8, 0.9>
      pigment { function { f_noise3d(x * 3, y * 3, z * 3) } color_map { [0.3 rgb <0.2, 0.5, 0.2>] [0.7 rgb <0.9, 0.9, 0.5>] } }
      rotate y*30 translate <1.8, 0, 0.5> }
sphere { <0.1, 0.5, -1.6>, 0.5
         pigment { function { f_noise_generator(x * 4, y * 4, z * 4, 1) } color_map { [0 rgb 0] [1 rgb <1, 0.4, 0.3>] } } }
