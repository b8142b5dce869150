// Pattern test: the map patterns that measure a distance or an angle (onion, spherical,
// cylindrical, boxed, planar, radial with its own default map), each on its own sphere or box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> right x*4/3 angle 55 }
light_source { <-3, 9, -6> color rgb 1 }
#declare Warm = color_map { [0 rgb <0.1, 0.1, 0.4>] [0.5 rgb <0.9, 0.4, 0.1>] [1 rgb <1, 1, 0.7>] }
plane  { y, 0 pigment { onion color_map { Warm } scale 1.5 } finish { ambient 0.25 diffuse 0.6 } }
sphere { <-2.4, 1, 0>, 1 pigment { spherical color_map { Warm } } finish { ambient 0.3 } }
sphere { <0, 1, 0>, 1 pigment { cylindrical color_map { Warm } scale 0.8 } }
box    { <-0.9, 0.1, -0.9>, <0.9, 1.9, 0.9> translate <2.4, 0, 0>
         pigment { boxed color_map { Warm } translate <0, 1, 0> scale 1.1 translate <2.4, 0, 0> } }
sphere { <-1.2, 0.5, -2.2>, 0.5 pigment { planar color_map { Warm } scale 0.3 translate y*0.5 } }
sphere { <1.2, 0.5, -2.2>, 0.5 pigment { radial frequency 4 } }
