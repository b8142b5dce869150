// Pattern test: noise_generator 3, Perlin's gradient noise (textures/noise_generator.pov):
// bozo, granite and wrinkles, a marble moved by turbulence, bumps as a normal and a fog's
// turbulence, all from the scene's generator; one sphere keeps generator 1 as its own.
#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 3 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> right x*4/3 angle 55 }
light_source { <-3, 9, -6> color rgb 1 }
#declare Stone = color_map { [0 rgb <0.1, 0.1, 0.3>] [0.5 rgb <0.8, 0.5, 0.2>] [1 rgb <1, 1, 0.8>] }
plane  { y, 0 pigment { granite color_map { Stone } scale 3 } finish { ambient 0.25 } }
sphere { <-2.4, 1, 0>, 1 pigment { bozo color_map { Stone } scale 0.4 } normal { bumps 0.6 scale 0.2 } }
sphere { <0, 1, 0>, 1 pigment { marble turbulence 0.8 color_map { Stone } scale 0.7 } }
sphere { <2.4, 1, 0>, 1 pigment { wrinkles color_map { Stone } scale 0.6 } }
sphere { <0.9, 0.45, -2.2>, 0.45 pigment { bozo noise_generator 1 color_map { Stone } scale 0.2 } }
fog { distance 30 color rgb <0.7, 0.75, 0.8> turbulence 0.5 }
