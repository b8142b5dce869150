// Shadow test: two point lights of different colours, so each shadow is lit by the other light
// only; and a no_shadow object that must cast nothing (pov-model.md §5).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 2.5, -6> look_at <0, 0.6, 0> right x*4/3 angle 50 }
light_source { <-4, 6, -3> color rgb <0.9, 0.6, 0.4> }
light_source { <4, 5, -4> color rgb <0.3, 0.5, 0.9> }
background { rgb <0.05, 0.05, 0.1> }
plane  { y, 0 pigment { rgb <0.8, 0.8, 0.8> } finish { ambient 0.1 diffuse 0.7 } }
sphere { <-1, 1, 0.5>, 1 pigment { rgb <0.9, 0.9, 0.9> } finish { ambient 0.1 diffuse 0.6 } }
box    { <0.8, 0, -1>, <1.6, 1.6, -0.2> pigment { rgb <0.35, 0.85, 0.3> }
         finish { ambient 0.1 diffuse 0.6 } no_shadow }
sphere { <0, 0.3, -1.5>, 0.3 pigment { rgb <0.9, 0.8, 0.2> } finish { ambient 0.1 diffuse 0.6 } }
