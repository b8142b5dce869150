// Stability test: patterns, normals and fog at extreme values that POV-Ray still draws
// smoothly: poly_wave exponents of 10^6 and 10^-6, bumps of amount 100 and 10^-6, a slope normal
// with an accuracy of 10^-6, a frequency of 10^-5, and a ground fog only 10^-3 thick, seen level.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -8> look_at <0, 1, 0> right x*4/3 angle 60 }
light_source { <-4, 8, -6> color rgb 1 }
fog { fog_type 2 distance 20 color rgb 0.7 fog_offset 1 fog_alt 1e-3 }
plane  { y, 0 pigment { rgb 0.6 } normal { bumps 100 scale 0.3 } finish { phong 0.5 } }
sphere { <-3, 1, 0>, 1 pigment { gradient x poly_wave 1e6 color_map { [0 rgb 0.2] [1 rgb 1] } } }
sphere { <0, 1, 0>, 1 pigment { onion frequency 1e-5 color_map { [0 rgb 0.3] [1e-5 rgb 1] } } }
sphere { <3, 1, 0>, 1 pigment { gradient y poly_wave 1e-6 } normal { granite 0.5 accuracy 1e-6 } }
sphere { <-1.5, 1, -3>, 0.5 pigment { rgb 0.8 } normal { bumps 1e-6 } finish { phong 1 } }
sphere { <1.5, 1, -3>, 0.5 pigment { rgb <0.9, 0.6, 0.3> } normal { dents 50 scale 0.2 } }
