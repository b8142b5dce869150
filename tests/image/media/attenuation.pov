// Media test: haze in a room (atmospheric media of one density) lit by a point light whose
// light the haze dims on its way (media_attenuation on), and by a weak light that it does not
// dim (media_attenuation off, the default) and that does not scatter.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1.5, 0> right x*4/3 angle 60 }
media { scattering { 1, rgb 0.03 } absorption rgb <0.02, 0.04, 0.08> }
light_source { <2, 4, 2> rgb 2 media_attenuation on }
light_source { <-2, 3, -4> rgb 0.2 media_interaction off }
box { <-4, 0, -7>, <4, 5, 4> pigment { rgb 0.8 } finish { ambient 0.05 diffuse 0.7 } hollow }
sphere { <0.5, 1, 0.5>, 0.8 pigment { rgb <0.9, 0.6, 0.3> } }
