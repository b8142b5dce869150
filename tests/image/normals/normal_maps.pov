// Normal maps (textures/normals/normmap.pov, normavg.pov, advanced/glasschess): a pattern's
// value picks the normals of the entries around it and blends their tilted normals; a list
// pattern's cells and average's weights likewise. Every entry starts from the default normal
// (its bump_size 1.5 here) and lies in the map pattern's space.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#default { normal { bump_size 1.5 } }
camera { location <0, 4.5, -9> look_at <0, 0.8, 0> right x*4/3 angle 50 }
light_source { <-4, 10, -7> color rgb 1 }
light_source { <6, 5, -5> color rgb 0.4 shadowless }
plane { y, 0 pigment { rgb <0.8, 0.75, 0.7> }
        normal { average normal_map { [2 ripples 0.6 scale 0.8] [1 waves 0.5 translate x] [1 onion 0.4 scale 0.5] } }
        finish { phong 0.6 phong_size 30 } }
box { <-2, -1.2, 0>, <2, 1.2, 0.5>
      pigment { rgb <0.9, 0.6, 0.4> }
      normal { gradient x normal_map { [0.2 marble turbulence 0.5 scale 0.5] [0.8 gradient y scallop_wave scale 0.3] }
               scale 1.5 translate -0.5*x }
      finish { phong 0.8 phong_size 60 }
      translate <-2.2, 1.4, 1> }
sphere { <2.3, 1.3, 0.5>, 1.3 pigment { rgb <0.5, 0.7, 0.9> }
         normal { checker normal { bumps 0.8 scale 0.2 } normal { wrinkles 0.6 scale 0.3 rotate y*30 } scale 0.6 }
         finish { phong 0.7 phong_size 40 } }
sphere { <0.2, 0.7, -2.2>, 0.7 pigment { rgb 0.85 }
         normal { bozo normal_map { [0.4 dents 1.2 scale 0.2] [0.6 granite 0.3 slope_map { [0 <0, 1>] [1 <1, 0>] }] } scale 0.5 }
         finish { phong 0.6 } }
box { <-1.3, 0, -1.3>, <1.3, 0.4, 1.3>
      pigment { rgb <0.7, 0.8, 0.5> }
      normal { hexagon normal { gradient x 1 scale 0.2 } normal { bumps 0.5 scale 0.1 } normal { marble 3 scale 0.3 } scale 0.3 }
      finish { phong 0.5 }
      rotate y*20 translate <-2.6, 0, -2.2> }
