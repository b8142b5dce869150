// Normal test: the normal-only patterns (bumps, dents, wrinkles, ripples, waves) with phong
// highlights, amounts written after the pattern and with bump_size, scaled and turned.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> right x*4/3 angle 55 }
light_source { <-3, 9, -6> color rgb 1 }
#declare Shiny = finish { phong 0.8 phong_size 60 ambient 0.15 }
plane  { y, 0 pigment { rgb <0.7, 0.75, 0.8> } normal { ripples 0.6 frequency 3 scale 2 }
         finish { Shiny } }
sphere { <-2.4, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.3> } normal { bumps 1.6 scale 0.2 }
         finish { Shiny } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.4, 0.8, 0.4> } normal { dents bump_size 2 scale 0.3 }
         finish { Shiny } }
sphere { <2.4, 1, 0>, 1 pigment { rgb <0.4, 0.5, 0.9> }
         normal { wrinkles 0.7 scale 0.5 rotate z*30 } finish { Shiny } }
sphere { <-1.2, 0.5, -2.2>, 0.5 pigment { rgb 0.8 } normal { waves 0.9 frequency 5 }
         finish { Shiny } }
sphere { <1.2, 0.5, -2.2>, 0.5 pigment { rgb <0.9, 0.8, 0.3> }
         normal { bumps 0.9 scale 0.15 turbulence 1.2 } finish { Shiny } }
