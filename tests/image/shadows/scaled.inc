// The point-light shadow scene at scale S (declared by the including file): every position,
// radius and the camera scale together, so POV-Ray's image changes only through its fixed
// tolerances (shadow rays ignore occluders within 1e-3 units, pov-model.md §5).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 2.5, -6> look_at <0, 0.6, 0> right x*4/3 angle 50 scale S }
light_source { <-4, 6, -3> color rgb <1, 0.95, 0.9> scale S }
background { rgb <0.05, 0.05, 0.1> }
plane  { y, 0 pigment { rgb <0.7, 0.65, 0.6> } finish { ambient 0.15 diffuse 0.7 } }
sphere { <-1.2, 1, 0>, 1 pigment { rgb <0.9, 0.25, 0.2> }
         finish { ambient 0.1 diffuse 0.6 phong 0.9 phong_size 40 } scale S }
sphere { <1.1, 0.6, -0.8>, 0.6 pigment { rgb <0.25, 0.5, 0.95> }
         finish { ambient 0.1 diffuse 0.7 } scale S }
box    { <0.1, 0, 0.8>, <1.5, 1.3, 2.2> rotate y*-25 pigment { rgb <0.35, 0.85, 0.3> }
         finish { ambient 0.1 diffuse 0.6 } scale S }
