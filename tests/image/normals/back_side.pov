// Normal test: surfaces seen from their back. A wall whose normal points away from the camera
// and an open cylinder seen into, both bumped, and a box seen through a clipped window: POV-Ray
// turns the normal to the ray first and tilts it after, so the bumps keep their side.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 1, 0> right x*4/3 angle 60 }
light_source { <-4, 6, -8> color rgb 1 }
plane { z, 2 pigment { rgb <0.8, 0.75, 0.6> } normal { bumps 0.8 scale 0.3 }
        finish { ambient 0.1 } }
plane { y, 0 pigment { rgb 0.6 } }
cylinder { <0, 0, 0>, <0, 1.4, 0>, 1 open
  pigment { rgb <0.3, 0.6, 0.9> } normal { wrinkles 0.9 scale 0.25 } finish { phong 0.5 }
  rotate x*-35 translate <1.6, 0.6, 0> }
sphere { <-1.6, 1, 0>, 1
  pigment { rgb <0.9, 0.4, 0.3> } normal { dents 1.2 scale 0.3 }
  clipped_by { plane { -z, 0.2 } } }
