// Transparency test (tests/image/TransparencyImageTest.cpp): a see-through merge has no inner
// surfaces (its spheres' parts inside each other are gone), a union of the same spheres keeps
// them; a merge of a box and a cylinder, filtered, over the checkered floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -5.5> look_at <0, 0.7, 0> angle 55 }
light_source { <-5, 8, -6> rgb 1 }
background { rgb <0.25, 0.35, 0.55> }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.2, 0.4, 0.2> } }
merge {
    sphere { <-1.5, 1, 0>, 0.8 }
    sphere { <-0.9, 1.1, 0>, 0.75 }
    pigment { rgbf <1, 0.6, 0.3, 0.8> }
    finish { phong 0.9 phong_size 10 }
}
union {
    sphere { <0.8, 1, 0>, 0.8 }
    sphere { <1.6, 1, 0>, 0.7 }
    pigment { rgbt <0.4, 0.6, 1, 0.6> }
}
merge {
    box { <-0.5, 0, -0.3>, <0.5, 0.6, 0.3> }
    cylinder { <-0.8, 0.3, 0>, <0.8, 0.3, 0>, 0.25 pigment { rgbf <0.3, 1, 0.4, 0.8> } }
    pigment { rgbf <1, 1, 0.4, 0.8> }
    finish { phong 0.9 phong_size 10 }
    rotate y * 30
    translate <0, 0, -1.8>
}
