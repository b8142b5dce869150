// Curved reflection test (tests/image/ReflectionImageTest.cpp): a reflecting sphere over a
// checkered floor beside a box, a reflecting cylinder with variable reflection behind them,
// and a textured torus whose reflection is bumped; each curved mirror reads a cube map from its
// centre (osgPovMaterial::CubeMirror).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.8, -5> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 8, -6> rgb 1 }
background { rgb <0.25, 0.35, 0.55> }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.2, 0.4, 0.2> } }
sphere { <-0.9, 1, 0>, 1 pigment { rgb <0.8, 0.2, 0.1> } finish { reflection 0.6 phong 0.8 } }
box { <0.5, 0, -0.6>, <1.7, 1.2, 0.6> rotate y * 20 pigment { rgb <0.2, 0.3, 0.9> } }
cylinder { <1.2, 0, 2>, <1.2, 2, 2>, 0.4 pigment { rgb 0.7 }
  finish { reflection { 0.1, 0.9 falloff 2 } } }
torus { 0.5, 0.2 rotate x * -60 translate <-0.4, 0.6, -1.6> pigment { rgb <0.9, 0.8, 0.2> }
  normal { bumps 0.3 scale 0.1 } finish { reflection 0.4 metallic } }
