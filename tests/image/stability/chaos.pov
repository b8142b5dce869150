// Stability test, finiteness only: values where a float cannot follow POV-Ray's doubles and
// the image turns to noise (no comparison with POV-Ray): noise and turbulence 10^5 pattern units
// from the origin, turbulence of 10^3 and 10^4, frequency 10^4, wrinkles of amount 50, a
// negative fog distance and a fog_alt of 0 (POV-Ray's own division by zero).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -8> look_at <0, 1, 0> right x*4/3 angle 60 }
light_source { <-4, 8, -6> color rgb 1 }
fog { fog_type 2 distance 20 color rgb 0.7 fog_offset 1 fog_alt 0 }
fog { distance -50 color rgb <0.2, 0.3, 0.4> }
plane  { y, 0 pigment { granite translate 1e5 scale 0.5 } normal { bumps 100 scale 0.3 } }
sphere { <0, 1, 0>, 1 pigment { bozo turbulence 1e3 translate -1e5 frequency 1e4 } }
sphere { <1.5, 1, -3>, 0.5 pigment { marble turbulence 1e4 } normal { wrinkles 50 } }
sphere { <-1.5, 1, -3>, 0.5 pigment { agate agate_turb 1e6 } normal { granite 1e6 } }
