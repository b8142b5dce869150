// Normal test: patterns that tilt the normal by the slope of their value (granite, bozo,
// gradient, marble, onion), with their accuracy, amounts and transforms, on a texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> right x*4/3 angle 55 }
light_source { <-3, 9, -6> color rgb 1 }
plane  { y, 0 texture { pigment { rgb <0.8, 0.75, 0.7> } normal { granite 0.4 accuracy 0.08 scale 2 }
                        finish { specular 0.5 roughness 0.02 } } }
sphere { <-2.4, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.3> } normal { bozo 1.2 scale 0.25 }
         finish { phong 0.7 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.4, 0.8, 0.4> }
         normal { gradient y, 0.6 frequency 4 sine_wave } finish { phong 0.7 } }
sphere { <2.4, 1, 0>, 1
         texture { pigment { rgb <0.4, 0.5, 0.9> } normal { marble 0.8 turbulence 0.5 scale 0.5 }
                   finish { phong 0.7 } scale 1.5 } }
sphere { <-1.2, 0.5, -2.2>, 0.5 pigment { rgb 0.8 } normal { onion 0.5 accuracy 0.07 scale 0.1 }
         finish { phong 0.7 } }
sphere { <1.2, 0.5, -2.2>, 0.5 pigment { rgb <0.9, 0.8, 0.3> } normal { granite bump_size 0.3 } }
