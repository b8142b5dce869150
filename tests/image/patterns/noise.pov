// Pattern test: the patterns that read POV-Ray's noise directly: bozo with its own default map,
// spotted, granite, dents, wrinkles and leopard, on spheres and a floor, scaled so that each
// shows several noise cells.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> right x*4/3 angle 55 }
light_source { <-3, 9, -6> color rgb 1 }
#declare Stone = color_map { [0 rgb <0.1, 0.1, 0.3>] [0.5 rgb <0.8, 0.5, 0.2>] [1 rgb <1, 1, 0.8>] }
plane  { y, 0 pigment { granite color_map { Stone } scale 3 } finish { ambient 0.25 } }
sphere { <-2.4, 1, 0>, 1 pigment { bozo scale 0.4 } finish { ambient 0.3 } }
sphere { <0, 1, 0>, 1 pigment { spotted color_map { Stone } scale 0.3 } }
sphere { <2.4, 1, 0>, 1 pigment { wrinkles color_map { Stone } scale 0.6 } }
sphere { <-1.2, 0.5, -2.2>, 0.5 pigment { dents color_map { Stone } scale 0.2 } }
sphere { <1.2, 0.5, -2.2>, 0.5 pigment { leopard color_map { Stone } scale 0.08 } }
