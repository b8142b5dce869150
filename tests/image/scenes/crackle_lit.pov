// Lit crackle: POV-Ray's cells of semi-random points in pigments with colour maps (the default
// form, the nearest distance alone, metric 1 with an offset, solid cells with turbulence) and as
// a normal, under a highlight.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.3, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 shadowless }
light_source { <6, 3, -4> color rgb 0.4 shadowless }
background { rgb <0.1, 0.1, 0.15> }
#declare F = finish { phong 0.5 phong_size 40 }
// The ground: the default form <-1, 1, 0>, dark seams on the cell walls.
plane { y, -1
  pigment { crackle color_map { [0 rgb <0.1, 0.05, 0.02>] [0.08 rgb <0.8, 0.7, 0.5>] [1 rgb <0.95, 0.9, 0.8>] } scale 0.6 }
  finish { F } }
// Nearest distance alone: a spot at every cell point.
sphere { <-1.8, 0, 0>, 0.9
  pigment { crackle form <1, 0, 0> color_map { [0 rgb <1, 0.9, 0.2>] [0.6 rgb <0.6, 0.1, 0.1>] } scale 0.3 }
  finish { F } }
// Manhattan distances with an offset: diamond-shaped walls.
box { <-0.7, -1, -0.7>, <0.7, 0.4, 0.7>
  pigment { crackle form <-1, 1, 0> metric 1 offset 0.1 color_map { [0 rgb <0.1, 0.2, 0.6>] [0.2 rgb <0.5, 0.8, 1>] } scale 0.35 }
  finish { F } rotate y * 30 }
// Solid cells, each one noise value, moved by turbulence.
sphere { <1.8, 0, 0>, 0.9
  pigment { crackle solid turbulence 0.2 color_map { [0 rgb <0.2, 0.6, 0.2>] [1 rgb <0.9, 0.9, 0.3>] } scale 0.25 }
  finish { F } }
// A crackle normal: the slope of the distance pattern.
sphere { <0, 1.25, 0.3>, 0.5
  pigment { rgb <0.8, 0.8, 0.85> }
  normal { crackle 0.6 scale 0.15 }
  finish { phong 0.8 phong_size 60 } }
