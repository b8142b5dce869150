// Pattern test: material_map. A palette picture's indices pick the textures (three of them for
// five indices: POV-Ray takes 3 as the last and 4 modulo the count), on a box and on a sphere
// (map_type 1); a picture without a palette picks by its stored red (1, 2, 130, 200) on the
// floor. Each texture has its own pigment, finish or normal; the maps are moved after them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.6, -6> look_at <0, 0.8, 0> right x*4/3 angle 55 }
light_source { <-4, 7, -5> color rgb 1 }
light_source { <3, 4, -6> color rgb 0.3 shadowless }
#declare T_Red = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.6 } }
#declare T_Blue = texture { pigment { rgb <0.2, 0.3, 0.9> } normal { bumps 0.6 scale 0.1 } }
#declare T_Check = texture { pigment { checker rgb 1 rgb <0.3, 0.8, 0.3> scale 0.15 }
                             finish { ambient 0.2 diffuse 0.6 } }
plane { y, 0
  texture { material_map { png "material_reds.png" texture { T_Red } texture { T_Blue } texture { T_Check }
            texture { pigment { rgb 0.8 } } } rotate x*90 scale <6, 1, 3> translate <-3, 0, 0> } }
box { <-1, 0, -1>, <1, 2, 1>
  texture { material_map { png "image_palette.png" texture { T_Red } texture { T_Blue }
            texture { T_Check } } translate <-0.5, -0.5, 0> scale 2 translate y*0.95 }
  rotate y*-25 translate <-1.4, 0, 0.5> }
sphere { <1.6, 1, 0>, 1
  texture { material_map { png "image_palette.png" map_type 1 texture { T_Check }
            texture { T_Red } texture { T_Blue } } rotate y*30 } }
