// Reflection test: a bumped planar mirror. The floor's normal pattern tilts each pixel's
// reflected ray, so the objects and the sky it shows are displaced as POV-Ray's rays find them;
// the checkered floor and the cloudy sky make the displacement visible.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 2.2, -7> look_at <0, 0.8, 0> right x*4/3 angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
sky_sphere { pigment { bozo scale 0.2 color_map { [0.3 rgb <0.2, 0.3, 0.7>] [0.7 rgb 1] } } }
plane  { y, 0 pigment { rgb <0.2, 0.25, 0.3> }
         normal { ripples 0.5 frequency 4 translate <0.5, 0, -2> }
         finish { reflection 0.7 } }
sphere { <-1.8, 1, 0>, 1 pigment { checker rgb <0.9, 0.25, 0.2> rgb 1 scale 0.3 } }
box    { <0.2, 0, -0.6>, <1.4, 1.6, 0.6> rotate y*25 pigment { rgb <0.3, 0.8, 0.4> } }
sphere { <2.4, 0.6, -1.2>, 0.6 pigment { rgb <0.3, 0.4, 0.95> } }
