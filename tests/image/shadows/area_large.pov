// Shadow test: a 9×9 area light, more samples than the exact method serves by default (64):
// a coarser grid of maps, or one filtered map; both measured against the exact 81 maps.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 2.5, -6> look_at <0, 0.6, 0> right x*4/3 angle 50 }
light_source { <-3, 6, -3> color rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 9, 9 }
background { rgb <0.05, 0.05, 0.1> }
plane  { y, 0 pigment { rgb <0.7, 0.65, 0.6> } finish { ambient 0.15 diffuse 0.7 } }
sphere { <-1.2, 1, 0>, 1 pigment { rgb <0.9, 0.25, 0.2> } finish { ambient 0.1 diffuse 0.6 } }
box    { <0.3, 0, -0.5>, <1.3, 1.8, 0.5> rotate y*-25 pigment { rgb <0.35, 0.85, 0.3> }
         finish { ambient 0.1 diffuse 0.6 } }
