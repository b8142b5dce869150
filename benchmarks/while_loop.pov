// Parse benchmark: a #while loop of 10^6 iterations with arithmetic in its body.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare I = 0;
#declare S = 0;
#while (I < 1000000)
  #declare S = S + sin(I * 0.001) * 2 + I / 3 - mod(I, 7);
  #declare I = I + 1;
#end
camera { location <0, 0, -4> look_at 0 }
light_source { <0, 4, -4> color rgb 1 }
sphere { 0, 1 + S * 1e-12 pigment { rgb 1 } }
