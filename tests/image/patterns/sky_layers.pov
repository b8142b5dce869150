// Pattern test: a sky_sphere of three pigments, composed from the last (on top) down: a
// gradient, a filtering bozo cloud layer and a transmitting marble veil, turned by the sky's
// transform, with emission, over a lit sphere and checker floor (pov-model.md §8).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -5> look_at <0, 2, 0> right x*4/3 angle 75 }
light_source { <-3, 6, -4> color rgb 1 }
sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.9, 0.7, 0.5>] [0.4 rgb <0.3, 0.5, 0.9>]
                                   [1 rgb <0.05, 0.1, 0.4>] } }
  pigment { bozo color_map { [0.0 rgbf <0.9, 0.9, 0.8, 0.2>] [0.5 rgbf <0.7, 0.7, 0.7, 0.7>]
                             [0.7 rgbf <1, 1, 1, 1>] } scale <0.3, 0.1, 0.3> }
  pigment { marble color_map { [0 rgbt <1, 0.4, 0.4, 0.6>] [1 rgbt <0.2, 1, 0.3, 0.9>] }
            scale 0.5 }
  rotate z*15
  emission 0.9
}
plane { y, 0 pigment { checker rgb 0.8, rgb 0.3 } finish { ambient 0.2 diffuse 0.7 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
