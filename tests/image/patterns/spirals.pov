// Pattern test: spirals. A floor of spiral1 arms around the z axis turned to stand up, with
// its default triangle wave; a sphere of spiral2 (both triangle waves) bumped by spiral1; a box
// of spiral1 through classic turbulence, which the spirals take twice (the point moves, and the
// turbulence's value is added).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -7> look_at <0, 1.2, 0> right x*4/3 angle 62 }
light_source { <-4, 8, -6> color rgb 1 }
sky_sphere { pigment { rgb <0.6, 0.7, 0.9> } }
plane { y, 0
  pigment { spiral1 5 color_map { [0 rgb <0.9, 0.8, 0.3>] [0.5 rgb <0.7, 0.2, 0.1>] [1 rgb <0.1, 0.3, 0.5>] }
            scale 1.5 rotate x*90 }
  finish { ambient 0.15 diffuse 0.8 } }
sphere { <1.4, 1.1, 0>, 1.1
  pigment { spiral2 3 color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb <0.95, 0.9, 0.8>] } scale 0.6 }
  normal { spiral1 6 bump_size 0.5 scale 0.5 }
  finish { phong 0.4 } }
box { <-1, 0, -1>, <1, 2, 1>
  pigment { spiral1 2 turbulence 0.6 octaves 4 color_map { [0 rgb <0.2, 0.6, 0.2>] [1 rgb <0.9, 0.9, 0.5>] }
            scale 0.4 }
  rotate y*-30 translate <-2, 0, 0.5> }
