// Shadow test: a point light far beyond small casters (about 1400 units from spheres half a
// unit across, as the language samples light them): one perspective map fitted to the
// casters, its depth range starting near them, so that its depth test still tells the
// casters' near sides from their far sides; the infinite floor is no nearer to the light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -15> angle 35 look_at <0, 0, 0> }
light_source { <100, 1000, -1000> rgb 1 }
plane { -z, -1 pigment { checker rgb 0.8 rgb 1 } }
#declare I = 0;
#while (I < 6)
  sphere { <-4 + I * 1.6, -2 + I * 0.8, -1>, 0.3 + I * 0.05 pigment { rgb <1, 1 - I / 6, I / 6> } }
  #declare I = I + 1;
#end
