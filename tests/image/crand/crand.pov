// crand test (tests/image/CrandImageTest.cpp): two flat surfaces seen from above, evenly lit by
// parallel lights, so that their pixels differ only by crand's grain: the left with crand 0.3
// under two lights (each its own random share), the right with crand 0.1 under one.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right <4, 0, 0> up <0, 0, 3>
         sky <0, 0, 1> }
light_source { <-3, 10, -2> rgb 0.8 parallel point_at <0, 0, 0> }
light_source { <2, 10, 1> rgb <0.5, 0.4, 0.3> parallel point_at <0, 0, 0> }
box { <-2.5, -1, -2>, <0, 0, 2> pigment { rgb <0.8, 0.7, 0.6> } finish { crand 0.3 diffuse 0.8 } }
box { <0, -1, -2>, <2.5, -0.5, 2> pigment { rgb <0.3, 0.5, 0.8> } finish { crand 0.1 } }
