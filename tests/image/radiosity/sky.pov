// Radiosity test: no light source; a white ground and objects lit only by what they gather
// from an emitting sky dome (recursion_limit 1), in a 3.7 scene, where ambient is dropped.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity { count 200 error_bound 0.3 recursion_limit 1 brightness 1 }
}
camera { location <0, 4, -9> look_at <0, 0.8, 0> right x*4/3 angle 50 }
sphere { 0, 1000 hollow no_shadow
  pigment { gradient y color_map { [0 rgb <1, 0.95, 0.85>] [0.3 rgb <0.45, 0.6, 1>] } scale 1000 }
  finish { emission 1 diffuse 0 } }
plane  { y, 0 pigment { rgb 0.9 } finish { ambient 0.4 diffuse 0.7 } }
sphere { <-1.6, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { diffuse 0.8 } }
box    { <0.3, 0, -0.7>, <1.7, 1.6, 0.7> rotate y*25 pigment { rgb <0.3, 0.8, 0.4> } }
