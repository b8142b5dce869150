// A union without bounds (advanced/woodbox.pov's floor, box and spheres): each of its
// children reflects through a mirror of its own, centred on it in world space, the floor
// through a planar one; a nested declared union is one child.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.8, -5> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 8, -6> rgb 1 }
background { rgb <0.25, 0.35, 0.55> }
#declare Pair = union {
  box { <0.5, 0, -0.6>, <1.7, 1.2, 0.6> rotate y * 20 pigment { rgb <0.2, 0.3, 0.9> } }
  sphere { <1.1, 1.6, 0>, 0.4 pigment { rgb <0.9, 0.8, 0.2> } finish { reflection 0.5 } }
}
union {
  plane { y, 0 pigment { checker rgb 0.9 rgb <0.2, 0.4, 0.2> } finish { reflection 0.3 } }
  sphere { <-0.9, 1, 0>, 1 pigment { rgb <0.8, 0.2, 0.1> } finish { reflection 0.6 phong 0.8 } }
  cylinder { <1.2, 0, 2>, <1.2, 2, 2>, 0.4 pigment { rgb 0.7 } finish { reflection 0.8 } }
  object { Pair }
  rotate y * 10
  translate x * 0.2
}
