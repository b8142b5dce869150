// What the camera tests look at: a mirroring checkered floor, a sky, and one shape in every
// direction around the eye (<0.5, 1.5, 0.3>), the floor and the sky included, so that every
// part of a wide projection shows something.
#version 3.7;
#ifndef (Floor_Reflection) #declare Floor_Reflection = 0.25; #end
global_settings { assumed_gamma 1.0 }
sky_sphere {
    pigment { gradient y color_map { [0 rgb <0.9, 0.85, 0.7>] [1 rgb <0.2, 0.4, 0.8>] } }
}
light_source { <4, 8, -3> rgb 1.2 }
plane {
    y, 0
    pigment { checker rgb 0.9, rgb 0.3 scale 2 }
    finish { reflection Floor_Reflection }
}
sphere { <0, 1, 5>, 1 pigment { rgb <0.9, 0.2, 0.2> } finish { phong 0.6 } }
box { <4, 0, -1>, <6, 3, 1> pigment { rgb <0.2, 0.8, 0.3> } }
cylinder { <-5, 0, 0>, <-5, 4, 0>, 0.8 pigment { rgb <0.2, 0.3, 0.9> } }
cone { <0, 0, -5>, 1.2, <0, 3, -5>, 0 pigment { rgb <0.9, 0.8, 0.2> } }
torus { 1, 0.3 rotate x * 90 translate <3, 2, 4> pigment { rgb <0.8, 0.3, 0.8> } }
sphere { <0, 9, 0>, 1.5 pigment { rgb <1, 0.5, 0> } }
