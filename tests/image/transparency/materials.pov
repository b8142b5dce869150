// Transparency test: material { }. Objects wear textures and interiors given as materials:
// a declared glass (refracting), an array element, a material laid on a pigment, and a
// declared material extended with a texture layer and a transform.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.8, -5.5> look_at <0, 0.6, 0> angle 55 }
light_source { <-4, 8, -6> rgb 1 }
background { rgb <0.3, 0.4, 0.6> }
#declare M_Glass = material {
  texture { pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { phong 0.8 phong_size 60 } }
  interior { ior 1.5 } }
#declare M_Red = material { texture { pigment { rgb <0.9, 0.15, 0.1> } finish { diffuse 0.8 } } }
#declare M_Stripes = material {
  texture { pigment { gradient x color_map { [0.5 rgb <1, 0.9, 0.2>] [0.5 rgb <0.1, 0.3, 0.8>] } } }
  scale 0.25 }
#declare Mats = array[2] { M_Red, M_Stripes }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.2, 0.4, 0.2> } }
sphere { <-1.5, 0.8, 0.5>, 0.8 material { M_Glass } }
box { <-0.4, 0, -0.4>, <0.4, 0.8, 0.4> rotate y * 25 translate <0, 0, 1.2> material { Mats[0] } }
sphere { <1.5, 0.7, 0.4>, 0.7 material { Mats[1] } }
sphere { <0.2, 0.35, -1.3>, 0.35 pigment { rgb <0.2, 0.8, 0.3> }
  material { texture { pigment { rgbt <1, 1, 1, 0.7> } finish { phong 1 } } } }
cylinder { <1.7, 0, -1.2>, <1.7, 0.9, -1.2>, 0.3
  material { M_Red texture { pigment { gradient y color_map { [0.5 rgbt 1] [0.5 rgb 1] } } }
  scale <1, 0.3, 1> } }
