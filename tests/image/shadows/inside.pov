// Shadow test: a point light amid its casters (pov-model.md §5): four pillars and a sphere around
// it throw shadows in every direction, so no single map can hold them and a cube of six is used.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -6> look_at <0, 0, 0> right x*4/3 angle 60 }
light_source { <0, 1.5, 0> color rgb 1 }
background { rgb <0.05, 0.05, 0.1> }
plane    { y, 0 pigment { rgb <0.8, 0.8, 0.8> } finish { ambient 0.1 diffuse 0.7 } }
#declare Pillar = cylinder { 0, y*2.5, 0.25 pigment { rgb <0.9, 0.4, 0.3> }
                             finish { ambient 0.1 diffuse 0.6 } }
object { Pillar translate < 1.5, 0,  0.5> }
object { Pillar translate <-1.5, 0, -0.5> }
object { Pillar translate < 0.5, 0, -1.5> }
object { Pillar translate <-0.5, 0,  1.5> }
sphere { <1.2, 0.6, -1.2>, 0.4 pigment { rgb <0.3, 0.5, 0.9> } finish { ambient 0.1 diffuse 0.6 } }
