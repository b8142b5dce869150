// Shared by the shape mask scenes: every object flat white (ambient 1, no lights) on black,
// so an image is the shape's coverage. The camera sees a 4.6-unit-wide field at the origin.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0, 0> angle 50 }
background { rgb 0 }
#default { texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } } }
