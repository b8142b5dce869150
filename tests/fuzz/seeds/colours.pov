// osgviewer test scene: three large objects side by side along x, lit only by their ambient term
// (ambient 1, diffuse 0, ambient_light 1), so each shows its pigment sRGB-encoded from any view.
// osgviewer's home view looks along +y (OSG's z up), i.e. from below here: the row along x is
// seen from there as well as from POV-Ray's camera. Expected 8-bit colours (sRGB curve):
//   background <0.25, 0.25, 0.25> -> (137, 137, 137)
//   red sphere <0.8, 0.02, 0.02>  -> (231,  39,  39)
//   green box  <0.02, 0.5, 0.02>  -> ( 39, 188,  39)
//   blue sphere <0.02, 0.05, 0.7> -> ( 39,  63, 218)
// Keep these in step with tests/viewer/osgviewer_test.sh.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -8> look_at <0, 0, 0> right x*4/3 angle 60 }
light_source { <0, 2, -4> color rgb <1, 1, 1> shadowless }
background { rgb <0.25, 0.25, 0.25> }
sphere { <-2.3, 0, 0>, 1 pigment { rgb <0.8, 0.02, 0.02> } finish { ambient 1 diffuse 0 } }
box    { <-0.9, -0.9, -0.9>, <0.9, 0.9, 0.9> pigment { rgb <0.02, 0.5, 0.02> } finish { ambient 1 diffuse 0 } }
sphere { <2.3, 0, 0>, 1 pigment { rgb <0.02, 0.05, 0.7> } finish { ambient 1 diffuse 0 } }
