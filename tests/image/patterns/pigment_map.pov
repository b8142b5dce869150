// Pattern test: pigment maps. A gradient over a solid, a turned bozo and a nested map; wood
// over two patterns; average with weights; a checker of two patterned pigments; a sky whose
// gradient blends a solid horizon into clouds. Each entry keeps its own transforms and takes
// the map's, written after it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -7> look_at <0, 1.2, 0> right x*4/3 angle 62 }
light_source { <-4, 8, -6> color rgb 1 }
#declare Clouds = pigment { bozo color_map { [0 rgb <0.3, 0.4, 0.9>] [0.6 rgb 1] } scale 0.2 }
#declare Rings = pigment { onion color_map { [0 rgb <0.9, 0.8, 0.1>] [1 rgb <0.1, 0.5, 0.2>] }
                           scale 0.3 }
sky_sphere { pigment { gradient y
  pigment_map { [0.05 rgb <0.9, 0.7, 0.6>] [0.3 Clouds scale <1, 0.3, 1>] } } }
plane { y, 0 pigment { checker pigment { Rings } pigment { Clouds rotate y*30 } scale 1.5 }
        finish { ambient 0.15 diffuse 0.8 } }
box { <-1, 0, -1>, <1, 2, 1>
  pigment { gradient y
    pigment_map { [0.1 rgb <0.8, 0.1, 0.1>] [0.45 Clouds scale <1, 0.15, 1> rotate z*60]
                  [0.8 gradient x pigment_map { [0 Rings] [1 rgb <0.1, 0.1, 0.6>] }
                       scale 0.5] }
    scale 2 }
  rotate y*-30 translate <-2.3, 0, 0.5> }
sphere { <0, 1, 0>, 1
  pigment { wood turbulence 0.1
    pigment_map { [0.3 Rings] [0.7 checker rgb 1, rgb <0.6, 0.2, 0.1> scale 0.2] }
    scale 0.4 rotate x*60 }
  finish { phong 0.4 } }
sphere { <2.3, 1, 0.3>, 1
  pigment { average
    pigment_map { [1 Clouds] [4 gradient y color_map { [0 rgb <1, 0.3, 0>] [1 rgb <0, 0.3, 1>] }
                     scale 2 translate -y] [1 rgb <0.2, 0.8, 0.2>] } } }
