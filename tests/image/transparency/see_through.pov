// Transparency test (tests/image/TransparencyImageTest.cpp): surfaces with filter and transmit
// over a checkered floor and the background, one seen through another, the far side of each
// solid through its near side, and a constant fog in front of and behind them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -5.5> look_at <0, 0.7, 0> angle 55 }
light_source { <-5, 8, -6> rgb 1 }
light_source { <4, 3, -5> rgb <0.3, 0.3, 0.35> shadowless }
background { rgb <0.25, 0.35, 0.55> }
fog { distance 40 color rgb <0.6, 0.6, 0.65> }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.2, 0.4, 0.2> } }
sphere { <-1.1, 1, 0>, 1
  pigment { rgbf <1, 0.45, 0.3, 0.7> }
  finish { phong 0.8 phong_size 60 } }
sphere { <0.9, 0.8, 2>, 0.8 pigment { rgbt <0.3, 0.5, 1, 0.5> } }
box { <-0.45, 0, -2.2>, <0.45, 0.9, -1.4> rotate y * 25
  pigment { rgbft <0.9, 0.9, 0.3, 0.4, 0.3> }
  finish { diffuse 0.7 specular 0.4 } }
