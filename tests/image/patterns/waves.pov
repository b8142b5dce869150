// Pattern test: each wave (ramp, triangle, sine, scallop, cubic, poly) of gradient x on one
// stripe of the floor, frequency 2, the same colour map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -2> look_at <0, 0, 0.2> right x*4/3 angle 60 }
light_source { <0, 10, -3> color rgb 1 }
#declare M = color_map { [0 rgb <0.05, 0.1, 0.3>] [0.7 rgb <0.9, 0.5, 0.2>] [1 rgb <1, 1, 0.9>] }
#declare F = finish { ambient 0.3 diffuse 0.6 }
box { <-3, -1, -2.4>, <3, 0, -1.6> pigment { gradient x frequency 2 ramp_wave color_map { M } } finish { F } }
box { <-3, -1, -1.5>, <3, 0, -0.7> pigment { gradient x frequency 2 triangle_wave color_map { M } } finish { F } }
box { <-3, -1, -0.6>, <3, 0, 0.2> pigment { gradient x frequency 2 sine_wave color_map { M } } finish { F } }
box { <-3, -1, 0.3>, <3, 0, 1.1> pigment { gradient x frequency 2 scallop_wave color_map { M } } finish { F } }
box { <-3, -1, 1.2>, <3, 0, 2.0> pigment { gradient x frequency 2 cubic_wave color_map { M } } finish { F } }
box { <-3, -1, 2.1>, <3, 0, 2.9> pigment { gradient x frequency 2 poly_wave 3 color_map { M } } finish { F } }
