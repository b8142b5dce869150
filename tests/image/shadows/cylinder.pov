// Shadow test: a cylinder light straight down over a sphere and a cone, with a hotspot and a
// soft falloff edge (pov-model.md §4.4); an orthographic map cut to the cylinder.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> right x*4/3 angle 50 }
light_source { <0.5, 8, 0.5> color rgb 1.1 cylinder point_at <0.2, 0, 0.5> radius 1.6 falloff 2.4
               tightness 2 }
light_source { <0, 6, -8> color rgb 0.3 shadowless }
background { rgb <0.05, 0.05, 0.1> }
plane  { y, 0 pigment { rgb <0.7, 0.65, 0.6> } finish { ambient 0.1 diffuse 0.7 } }
sphere { <-0.4, 1.4, 0.3>, 0.6 pigment { rgb <0.9, 0.25, 0.2> } finish { ambient 0.1 diffuse 0.6 } }
cone   { <0.9, 0, 0.6>, 0.5, <0.9, 1.2, 0.6>, 0 pigment { rgb <0.35, 0.85, 0.3> }
         finish { ambient 0.1 diffuse 0.6 } }
