// Texture layers test (tests/image/TransparencyImageTest.cpp): layered textures as POV-Ray
// composes them, the last written on top: an opaque base under patterned and tinted layers
// with their own finishes, a declared layered texture under a transform, and a stack whose
// base lets the floor show through.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -5> look_at <0, 0.6, 0> angle 55 }
light_source { <-5, 8, -6> rgb 1 }
light_source { <6, 4, -3> rgb 0.4 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, 0 pigment { checker rgb 1 rgb 0.3 } }
#declare Veined =
  texture { pigment { rgb <0.8, 0.3, 0.25> } finish { diffuse 0.7 } }
  texture { pigment { marble turbulence 0.8
                      color_map { [0 rgbt <1, 1, 1, 0.1>] [0.4 rgbt <0.2, 0.2, 0.2, 1>]
                                  [1 rgbt <0.2, 0.2, 0.2, 1>] } scale 0.4 } }
  texture { pigment { rgbt <0.3, 0.3, 1, 0.85> } finish { phong 0.9 phong_size 80 } }
sphere { <-1.3, 1, 0>, 1 texture { Veined rotate z * 30 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y * 30 translate <1.3, 0, 0>
  texture { pigment { rgb <0.9, 0.8, 0.5> } }
  texture { pigment { checker rgbt <0.1, 0.4, 0.1, 0.3> rgbt 1 scale 0.25 }
            finish { specular 0.6 } } }
disc { <0, 0.02, -1.8>, y, 0.8
  texture { pigment { rgbt <1, 1, 1, 0.6> } }
  texture { pigment { gradient x color_map { [0 rgbt <1, 0.2, 0.1, 0.2>] [1 rgbt <1, 1, 0, 1>] } } } }
