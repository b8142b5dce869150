// Media test: a spotlight through scattering media (Henyey-Greenstein, leaning forward) that
// fill a room, an opaque sphere in the beam casting its shadow through them, and a light that
// does not scatter (media_interaction off) lighting the room.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1.5, 0> right x*4/3 angle 60 }
light_source { <0, 3.5, -6> rgb 0.3 media_interaction off }
light_source { <1, 6, 1> rgb 2 spotlight point_at <0, 0, 0> radius 14 falloff 20 }
box { <-5, 0, -8>, <5, 7, 5>
  pigment { rgb 0.7 } finish { ambient 0.05 diffuse 0.7 } hollow
  interior { media { scattering { 5, rgb 0.06 eccentricity 0.4 } } }
}
sphere { <0.5, 3, 0.5>, 0.7 pigment { rgb <0.2, 0.5, 0.9> } }
