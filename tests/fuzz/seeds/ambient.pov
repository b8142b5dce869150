// Image test 1: ambient only. No light: each surface is pigment × ambient × ambient_light,
// encoded to sRGB (pov-model.md §1.3, §3). Exercises the camera, silhouettes and gamma.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <1, 0.9, 0.8> }
camera { location <0, 1.5, -6> look_at <0, 0.7, 0> right x*4/3 angle 55 }
background { rgb <0.1, 0.2, 0.35> }
plane  { y, 0 pigment { rgb <0.8, 0.8, 0.7> } finish { ambient 0.3 } }
sphere { <-1.3, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { ambient 0.6 } }
sphere { <1.2, 0.6, -0.5>, 0.6 pigment { rgb <0.3, 0.5, 1> } finish { ambient rgb <0.9, 0.7, 0.5> emission 0.1 } }
box    { <0.2, 0, 1>, <1.6, 1.4, 2.4> rotate y*-20 pigment { rgb <0.4, 0.9, 0.3> } finish { ambient 0.45 } }
