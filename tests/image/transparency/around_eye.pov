// Transparency test: the camera inside a see-through sphere of radius 0.001 (advanced/
// bwstripe.pov's trick) whose transmit above 1 raises the contrast of everything behind it:
// (1 − 3)·its colour + 3·behind. The near plane must not cut the sphere away.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> right x*4/3 angle 50 }
sphere { <0, 2, -6>, 0.001 hollow pigment { rgb 0.5 transmit 3 } finish { ambient 1 diffuse 0 } }
light_source { <3, 8, -5> color rgb 1 }
#declare F = finish { ambient 0.4 diffuse 0.5 }
plane { y, 0 pigment { checker rgb 0.45 rgb 0.6 } finish { F } }
sphere { <-1.2, 1, 0>, 1 pigment { rgb <0.6, 0.45, 0.4> } finish { F } }
box { <0.4, 0, -0.6>, <2, 1.6, 1> rotate y*20 pigment { gradient y color_map { [0 rgb 0.4] [1 rgb 0.6] } } finish { F } }
// A room around everything: the scene's size alone would put the near plane beyond 0.001.
box { <-8, -0.01, -12>, <8, 12, 8> hollow pigment { rgb <0.5, 0.55, 0.6> } finish { F } }
