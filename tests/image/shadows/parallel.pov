// Shadow test: a parallel light at a low angle, long shadows; one orthographic map fitted to the
// casters seen along the light (pov-model.md §4.2, §5).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 3, -7> look_at <0, 0.6, 0> right x*4/3 angle 50 }
light_source { <6, 4, -2> color rgb <1, 0.95, 0.85> parallel point_at <0, 0, 0> }
background { rgb <0.05, 0.05, 0.1> }
plane  { y, 0 pigment { rgb <0.7, 0.65, 0.6> } finish { ambient 0.15 diffuse 0.7 } }
sphere { <-1.2, 1, 0>, 1 pigment { rgb <0.9, 0.25, 0.2> }
         finish { ambient 0.1 diffuse 0.6 specular 0.5 roughness 0.02 } }
torus  { 0.6, 0.2 rotate x*70 translate <1.3, 0.9, -0.6> pigment { rgb <0.25, 0.5, 0.95> }
         finish { ambient 0.1 diffuse 0.7 } }
box    { <0.1, 0, 0.8>, <1.5, 1.3, 2.2> rotate y*-25 pigment { rgb <0.35, 0.85, 0.3> }
         finish { ambient 0.1 diffuse 0.6 } }
