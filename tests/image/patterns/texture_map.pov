// Texture maps (tests/image/PatternImageTest.cpp): a pattern whose value picks whole textures
// (pigment, normal and finish) and blends the shaded colours of the two around it, as a colour
// map blends colours: smooth and sharp boundaries, runs of one texture, the texture's
// transforms after the map moving the entries too, a map inside a map, an average of
// weighted textures and a hexagon of textures.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.6, -5.5> look_at <0, 0.6, 0> angle 52 }
light_source { <-4, 8, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
#declare Shiny = texture { pigment { rgb <0.8, 0.2, 0.1> } finish { phong 0.9 phong_size 60 } }
#declare Striped = texture { pigment { gradient x color_map { [0 rgb <0.1, 0.3, 0.9>]
                                                             [1 rgb <0.9, 0.9, 0.9>] } scale 0.2 } }
#declare Dull = texture { pigment { rgb <0.3, 0.7, 0.3> } finish { diffuse 0.9 ambient 0.2 } }
#declare Inner = texture { gradient z texture_map { [0.5 Shiny] [0.5 Dull] } scale 0.3 }
plane { y, 0 texture { hexagon texture { pigment { rgb 0.85 } } texture { Dull }
                               texture { pigment { rgb <0.6, 0.5, 0.3> } } scale 0.5 } }
sphere { <-1.4, 1, 0.2>, 1
  texture { gradient y
    texture_map { [0.2 Shiny] [0.45 Striped] [0.5 Striped] [0.5 Dull] [0.8 Shiny] }
    scale 2 } }
box { <-0.5, 0, -0.5>, <0.5, 1.2, 0.5> rotate y * 25 translate <0.6, 0, 0.9>
  texture { bozo texture_map { [0.45 Inner] [0.45 Striped] } scale 0.5 } }
sphere { <1.7, 0.6, -0.4>, 0.6
  texture { average texture_map { [1 Shiny] [3 pigment { rgb <0.2, 0.4, 1> }] [2 Striped] } } }
