// Reflection test: a reflecting floor (variable reflection with falloff, an exponent and
// metallic) under lit objects with shadows, a wall, a gradient sky_sphere and a no_reflection
// sphere that the floor must not show. (A mirror seen in a mirror, level 3, is not drawn yet.)
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> right x*4/3 angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.7, 0.75, 0.9>] [1 rgb <0.2, 0.3, 0.7>] } } }
plane  { y, 0 pigment { checker rgb <0.25, 0.25, 0.3>, rgb <0.6, 0.55, 0.5> }
         finish { reflection { 0.15, 0.7 falloff 2 exponent 0.8 metallic 0.5 } } }
plane  { <-1, 0, -0.4>, -5 pigment { rgb <0.8, 0.6, 0.3> } }
sphere { <-1.8, 1, 0>, 1 pigment { rgb <0.9, 0.25, 0.2> } finish { phong 0.8 } }
box    { <0.2, 0, -0.6>, <1.4, 1.6, 0.6> rotate y*25 pigment { rgb <0.3, 0.8, 0.4> } }
sphere { <2.4, 0.6, -1.2>, 0.6 pigment { rgb <0.3, 0.4, 0.95> } }
sphere { <-0.5, 0.4, -2.2>, 0.4 pigment { rgb <1, 0.9, 0.2> } no_reflection }
