// Radiosity test: the room of room.pov with a sphere of glowing media under its ceiling. POV-Ray's
// radiosity rays pass through media (`radiosity { media off }`, its default), so the glow lights
// nothing: the walls are lit by the point light and its bounces alone.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity { count 200 error_bound 0.3 recursion_limit 2 gray_threshold 0.4 brightness 1 }
}
camera { location <0, 2.5, -1.9> look_at <0, 2, 3> right x*4/3 angle 75 }
light_source { <0, 4.5, 1> color rgb 1 fade_distance 3 fade_power 2 }
#declare Wall = finish { diffuse 0.8 }
box { <-3, -0.1, -2>, <3, 0, 3> pigment { rgb 0.8 } finish { Wall } }
box { <-3, 5, -2>, <3, 5.1, 3> pigment { rgb 0.8 } finish { Wall } }
box { <-3, 0, 3>, <3, 5, 3.1> pigment { rgb 0.8 } finish { Wall } }
box { <-3, 0, -2.1>, <3, 5, -2> pigment { rgb 0.8 } finish { Wall } }
box { <-3.1, 0, -2>, <-3, 5, 3> pigment { rgb <0.8, 0.1, 0.1> } finish { Wall } }
box { <3, 0, -2>, <3.1, 5, 3> pigment { rgb <0.1, 0.7, 0.1> } finish { Wall } }
sphere { <-1, 1, 1>, 1 pigment { rgb 0.9 } finish { Wall } }
sphere {
  <1.2, 3.4, 1.5>, 0.7
  pigment { rgbt 1 } hollow
  interior { media { emission rgb <2, 1.6, 0.6> } }
}
