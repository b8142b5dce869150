// Pattern test: quilted, as a pigment (its value through a colour map) and as a normal (its
// own vector formula), with its default controls and with control0 and control1 written.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> right x*4/3 angle 55 }
light_source { <-3, 9, -6> color rgb 1 }
plane  { y, 0 pigment { quilted color_map { [0 rgb <0.2, 0.25, 0.5>] [1 rgb <0.95, 0.9, 0.7>] }
                        scale 0.8 }
         finish { ambient 0.2 } }
box    { <-3.4, 0, 0.5>, <-1.2, 2.2, 1.5> pigment { rgb <0.9, 0.4, 0.3> }
         normal { quilted 0.9 control0 0.3 control1 0.7 scale 0.4 } finish { phong 0.6 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.4, 0.8, 0.4> } normal { quilted 1.2 scale 0.3 }
         finish { phong 0.6 } }
sphere { <2.4, 1, 0>, 1
         pigment { quilted control0 -0.5 control1 1.5 scale 0.35
                   color_map { [0 rgb <0.1, 0.2, 0.6>] [0.5 rgb 1] [1 rgb <0.8, 0.2, 0.1>] } } }
