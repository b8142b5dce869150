// Pattern test: a sky_sphere with a gradient pigment and colour map, turned by the sky's own
// transform, with emission, seen around a lit sphere on a checker floor (pov-model.md §8).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -5> look_at <0, 1.4, 0> right x*4/3 angle 70 }
light_source { <-3, 6, -4> color rgb 1 }
sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.9, 0.7, 0.5>] [0.3 rgb <0.3, 0.5, 0.9>]
                                   [1 rgb <0.05, 0.1, 0.4>] } }
  rotate z*20
  emission 0.9
}
plane { y, 0 pigment { checker rgb 0.8, rgb 0.3 } finish { ambient 0.2 diffuse 0.7 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
