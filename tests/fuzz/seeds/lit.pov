// Image test 2: spheres, a box and a plane lit by one point light with phong and specular
// highlights (pov-model.md §1.4–§1.7). The light sits at the camera, so every shadow POV-Ray
// casts hides exactly behind its caster: the comparison measures shading, not shadows (#6).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Eye = <0.5, 2, -6>;
camera { location Eye look_at <0, 0.8, 0> right x*4/3 angle 50 }
light_source { Eye color rgb <1, 0.95, 0.9> }
background { rgb <0.05, 0.05, 0.1> }
plane  { y, 0 pigment { rgb <0.7, 0.65, 0.6> } finish { ambient 0.1 diffuse 0.7 } }
sphere { <-1.3, 1, 0>, 1 pigment { rgb <0.9, 0.25, 0.2> }
         finish { ambient 0.1 diffuse 0.6 phong 0.9 phong_size 40 } }
sphere { <1.1, 0.6, -0.8>, 0.6 pigment { rgb <0.25, 0.5, 0.95> }
         finish { ambient 0.05 diffuse 0.7 specular 0.8 roughness 0.03 brilliance 2 } }
box    { <0.1, 0, 0.8>, <1.5, 1.3, 2.2> rotate y*-25 pigment { rgb <0.35, 0.85, 0.3> }
         finish { ambient 0.1 diffuse 0.6 specular 0.4 roughness 0.1 } }
