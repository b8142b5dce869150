// List patterns as normals without normal entries (advanced/mist.pov's bricks,
// textures/patterns/hexagon.pov): the slope of the entry index, through frequency and the wave
// as any pattern's value (hexagon's third index 2 reads 0.99998: its edges with the second
// barely show), with brick's size and mortar.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.4, 0> right x*4/3 angle 55 }
light_source { <-3, 9, -6> color rgb 1 }
light_source { <5, 4, -4> color rgb 0.4 shadowless }
plane { y, 0 pigment { rgb <0.8, 0.75, 0.7> } normal { hexagon 1.6 accuracy 0.12 rotate y*15 }
        finish { phong 0.8 phong_size 40 } }
box { <-3.2, 0, -0.6>, <-0.8, 1.8, 0.6>
      pigment { rgb <0.8, 0.4, 0.3> } normal { brick 0.75 brick_size <1, 0.5, 0.8> mortar 0.1 accuracy 0.08 scale 0.5 }
      finish { phong 0.5 } }
sphere { <1.8, 1, 0>, 1 pigment { rgb <0.4, 0.6, 0.9> } normal { checker 1.2 accuracy 0.1 scale 0.5 }
         finish { phong 0.7 } }
sphere { <0, 0.5, -2.2>, 0.5 pigment { rgb 0.8 } normal { checker 0.8 frequency 2 accuracy 0.1 scale 0.4 }
         finish { phong 0.7 } }
