// tiles { TEXTURE... tile2 TEXTURE... } (advanced/chess2.pov's board): POV-Ray's old checker of
// textures. The first tile lies where checker puts its second texture; a tile's textures are
// layered in the order written; the tiles move with the texture's transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0, 0> angle 50 }
light_source { <-4, 8, -5> rgb 1 }
#declare Marble = texture { pigment { wrinkles turbulence 1 color_map { [0 rgb 1] [1 rgb <0.5, 0.5, 0.6>] } scale 0.3 }
                            finish { specular 0.8 roughness 0.02 } }
#declare Granite = texture { pigment { granite color_map { [0 rgb 0] [1 rgb 0.5] } scale 0.3 } }
#declare Stripes = texture { pigment { gradient x color_map { [0 rgbt <1, 0, 0, 1>] [0.5 rgbt <1, 0, 0, 0.3>]
                                                             [1 rgbt <1, 0, 0, 1>] } scale 0.25 } }
box { <-4, -1, -4>, <4, 0, 4>
  texture { tiles { texture { Marble } tile2 texture { Granite } texture { Stripes } }
            scale <1.5, 1, 1.5> rotate y*20 }
}
sphere { <0, 1, 0>, 1 pigment { rgb <0.3, 0.6, 1> } }
