// Shadow test: transparent casters (pov-model.md §5). Every surface crossing filters the light
// by pigment · filter + transmit per channel: the closed sphere twice, the disc once; the opaque
// box blocks. The casters hang above the camera's view, so the image holds only their coloured
// shadows (how they look themselves, seen through, is #5's).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4> look_at <0, 0, 0.5> right x*4/3 angle 50 }
light_source { <-1, 9, -2> color rgb 1 }
background { rgb <0.05, 0.05, 0.1> }
plane  { y, 0 pigment { rgb <0.9, 0.9, 0.9> } finish { ambient 0.1 diffuse 0.7 } }
sphere { <-1.2, 3.5, 1.2>, 0.7 pigment { rgbf <1, 0.5, 0.25, 0.6> } }
disc   { <1, 3.5, 1.2>, <0.2, 1, -0.3>, 0.7 pigment { rgbt <0.2, 0.6, 1, 0.5> } }
box    { <-0.3, 3.3, -0.3>, <0.3, 3.6, 0.1> pigment { rgb <0.35, 0.85, 0.3> } }
