// A checker of textures (tests/image/PatternImageTest.cpp): each cell wears a whole texture
// (pigment, normal and finish), the checker moved with the texture; one entry is patterned and
// one layered, and a checker with one entry leaves the default texture in the other cells.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> angle 50 }
light_source { <-4, 8, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
#declare Shiny = texture { pigment { rgb <0.8, 0.2, 0.1> } finish { phong 0.9 phong_size 60 } }
#declare Layered = texture { pigment { rgb <0.2, 0.6, 0.2> } }
                  texture { pigment { rgbt <1, 1, 0, 0.6> } }
#declare Striped = texture { pigment { gradient x color_map { [0 rgb <0.1, 0.3, 0.9>]
                                                             [1 rgb <0.9, 0.9, 0.9>] } scale 0.25 } }
plane { y, 0 texture { checker texture { Striped } texture { pigment { rgb 0.8 } } } }
sphere { <-1.2, 1, 0>, 1
  texture { checker texture { Shiny }
                    texture { Layered }
            scale 0.5 rotate <20, 30, 0> } }
box { <0.4, 0, -0.6>, <1.8, 1.2, 0.8> texture { checker texture { Shiny } scale 0.4 } }
