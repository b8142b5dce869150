// Normal test: number_of_waves. Ripples and waves summed over three of POV-Ray's wave sources
// instead of ten (each source's share is one third then, not one tenth).
#version 3.7;
global_settings { assumed_gamma 1.0 number_of_waves 3 }
camera { location <0, 6, -6> look_at <0, 0, 0> right x*4/3 angle 60 }
light_source { <-4, 9, -5> color rgb 1 }
plane { y, 0 pigment { rgb <0.6, 0.7, 0.8> } normal { ripples 0.9 frequency 2 scale 0.8 }
        finish { phong 0.8 phong_size 30 } }
sphere { <1.8, 1, 0>, 1 pigment { rgb <0.9, 0.6, 0.3> } normal { waves 0.8 scale 0.3 }
         finish { phong 0.8 } }
