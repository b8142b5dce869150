// Image test: spheres drawn as ray-cast boxes (#4) where their depth, normals and patterns
// matter: spheres that cut each other and the floor, an ellipsoid (a sphere scaled unevenly
// and turned), a checkered and bumped sphere, and shadows of a light off the camera, which
// the boxes cast as spheres. The sky sphere around the camera is seen from inside.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.4, 2.2, -6> look_at <0, 0.7, 0> right x*4/3 angle 52 }
light_source { <-4, 7, -3> color rgb <1, 0.95, 0.9> }
sphere { 0, 100 pigment { rgb <0.2, 0.3, 0.5> } finish { ambient 1 diffuse 0 } hollow }
plane  { y, 0 pigment { rgb <0.7, 0.65, 0.6> } finish { ambient 0.1 diffuse 0.7 } }
sphere { <-1.4, 0.7, 0.3>, 1 pigment { rgb <0.9, 0.25, 0.2> }
         finish { ambient 0.1 diffuse 0.6 phong 0.9 phong_size 40 } }
sphere { <-0.6, 0.9, -0.2>, 0.6 pigment { rgb <0.95, 0.85, 0.3> }
         finish { ambient 0.1 diffuse 0.7 specular 0.6 roughness 0.02 } }
sphere { 0, 1 scale <1.1, 0.45, 0.7> rotate <0, 35, 20> translate <1.2, 0.6, 0.4>
         pigment { rgb <0.25, 0.5, 0.95> } finish { ambient 0.05 diffuse 0.7 phong 0.5 } }
sphere { <0.3, 0.45, -1.4>, 0.45
         pigment { checker rgb <0.9, 0.9, 0.9>, rgb <0.2, 0.6, 0.3> scale 0.25 }
         normal { bumps 0.5 scale 0.15 }
         finish { ambient 0.1 diffuse 0.7 phong 0.4 } }
