// Pattern test: warps. A floor of a gradient repeated with an offset and a flip; a box whose
// onion takes a turbulence warp between two transforms; a sphere whose pigment map's entries
// are read at the point the map's pattern reads, after its warps; a sphere of an average whose
// entries are repeated with it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -7> look_at <0, 1.2, 0> right x*4/3 angle 62 }
light_source { <-4, 8, -6> color rgb 1 }
sky_sphere { pigment { rgb <0.6, 0.7, 0.9> } }
plane { y, 0
  pigment { gradient x color_map { [0 rgb <0.9, 0.8, 0.3>] [0.5 rgb <0.7, 0.2, 0.1>] [1 rgb <0.1, 0.3, 0.5>] }
            scale 1.3 warp { repeat x*1.5 offset <0.4, 0, 0> flip x } rotate y*15 }
  finish { ambient 0.15 diffuse 0.8 } }
box { <-1, 0, -1>, <1, 2, 1>
  pigment { onion color_map { [0 rgb <0.9, 0.7, 0.2>] [1 rgb <0.2, 0.1, 0.6>] }
            scale 0.3 warp { turbulence <0.3, 0.6, 0.2> octaves 4 omega 0.6 lambda 2.5 } rotate z*30 }
  rotate y*-30 translate <-2.3, 0, 0.5> }
sphere { <0, 1, 0>, 1
  pigment { gradient y turbulence 0.2
    pigment_map { [0.2 checker rgb 1, rgb <0.6, 0.2, 0.1> scale 0.25] [0.8 rgb <0.2, 0.5, 0.3>] }
    warp { repeat z*0.5 flip y } scale 1.2 }
  finish { phong 0.4 } }
sphere { <2.3, 1, 0.3>, 1
  pigment { average
    pigment_map { [1 gradient y color_map { [0 rgb <1, 0.3, 0>] [1 rgb <0, 0.3, 1>] }]
                  [1 spherical color_map { [0 rgb 0.2] [1 rgb 1] } scale 0.3] }
    warp { repeat x*0.6 offset y*0.2 } translate 2.3*x } }
