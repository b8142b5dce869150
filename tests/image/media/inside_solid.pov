// Media test: emission.pov with a wall that is not hollow. The camera lies inside it (a plane's
// inside is the half-space below its normal), and POV-Ray's media act only on rays that start
// outside every solid that is not hollow: nothing glows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> right x*4/3 angle 45 }
light_source { <-10, 10, -20> rgb 1 }
plane { z, 3 pigment { checker rgb 0.25, rgb 0.6 } finish { ambient 0.3 diffuse 0.6 } }
sphere { 0, 1.6
  pigment { rgbt 1 } hollow
  interior { media {
    emission 0.9
    density { spherical color_map { [0 rgb 0] [0.5 rgb <1, 0.4, 0.1>] [1 rgb <1, 1, 0.4>] } }
    density { gradient x color_map { [0 rgb 0.2] [1 rgb 1] } scale 3.2 translate -1.6*x }
    scale 1.6
  } }
  translate <-1.8, 0, 0>
}
box { <-1, -1, -1>, <1, 1, 1>
  pigment { rgbt 1 } hollow
  interior { media { emission color rgb <0.1, 0.3, 0.6> } }
  rotate <20, 35, 0> translate <2, 0.3, 0>
}
