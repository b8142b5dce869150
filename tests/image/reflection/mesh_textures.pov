// Reflection test: a mesh2 whose triangles wear their own textures (texture_list), one of
// them a mirror: the mesh gets its cube mirror although its own texture does not reflect.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 2.4, -5.5> look_at <0, 0.9, 0> right x*4/3 angle 45 }
light_source { <-4, 7, -5> color rgb 1 }
background { rgb <0.25, 0.35, 0.55> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <-2.2, 0.6, 1.2>, 0.6 pigment { rgb <0.9, 0.5, 0.1> } }
box { <1.4, 0, 0.8>, <2.4, 1.4, 1.8> pigment { rgb <0.2, 0.7, 0.3> } }
mesh2 {
  vertex_vectors { 6, <0, 2, 0>, <0, 0, 0>, <1, 1, 0>, <-1, 1, 0>, <0, 1, 1>, <0, 1, -1> }
  texture_list { 2,
    texture { pigment { rgb <0.8, 0.8, 0.85> } finish { reflection 0.7 phong 0.6 } }
    texture { pigment { rgb <0.2, 0.3, 0.9> } } }
  face_indices { 8,
    <0, 2, 5>, 0, <0, 5, 3>, 1, <0, 3, 4>, 0, <0, 4, 2>, 1,
    <1, 5, 2>, 1, <1, 3, 5>, 0, <1, 4, 3>, 1, <1, 2, 4>, 0 }
  pigment { rgb 1 }
  rotate y*25 scale 1.2 translate <0, 0.1, 0> }
