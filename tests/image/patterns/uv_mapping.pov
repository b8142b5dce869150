// Pattern test: uv_mapping on meshes. A mesh2 with uv_vectors and uv_indices wearing an image
// map, a mesh whose triangles give uv_vectors (one gives none: <0, 0>), a bicubic_patch, the
// object's transforms written before its texture (which move nothing in uv space), and a
// cylinder, which has no uv coordinates in povray (its points are read).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -5> look_at <0, 0, 0.3> right x*4/3 angle 55 }
light_source { <-3, 10, -6> color rgb 1 }
#declare F = finish { ambient 0.3 diffuse 0.7 }
#declare M = color_map { [0 rgb <0.1, 0.2, 0.6>] [0.5 rgb <0.9, 0.6, 0.2>] [1 rgb <1, 1, 0.9>] }
plane { y, 0 pigment { rgb 0.7 } finish { F } }
mesh2 {
  vertex_vectors { 4, <-3, 0.01, -2.5>, <-0.5, 0.01, -2.5>, <-0.5, 0.01, 0>, <-3, 0.01, 0> }
  uv_vectors { 4, <0, 1.5>, <0, 0>, <2, 0>, <2, 1.5> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_indices { 2, <1, 2, 3>, <1, 3, 0> }
  texture { uv_mapping pigment { image_map { png "image_rgb.png" interpolate 2 } } finish { F } }
}
mesh {
  triangle { <0, 0.01, -2.5>, <3, 0.01, -2.5>, <3, 0.01, 0> uv_vectors <0, 0>, <1, 0>, <1, 1> }
  triangle { <0, 0.01, -2.5>, <3, 0.01, 0>, <0, 0.01, 0> uv_vectors <0, 0>, <1, 1>, <0, 1> }
  triangle { <0, 0.01, 0.2>, <1, 0.01, 0.2>, <0, 0.01, 1.2> }
  translate x*0.2 rotate y*10
  pigment { uv_mapping gradient x frequency 3 color_map { M } scale 0.5 rotate z*30 }
  finish { F }
}
bicubic_patch { type 1 u_steps 3 v_steps 3
  <-2.5, 0, 0.5>, <-1.8, 0.6, 0.5>, <-1.2, 0.6, 0.5>, <-0.5, 0, 0.5>,
  <-2.5, 0.6, 1.2>, <-1.8, 1.2, 1.2>, <-1.2, 1.2, 1.2>, <-0.5, 0.6, 1.2>,
  <-2.5, 0.6, 1.8>, <-1.8, 1.2, 1.8>, <-1.2, 1.2, 1.8>, <-0.5, 0.6, 1.8>,
  <-2.5, 0, 2.5>, <-1.8, 0.6, 2.5>, <-1.2, 0.6, 2.5>, <-0.5, 0, 2.5>
  texture { uv_mapping pigment { checker rgb <0.8, 0.1, 0.1> rgb 0.95 scale 0.25 } finish { F } }
}
cylinder { <1.8, 0, 1.5>, <1.8, 1.1, 1.5>, 0.6
  texture { uv_mapping pigment { gradient y color_map { M } scale 0.4 } finish { F } } }
