// Texture layers on a plane (tests/image/TransparencyImageTest.cpp): an infinite surface has no
// finite bound, so each layer composites over the whole view (as in POV-Ray's Basic_Scenes
// templates: a raster of two transmitting gradient layers over a white base).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> angle 60 }
light_source { <-3, 8, -5> rgb 1 }
background { rgb <0.3, 0.4, 0.6> }
#macro Raster(Scale, Half)
  pigment { gradient x scale Scale
            color_map { [0 rgbt <0.5, 0.3, 0.1, 0>] [Half rgbt <0.5, 0.3, 0.1, 0>]
                        [Half rgbt <1, 1, 1, 1>] [1 - Half rgbt <1, 1, 1, 1>]
                        [1 - Half rgbt <0.5, 0.3, 0.1, 0>] [1 rgbt <0.5, 0.3, 0.1, 0>] } }
#end
plane { y, 0
  texture { pigment { rgb 1 } finish { ambient 0.3 diffuse 0.7 } }
  texture { Raster(0.5, 0.08) }
  texture { Raster(0.5, 0.08) rotate y * 90 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.2, 0.5, 0.9> } }
