// Normal test: slope maps. Panels whose normal's sampled values go through a slope_map: the
// #default normal's onion as a triangle wave "the hard way" (an abrupt turn at 0.5), gradient
// as a sine wave, a float entry (height and slope both), bozo through a hump; a panel that
// only adds a wave to the #default normal; bumps, whose tilt is its own formula, ignores its
// slope map. The maps start and end at one height, so the values' wraps leave no step.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -17.6> right x*4/3 direction 3*z }
light_source { <200, 200, -100> color rgb 1 }
#default { pigment { rgb 1 } normal { onion 0.8 scale 0.4 } finish { phong 0.8 phong_size 40 } }
#declare Panel = box { <-1, -1, 0>, <1, 1, 1> scale 0.85 }
object { Panel normal { triangle_wave } translate <-3, 2, 0> }
object { Panel normal { slope_map { [0 <0, 1>] [0.5 <1, 1>] [0.5 <1, -1>] [1 <0, -1>] } }
         translate <0, 2, 0> }
object { Panel normal { gradient x 1.2 slope_map { [0 <0.5, 1>] [0.25 <1, 0>] [0.5 <0.5, -1>]
                                                [0.75 <0, 0>] [1 <0.5, 1>] } scale 1.25 }
         translate <3, 2, 0> }
object { Panel normal { slope_map { [0, 0.2] [0.6 <1, 3>] [1, 0.2] } } translate <-3, -1, 0> }
object { Panel normal { bozo 1 slope_map { [0 <0, 0>] [0.5 <1, 0>] [1 <0, 0>] } scale 0.75 }
         translate <0, -1, 0> }
object { Panel normal { bumps 0.6 slope_map { [0 <1, 0>] [1 <0, 0>] } scale 0.75 }
         translate <3, -1, 0> }
