// Fog test: turbulence thins a constant fog by the noise at each ray's midpoint (scaled per
// axis, octaves, omega, lambda, turb_depth), less so far off, and a ground fog with its own,
// over a floor and objects (docs/fog.md).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -8> look_at <0, 1, 0> right x*4/3 angle 55 }
light_source { <-5, 10, -6> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
fog { distance 6 color rgb <0.85, 0.8, 0.75>
      turbulence <0.6, 0.3, 0.6> octaves 4 omega 0.6 lambda 2.2 turb_depth 0.8 }
fog { fog_type 2 distance 3 color rgb <0.6, 0.7, 0.9> fog_offset 0.3 fog_alt 0.5
      turbulence 0.9 turb_depth 0.5 }
plane  { y, 0 pigment { checker rgb <0.3, 0.5, 0.2>, rgb <0.5, 0.7, 0.3> scale 2 } }
sphere { <-2, 1, 2>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
cylinder { <2, 0, 5>, <2, 4, 5>, 0.6 pigment { rgb <0.9, 0.8, 0.5> } }
box    { <-0.5, 0, 12>, <0.5, 3, 13> pigment { rgb 0.8 } }
