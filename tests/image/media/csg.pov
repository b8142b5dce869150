// Media test: containers made of several solids. A shell (a sphere less a smaller one, as
// POV-Ray's sky shells), a lens (an intersection of two spheres), a merge of a box and a sphere
// holding absorbing media once where they overlap, and a union whose children hold media each
// on their own (twice where they overlap). The merge is no_shadow: light dimmed by media on
// its way is not drawn here.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -12> look_at <0, 0, 0> right x*4/3 angle 50 }
light_source { <-10, 10, -20> rgb 1 }
plane { z, 3 hollow pigment { checker rgb 0.3, rgb 0.7 } finish { ambient 0.3 diffuse 0.6 } }
difference {
  sphere { 0, 1.5 } sphere { 0, 1.1 }
  pigment { rgbt 1 } hollow
  interior { media { emission rgb <0.6, 0.3, 0.1> } }
  translate <-3, 1.7, 0>
}
intersection {
  sphere { <-0.8, 0, 0>, 1.5 } sphere { <0.8, 0, 0>, 1.5 }
  pigment { rgbt 1 } hollow
  interior { media { emission rgb <0.1, 0.4, 0.6> } }
  translate <2.6, 1.7, 0>
}
merge {
  box { <-1, -0.8, -0.8>, <0.6, 0.8, 0.8> } sphere { <0.6, 0, 0>, 0.9 }
  pigment { rgbt 1 } hollow no_shadow
  interior { media { absorption rgb <0.3, 0.9, 1.5> } }
  translate <-2.6, -2, 0>
}
union {
  sphere { <-0.6, 0, 0>, 1 } sphere { <0.6, 0, 0>, 1 }
  pigment { rgbt 1 } hollow
  interior { media { emission rgb <0.3, 0.5, 0.2> } }
  translate <2.6, -2, 0>
}
