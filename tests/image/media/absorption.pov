// Media test: absorbing media in a box in front of a lit checkered wall, with an opaque sphere
// half inside the box, so that each ray's path through the media ends at the sphere. The box is
// no_shadow: its media do not dim the light (shadow rays through media are not drawn here).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -10> look_at <0, 0, 0> right x*4/3 angle 45 }
light_source { <-5, 10, -20> rgb 1.2 }
plane { z, 3 hollow pigment { checker rgb <1, 0.9, 0.7>, rgb 0.3 } finish { ambient 0.2 diffuse 0.8 } }
box { <-3, -1.5, -1.5>, <3, 1.5, 1.5>
  pigment { rgbt 1 } hollow no_shadow
  interior { media { absorption rgb <0.15, 0.4, 0.7> } }
}
sphere { <1.2, 0, -1.5>, 1 pigment { rgb <0.9, 0.2, 0.2> } }
