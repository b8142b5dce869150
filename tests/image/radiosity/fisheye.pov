// Radiosity test: the room of room.pov through a 120-degree fisheye, drawn through a cube of
// views around the eye. The shadow maps are sized for the cube's faces from the start: laid out
// first for the radiosity's small passes and again for the faces, the radiosity gathered under
// shadow everywhere (14.06 dB).
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity { count 200 error_bound 0.3 recursion_limit 2 gray_threshold 0.4 brightness 1 }
}
camera { fisheye angle 120 location <0, 2.5, -1.9> look_at <0, 2, 3> right x*4/3 }
light_source { <0, 4.5, 1> color rgb 1 fade_distance 3 fade_power 2 }
#declare Wall = finish { diffuse 0.8 }
box { <-3, -0.1, -2>, <3, 0, 3> pigment { rgb 0.8 } finish { Wall } }
box { <-3, 5, -2>, <3, 5.1, 3> pigment { rgb 0.8 } finish { Wall } }
box { <-3, 0, 3>, <3, 5, 3.1> pigment { rgb 0.8 } finish { Wall } }
box { <-3, 0, -2.1>, <3, 5, -2> pigment { rgb 0.8 } finish { Wall } }
box { <-3.1, 0, -2>, <-3, 5, 3> pigment { rgb <0.8, 0.1, 0.1> } finish { Wall } }
box { <3, 0, -2>, <3.1, 5, 3> pigment { rgb <0.1, 0.7, 0.1> } finish { Wall } }
sphere { <-1, 1, 1>, 1 pigment { rgb 0.9 } finish { Wall } }
box { <0.6, 0, -0.5>, <2, 2.2, 0.9> rotate y*-20 pigment { rgb 0.9 } finish { Wall } }
