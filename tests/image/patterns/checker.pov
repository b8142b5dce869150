// Pattern test: checker on a plane at y = 0 (POV-Ray's 1e-10 shift keeps it in one layer), on a
// plane moved to an integer height, and on a scaled, rotated box: a list pattern, its default
// and given colours, and the transforms of pigment and object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 3, -6> look_at <0, 0.5, 0> right x*4/3 angle 50 }
light_source { <-4, 8, -5> color rgb 1 }
plane  { y, 0 pigment { checker color rgb <0.9, 0.85, 0.8> color rgb <0.2, 0.25, 0.3> }
         finish { ambient 0.2 diffuse 0.7 } }
plane  { z, 4 pigment { checker scale 0.5 } finish { ambient 0.3 diffuse 0.5 } }
box    { <-1, 0, -1>, <1, 2, 1>
         pigment { checker rgb <1, 0.3, 0.2>, rgb <1, 0.9, 0.3> scale 0.5 }
         finish { ambient 0.2 diffuse 0.7 phong 0.3 }
         rotate y*30 scale 0.8 translate <1.6, 0, 0.5> }
sphere { <-1.5, 1, 0>, 1 scale <1, 1.2, 1>
         pigment { checker rgb <0.2, 0.4, 1>, rgb 1 scale 0.4 rotate <20, 30, 0> } }
