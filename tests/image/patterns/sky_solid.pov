// Pattern test: a sky_sphere of one solid colour that transmits half, composed over the
// background (POV-Ray 3.7: sky · (1 − t) · emission + background · t), with emission 2.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0.8, 0> right x*4/3 angle 60 }
light_source { <-3, 6, -4> color rgb 1 }
background { rgb <0.6, 0.1, 0.1> }
sky_sphere { pigment { rgbt <0.1, 0.2, 0.3, 0.5> } emission 2 }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb <0.3, 0.8, 0.4> } }
