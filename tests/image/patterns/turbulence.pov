// Pattern test: turbulence. Marble and wood use it inside the pattern (their default triangle
// wave and maps), agate with agate_turb, and the turbulence warp moving a checker and a
// gradient, with octaves, omega and lambda, written before and after the pattern's transforms;
// one pattern with its own noise_generator 1.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> right x*4/3 angle 55 }
light_source { <-3, 9, -6> color rgb 1 }
plane  { y, 0 pigment { checker rgb <0.9, 0.85, 0.7>, rgb <0.3, 0.35, 0.5>
                        turbulence 0.4 scale 0.7 octaves 3 } finish { ambient 0.25 } }
sphere { <-2.4, 1, 0>, 1 pigment { marble turbulence 1.2 scale 0.6 } finish { ambient 0.3 } }
sphere { <0, 1, 0>, 1 pigment { wood turbulence <0.08, 0.08, 0> scale 0.15 rotate x*80 } }
sphere { <2.4, 1, 0>, 1 pigment { agate agate_turb 0.7 scale 0.5 } }
sphere { <-1.2, 0.5, -2.2>, 0.5
         pigment { gradient x color_map { [0 rgb <0.2, 0.3, 0.9>] [1 rgb <1, 0.9, 0.4>] }
                   scale 0.3 turbulence <0.6, 0.3, 0.1> omega 0.7 lambda 2.5 } }
sphere { <1.2, 0.5, -2.2>, 0.5 pigment { bozo noise_generator 1 turbulence 0.3 scale 0.25 } }
