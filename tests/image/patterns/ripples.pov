// Pattern test: ripples and waves as pigments over five wave sources: scaled, with frequency
// and phase (which povray applies in the pattern and again on its value), a triangle wave,
// turbulence, and on a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 number_of_waves 5 }
camera { location <0, 6, -2> look_at <0, 0, 0.2> right x*4/3 angle 60 }
light_source { <0, 10, -3> color rgb 1 }
#declare M = color_map { [0 rgb <0.05, 0.1, 0.3>] [0.6 rgb <0.9, 0.5, 0.2>] [1 rgb <1, 1, 0.9>] }
#declare F = finish { ambient 0.3 diffuse 0.6 }
box { <-3, -1, -2.4>, <0, 0, -0.2> pigment { ripples color_map { M } scale 0.4 } finish { F } }
box { <0.1, -1, -2.4>, <3, 0, -0.2> pigment { ripples frequency 2 phase 0.3 color_map { M } scale 0.6 } finish { F } }
box { <-3, -1, -0.1>, <0, 0, 2.9> pigment { waves triangle_wave color_map { M } scale 0.3 } finish { F } }
box { <0.1, -1, -0.1>, <3, 0, 2.9> pigment { waves frequency 1.5 turbulence 0.3 color_map { M } scale 0.5 } finish { F } }
sphere { <0, 0.6, 1.2>, 0.6 pigment { waves color_map { M } scale 0.15 } finish { F } }
