// Stability test: finish values at and past their extremes, each on its own sphere, lit by a
// light on one sphere's surface and a grazing light: phong_size and 1/roughness of 10^6,
// roughness 10^-6 and 1, brilliance 0 and 100, negative and above-one diffuse, metallic past 1,
// a tiny fade_distance with a huge fade_power, a spotlight of tightness 10^6.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.5, 0> right x*4/3 angle 60 }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <1, 1, 0> color rgb <0.6, 0.5, 0.4> fade_distance 1e-4 fade_power 1000 }
light_source { <50, 0.001, 0> color rgb 0.7 }
light_source { <0, 6, 0> color rgb 0.5 spotlight point_at <0, 0, 0> radius 20 falloff 30
               tightness 1e6 }
plane  { y, 0 pigment { rgb 0.8 } finish { brilliance 100 } }
sphere { <-3, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 1 phong_size 1e6 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.2, 0.8, 0.3> }
         finish { specular 1 roughness 1e-6 metallic 3 } }
sphere { <3, 1, 0>, 1 pigment { rgb <0.2, 0.3, 0.9> } finish { specular 0.8 roughness 1 } }
sphere { <-1.5, 1, -2.5>, 0.7 pigment { rgb 0.7 } finish { brilliance 0 diffuse -0.5 } }
sphere { <1.5, 1, -2.5>, 0.7 pigment { rgb <1, 0.8, 0.5> }
         finish { diffuse 3 ambient -0.2 phong 5 phong_size 0 } }
