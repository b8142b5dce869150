// Pattern test: the mapping warps and the black hole. A floor of checkers pulled into a black
// hole; a sphere, a torus and a cylinder of checkers laid by the spherical (turned, dist_exp 1),
// toroidal and cylindrical warps; a box of a gradient laid on its faces by the cubic warp.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -7> look_at <0, 1.2, 0> right x*4/3 angle 62 }
light_source { <-4, 8, -6> color rgb 1 }
sky_sphere { pigment { rgb <0.6, 0.7, 0.9> } }
plane { y, 0 pigment { checker rgb 1, rgb <0.7, 0.2, 0.1> scale 0.5 warp { black_hole <0.5, 0, -1>, 2 falloff 1.5 strength 0.9 } } }
sphere { <-2.3, 1, 0.5>, 1 pigment { checker rgb 1, rgb <0.1, 0.3, 0.7> scale <0.1, 0.1, 1> warp { spherical orientation y dist_exp 1 } } }
box { <-0.8, 0.2, -0.8>, <0.8, 1.8, 0.8> pigment { gradient x color_map { [0 rgb <0.9,0.8,0.2>] [1 rgb <0.2,0.5,0.3>] } scale 0.25 warp { cubic } } rotate y*30 }
torus { 0.8, 0.3 pigment { checker rgb 1, rgb <0.6, 0.1, 0.5> scale <0.1, 0.1, 1> warp { toroidal major_radius 0.8 } } rotate x*-60 translate <2.3, 1.3, 0> }
cylinder { <2.3, 0, -1.5>, <2.3, 0.6, -1.5>, 0.5 pigment { checker rgb 1, rgb <0.2, 0.6, 0.2> scale 0.13 warp { cylindrical } translate <2.3, 0, -1.5> } }
