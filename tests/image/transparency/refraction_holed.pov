// Refraction test: a glass torus seen from above. Its distance cube sits at its centre, in the
// hole, outside the glass: looking up or down it sees no far side. Those rays go on along
// the refracted ray from the surface, not bent again; they were black (12.80 dB), the normal of
// the empty cube's zero vector. The fallback is no better than no refraction at all here
// (22.47 dB against 22.42): a cube from one point cannot hold a holed object's far side.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 4, -3.5> look_at <0, 0.4, 0> angle 45 }
light_source { <-5, 8, -6> rgb 1 }
background { rgb <0.25, 0.35, 0.55> }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.2, 0.4, 0.2> scale 0.5 } }
torus { 1, 0.4 rotate x*25 translate y*0.9 pigment { rgbf <1, 0.9, 0.7, 0.9> }
  finish { phong 0.8 phong_size 60 } interior { ior 1.3 } }
