// A pre-3.7 sky_sphere (tests/image/PatternImageTest.cpp): one gradient pigment whose entries
// filter and transmit, with emission, over a background; POV-Ray 3.6's compositing gives 3.7's
// result for a single pigment.
#version 3.6;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3> look_at <0, 0.5, 0> }
background { rgb <0.8, 0.1, 0.1> }
sky_sphere {
  pigment { gradient y
            color_map { [0 rgbft <0.2, 0.4, 0.6, 0.3, 0.2>] [1 rgbft <0.9, 0.9, 0.2, 0.1, 0.5>] } }
  emission 1.3
}
sphere { 0, 0.5 pigment { rgb 1 } }
