// Shadow test: POV-Ray's adaptive area lights (pov-model.md §4.7). A 3×3 light with adaptive 0
// traces its corners first and subdivides only where they differ: a tiny no_image sphere that
// blocks only the centre sample's rays is never seen, so the floor under it stays fully lit.
// The box's penumbra, where corners differ, is subdivided down to every sample.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -5> look_at <0, 0, 0.5> right x*4/3 angle 50 }
light_source { <0, 5, 0> color rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 3, 3 adaptive 0 }
background { rgb <0.05, 0.05, 0.1> }
plane  { y, 0 pigment { rgb <0.9, 0.9, 0.9> } finish { ambient 0.1 diffuse 0.7 } }
sphere { <0, 4.5, 0>, 0.05 pigment { rgb 1 } no_image }
box    { <1, 0, 1>, <1.8, 1.5, 1.8> pigment { rgb <0.35, 0.85, 0.3> }
         finish { ambient 0.1 diffuse 0.6 } }
