// Pattern test: slope. Spheres and a box whose colour follows the surface's world normal: the
// simple form (turned with its pigment, which turns nothing: the slope reads world normals),
// a range, altitude with its own range and the two weights from the vectors' lengths,
// point_at, and a texture map of slope and altitude as terrains use it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -9> look_at <0, 0.8, 0> right x*4/3 angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
#declare Map = color_map { [0 rgb <0.1, 0.1, 0.5>] [0.5 rgb <0.9, 0.8, 0.3>] [1 rgb <0.8, 0.2, 0.1>] }
sphere { <-3, 2.6, 0>, 1 pigment { slope y color_map { Map } rotate z*40 } finish { ambient 0.4 } }
sphere { <0, 2.6, 0>, 1 pigment { slope { x, 0.25, 0.75 } color_map { Map } } finish { ambient 0.4 } }
sphere { <3, 2.6, 0>, 1 pigment { slope { point_at <6, 6, -4> } color_map { Map } }
         finish { ambient 0.4 } }
sphere { <-3, 0, 0>, 1
         pigment { slope { -y*3, 0, 0.5 altitude y, -0.8, 0.9 } color_map { Map } }
         finish { ambient 0.4 } }
box { <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8> rotate <30, 40, 0>
      pigment { slope z color_map { Map } } finish { ambient 0.4 } }
sphere { <3, 0, 0>, 1.1
         texture { slope { y altitude y*0.5 }
                   texture_map { [0.3 pigment { rgb <0.2, 0.5, 0.2> }]
                                 [0.55 pigment { rgb <0.5, 0.4, 0.3> }]
                                 [0.55 pigment { rgb 0.5 }] [0.8 pigment { rgb 1 }] }
                   translate y*0.2 } }
