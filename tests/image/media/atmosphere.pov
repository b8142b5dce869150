// Media test: atmospheric media (a `media {}` statement) scattering and absorbing the light of
// a point light in a closed room, with a column casting its shadow through the haze.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1.5, 0> right x*4/3 angle 60 }
media { scattering { 1, rgb 0.04 } absorption rgb 0.02 }
light_source { <1.5, 4, 1.5> rgb 1.5 }
box { <-4, 0, -7>, <4, 5, 4> pigment { rgb 0.8 } finish { ambient 0.05 diffuse 0.7 } hollow }
cylinder { <0.4, 0, 0.4>, <0.4, 3, 0.4>, 0.35 pigment { rgb <0.9, 0.6, 0.3> } }
