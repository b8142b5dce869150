// Pattern test: texture maps inside texture maps. A declared map put in a run of equal entries
// of another (one texture, not blended with itself), and terrain textures as slopemt.pov
// builds them: an altitude gradient choosing between maps of slope and altitude.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -10> look_at <0, 2.5, 0> right x*4/3 angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
#declare Lit = finish { ambient 1 diffuse 0 }
#declare T = texture { gradient y texture_map { [0 pigment { rgb <0.1, 0.1, 0.4> } finish { Lit }]
                                                [1 pigment { rgb <1, 0.9, 0.6> } finish { Lit }] } }
box { <-4.5, 0.5, 0>, <-0.5, 4.5, 1> texture { gradient y scale 5 texture_map { [0 T] [1 T] } } }
#declare Low = texture { slope { -y*3, 0, 0.5 altitude y, 0, 0.3 }
                         texture_map { [0.45 pigment { rgb <0.1, 0.6, 0.1> }]
                                       [0.65 pigment { rgb <0.6, 0.55, 0.5> }] } }
#declare High = texture { slope { -y*2, 0, 0.5 altitude y, 1, 0.3 }
                          texture_map { [0.7 pigment { rgb 1 }] [0.7 pigment { rgb 0.5 }] } }
sphere { <2.5, 2.5, 0>, 2
         texture { gradient y scale 5 translate y*0.5
                   texture_map { [0 Low] [0.6 Low] [0.6 High] [1 High] } } }
