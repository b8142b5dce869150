// Lit shapes and CSG: the normals of cylinders, cones, tori and of the surfaces CSG cuts
// (interpolated from the leaf each face comes from; a subtracted surface faces the other way).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.3, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 shadowless }
light_source { <6, 3, -4> color rgb 0.4 shadowless }
background { rgb <0.1, 0.1, 0.15> }
difference {
  box { -1, 1 pigment { rgb <0.9, 0.3, 0.2> } }
  sphere { 0, 1.3 pigment { rgb <0.2, 0.8, 0.3> } }
  cylinder { -2*x, 2*x, 0.4 pigment { rgb <0.3, 0.3, 0.9> } }
  rotate y*30
  translate -1.3*x
}
intersection {
  sphere { 0, 1 }
  cylinder { -2*z, 2*z, 0.7 }
  plane { y, 0.5 }
  pigment { rgb <0.9, 0.8, 0.2> }
  finish { phong 0.5 }
  translate 1.3*x
}
union { torus { 0.6, 0.15 rotate 90*x } cone { <0,-0.6,0>, 0.4, <0, 0.3, 0>, 0 } pigment { rgb 1 } translate <0, -0.2, 2> }
