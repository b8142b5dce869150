// Lit superellipsoids: their normals (the signed powers 2 − e and 2 − n of the point's
// parameters) under a highlight, box-like, round and pinched.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 shadowless }
light_source { <6, 3, -4> color rgb 0.4 shadowless }
background { rgb <0.1, 0.1, 0.15> }
#declare F = finish { phong 0.7 phong_size 40 }
superellipsoid { <0.3, 0.3> pigment { rgb <0.9, 0.3, 0.2> } finish { F } scale 0.7 rotate <20, 35, 0> translate -1.7 * x }
superellipsoid { <1, 0.5> pigment { rgb <0.3, 0.8, 0.4> } finish { F } scale 0.75 rotate <-50, 10, 0> }
superellipsoid { <1.8, 1.8> pigment { rgb <0.4, 0.5, 0.9> } finish { F } scale 0.8 rotate <10, -30, 15> translate 1.7 * x }
