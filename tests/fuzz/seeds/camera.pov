// Image test 3: a camera with right, up, sky and angle all set, a non-square pixel aspect
// (|right|/|up| ≠ W/H) and a tilted sky, so any mistake in pov-model.md §7 moves pixels.
// Coloured objects at known places; one light at the camera (shadows hide behind casters).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Eye = <3, 2.5, -5>;
camera {
  location Eye
  right    x*1.6
  up       y*1.1
  sky      <0.3, 1, 0>
  angle    64
  look_at  <0, 0.5, 0>
}
light_source { Eye color rgb 1 }
background { rgb <0.2, 0.1, 0.05> }
plane  { y, -0.5 pigment { rgb <0.5, 0.6, 0.7> } }
sphere { <0, 0.5, 0>, 1 pigment { rgb <1, 0.9, 0.2> } finish { phong 0.6 phong_size 20 } }
sphere { <-2.2, 0, 1>, 0.5 pigment { rgb <1, 0.2, 0.6> } }
sphere { <2, 0, 1.5>, 0.5 pigment { rgb <0.2, 1, 0.5> } }
box    { <-0.5, -0.5, -2.5>, <0.5, 0.2, -1.5> pigment { rgb <0.2, 0.4, 1> } }
