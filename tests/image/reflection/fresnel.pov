// Fresnel reflection test (tests/image/ReflectionImageTest.cpp): `reflection { 0, 1 fresnel }`
// follows the dielectric's reflectance at the interior's ior, on a planar mirror (ior 1.5) and
// a curved one (ior 2.4), both opaque.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -5> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 8, -6> rgb 1 }
background { rgb <0.25, 0.35, 0.55> }
plane { y, 0 pigment { checker rgb 0.2 rgb <0.1, 0.2, 0.1> }
  finish { reflection { 0, 1 fresnel } } interior { ior 1.5 } }
sphere { <-0.9, 1, 0>, 1 pigment { rgb <0.1, 0.1, 0.3> }
  finish { reflection { 0.0, 1.0 fresnel } phong 0.5 } interior { ior 2.4 } }
box { <0.5, 0, -0.6>, <1.7, 1.2, 0.6> rotate y * 20 pigment { rgb <0.9, 0.5, 0.2> } }
