// interior_texture (textures/interior_texture.pov): what a surface wears where a ray meets it
// from inside, its raw normal facing away from the ray. A clipped sphere shows its inside, a
// patterned interior texture placed as a texture is; a see-through sphere shows its inside
// through its outside (the inside drawn first).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.6, 0> angle 55 }
light_source { <-4, 8, -6> rgb 1 }
light_source { <3, 2, -4> rgb 0.4 }
plane { y, -1 pigment { rgb 0.8 } }
sphere { <-1.1, 0.2, 0>, 1
  texture { pigment { gradient y color_map { [0 rgb <0.3, 0.4, 0.9>] [0.5 rgb <0.3, 0.4, 0.9>]
                                             [0.5 rgbt 1] [1 rgbt 1] } scale 0.4 } }
  interior_texture { pigment { rgb <1, 0.6, 0.1> } }
}
sphere { <1.4, 0.2, 0>, 0.9
  clipped_by { plane { <-0.3, 1, -1>, 0.2 } }
  pigment { rgb <0.2, 0.7, 0.3> }
  interior_texture { pigment { gradient y color_map { [0 rgb <1, 1, 0.6>] [1 rgb <0.9, 0.3, 0.6>] } scale 0.5 } }
}
