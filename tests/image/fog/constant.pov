// Fog test: two constant fogs, one plain and one with filter and transmit, over lit objects, a
// floor reaching the horizon and the background.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1, 0> right x*4/3 angle 50 }
light_source { <-5, 10, -6> color rgb 1 }
background { rgb <0.1, 0.2, 0.5> }
fog { distance 12 color rgb <0.8, 0.75, 0.7> }
fog { distance 40 color rgbft <0.3, 0.5, 0.3, 0.5, 0.2> }
plane  { y, 0 pigment { checker rgb <0.8, 0.2, 0.2>, rgb 0.9 scale 2 } }
sphere { <-2, 1, 0>, 1 pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.6 } }
sphere { <1.5, 1, 6>, 1 pigment { rgb <0.9, 0.8, 0.2> } }
box    { <2, 0, -2>, <3, 2, -1> pigment { rgb <0.3, 0.9, 0.4> } }
