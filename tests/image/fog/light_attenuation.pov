// Fog test: lights through fog with media_attenuation on (advanced/benchmark, interior/media/
// hollow1). POV-Ray dims such a light by what the fogs let through on its way, tinted by their
// filter, without their own colour (checked with povray: a light 50 units away through a fog of
// distance 20 arrives at e^-2.5); a light without it is not dimmed. A constant fog with filter
// and a ground fog.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1, 0> right x*4/3 angle 50 }
light_source { <-15, 20, -18> color rgb 4 media_attenuation on }
light_source { <12, 6, -4> color rgb <0.3, 0.25, 0.2> }
background { rgb <0.1, 0.2, 0.5> }
fog { distance 25 color rgbf <0.8, 0.6, 0.4, 0.5> }
fog { fog_type 2 distance 6 fog_offset 2 fog_alt 1.5 color rgb <0.4, 0.5, 0.6> }
plane  { y, 0 pigment { checker rgb <0.8, 0.2, 0.2>, rgb 0.9 scale 2 } }
sphere { <-2, 1, 0>, 1 pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.6 } }
box    { <2, 0, -2>, <3, 2, -1> pigment { rgb <0.3, 0.9, 0.4> } }
