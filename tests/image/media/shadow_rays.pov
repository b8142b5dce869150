// Media test: light dimmed by the media of the containers its shadow rays cross. A box of
// coloured absorption above the floor shadows it; the floor inside a sphere of scattering is
// dimmed from each point to where the ray leaves; a shell (a difference) shadows as a ring; a
// light inside a box of media is not dimmed at all, as in POV-Ray, which counts the media only
// up to the shadow ray's last crossing of a surface.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7.5> look_at <0, 0.4, 0.3> right x*4/3 angle 52 }
light_source { <-2, 7, -1> color rgb 1.1 }
light_source { <2.6, 0.8, -1.4> color rgb <0.5, 0.45, 0.3> fade_distance 1.5 fade_power 2 }
plane { y, 0 pigment { rgb 0.85 } finish { ambient 0.05 diffuse 0.8 } }
box { <-2.6, 1.4, -0.6>, <-0.8, 1.9, 1.2> hollow pigment { rgbt 1 }
  interior { media { absorption rgb <0.3, 0.9, 1.8> } } }
sphere { <0.6, 0.3, -0.4>, 1.1 hollow pigment { rgbt 1 }
  interior { media { scattering { 1, rgb 0.35 } absorption 0.25 } } }
difference {
  sphere { 0, 1 } sphere { 0, 0.7 }
  hollow pigment { rgbt 1 }
  interior { media { absorption rgb 1.5 } }
  scale <1, 0.5, 1> translate <1.2, 2.6, 1.8> }
box { <1.6, 0, -2.4>, <3.6, 1.6, -0.4> hollow pigment { rgbt 1 }
  interior { media { absorption 0.35 } } }
