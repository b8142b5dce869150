// Shadow test: infinite planes cast (pov-model.md §5), as the sky templates' cloud layers do.
// A plane of see-through cells over the ground filters the light by its own pattern where the
// shadow ray crosses it: clear cells pass, the others filter (the sphere stands in a filtered
// one). The light is a point light, so its maps are a cube reaching as far as POV-Ray's rays
// (a plane has no far end).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -4> look_at <0, 0.3, 0> right x*4/3 angle 60 }
light_source { <6, 40, -12> color rgb 1 }
background { rgb <0.1, 0.15, 0.3> }
plane { y, 6 hollow
        pigment { checker rgbt <1, 1, 1, 1>, rgbf <0.6, 0.8, 1, 0.5> scale 7 }
        finish { ambient 0.4 diffuse 0 } }
plane { y, 0 pigment { rgb <0.85, 0.85, 0.8> } finish { ambient 0.1 diffuse 0.8 } }
sphere { <0, 0.6, 0.5>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } }
