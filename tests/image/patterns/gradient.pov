// Pattern test: gradient with colour maps (blended entries, a hard edge of equal values, filter
// and transmit channels read as colour), frequency and phase, and the default grey map; the
// textures are given before and after object transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> right x*4/3 angle 50 }
light_source { <-3, 7, -6> color rgb 1 }
plane  { y, 0 pigment { gradient x color_map { [0 rgb <0.9, 0.2, 0.1>] [0.5 rgb <0.9, 0.9, 0.2>]
                                               [0.5 rgb <0.1, 0.3, 0.8>] [1 rgb <0.9, 0.2, 0.1>] }
                        scale 2 } finish { ambient 0.2 diffuse 0.7 } }
plane  { z, 5 pigment { gradient y frequency 3 phase 0.2 } finish { ambient 0.4 diffuse 0.4 } }
sphere { <-1.6, 1, 0>, 1
         pigment { gradient <1, 1, 0> color_map { [0.1 rgb <0.2, 0.8, 0.3>] [0.9 rgb <0.9, 0.9, 1>] } }
         finish { ambient 0.2 diffuse 0.7 phong 0.4 } scale 1.1 }
box    { <-0.8, 0, -0.8>, <0.8, 1.6, 0.8> rotate y*35 translate <1.7, 0, 0>
         pigment { gradient -y color_map { [0 rgb <1, 0.5, 0>] [1 rgb <0.1, 0, 0.3>] } scale 1.6 } }
