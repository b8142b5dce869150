// Pattern test: the fractal patterns. Four panels facing the camera: mandel with an interior
// type, julia with exponent 3 and an exterior type, magnet 1 mandel, magnet 2 julia; a sphere
// bumped by a mandel normal (the slope of its value, `accuracy` apart).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> right x*4/3 angle 60 }
light_source { <-3, 5, -8> color rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Map = color_map { [0 rgb <0.1, 0.1, 0.4>] [0.3 rgb <0.9, 0.5, 0.1>]
                           [0.6 rgb <1, 1, 0.6>] [1 rgb <0.2, 0.6, 0.3>] }
box { <-1.5, -1.1, 0>, <1.5, 1.1, 0.1>
      pigment { mandel 40 interior 1, 2 color_map { Map } translate x*0.6 scale 0.8 }
      finish { ambient 0.3 } translate <-1.8, 1.25, 0> }
box { <-1.5, -1.1, 0>, <1.5, 1.1, 0.1>
      pigment { julia <0.36, 0.25>, 30 exponent 3 exterior 6, 0.3 color_map { Map } scale 0.8 }
      finish { ambient 0.3 } translate <1.8, 1.25, 0> }
box { <-1.5, -1.1, 0>, <1.5, 1.1, 0.1>
      pigment { magnet 1 mandel 30 color_map { Map } translate x*-1.5 scale 0.5 }
      finish { ambient 0.3 } translate <-1.8, -1.25, 0> }
box { <-1.5, -1.1, 0>, <1.5, 1.1, 0.1>
      pigment { magnet 2 julia <1.7, 0.6>, 30 interior 2, 1 color_map { Map } scale 0.7 }
      finish { ambient 0.3 } translate <1.8, -1.25, 0> }
sphere { <0, 0, -1.5>, 0.8 pigment { rgb <0.8, 0.8, 0.85> }
         normal { mandel 30 0.8 interior 1, 1 accuracy 0.01 scale 0.5 } finish { phong 0.6 } }
