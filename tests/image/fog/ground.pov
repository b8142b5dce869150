// Fog test: a ground fog (fog_offset, fog_alt, a turned up vector) over a floor, objects and a
// sky_sphere, seen from a camera inside it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -8> look_at <0, 1, 0> right x*4/3 angle 55 }
light_source { <-5, 10, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.6, 0.7, 0.9>] [1 rgb <0.1, 0.2, 0.6>] } } }
fog { fog_type 2 distance 4 color rgb <0.9, 0.9, 0.95> fog_offset 0.5 fog_alt 0.7
      up <0, 1, 0.1> }
plane  { y, 0 pigment { checker rgb <0.3, 0.5, 0.2>, rgb <0.5, 0.7, 0.3> scale 2 } }
sphere { <-2, 1, 2>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
cylinder { <2, 0, 5>, <2, 4, 5>, 0.6 pigment { rgb <0.9, 0.8, 0.5> } }
box    { <-0.5, 0, 12>, <0.5, 3, 13> pigment { rgb 0.8 } }
