// Shadow test: one point light beside the camera, so the shadows of the spheres and the box fall
// on the plane and on each other (pov-model.md §5: shadows of point lights are exact).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 2.5, -6> look_at <0, 0.6, 0> right x*4/3 angle 50 }
light_source { <-4, 6, -3> color rgb <1, 0.95, 0.9> }
background { rgb <0.05, 0.05, 0.1> }
plane  { y, 0 pigment { rgb <0.7, 0.65, 0.6> } finish { ambient 0.15 diffuse 0.7 } }
sphere { <-1.2, 1, 0>, 1 pigment { rgb <0.9, 0.25, 0.2> }
         finish { ambient 0.1 diffuse 0.6 phong 0.9 phong_size 40 } }
sphere { <1.1, 0.6, -0.8>, 0.6 pigment { rgb <0.25, 0.5, 0.95> }
         finish { ambient 0.1 diffuse 0.7 specular 0.8 roughness 0.03 } }
box    { <0.1, 0, 0.8>, <1.5, 1.3, 2.2> rotate y*-25 pigment { rgb <0.35, 0.85, 0.3> }
         finish { ambient 0.1 diffuse 0.6 } }
