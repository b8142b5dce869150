// Lit polynomial shapes: their normals are the polynomial's gradient. A quartic (the Piriform
// of shapesq.inc, bounded by clipped_by's box), a cubic in an intersection with a sphere, and an
// ellipsoid quadric, each with a highlight.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.2, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 shadowless }
light_source { <6, 3, -4> color rgb 0.4 shadowless }
background { rgb <0.1, 0.1, 0.15> }
// 4x⁴ − 4x³ + y² + z² = 0: a drop along x from 0 to 1
quartic {
    < 4, 0, 0, -4, 0, 0, 0, 0, 0, 0,
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
      0, 0, 0, 0, 0, 1, 0, 0, 0, 0,
      0, 0, 1, 0, 0 >
    clipped_by { box { <-0.1, -1, -1>, <1.1, 1, 1> } }
    pigment { rgb <0.9, 0.4, 0.1> }
    finish { phong 0.8 phong_size 60 }
    scale 1.8 rotate <0, -30, 70> translate <-1.6, -0.5, 0>
}
// The cubic x³ + y − z x ... : y = −x³ + 0.5 z, cut to a sphere
intersection {
    cubic { < 1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
              0, 0, 0, 0, 0, 0, 0, 0, 1, 0 > }
    sphere { 0, 1 }
    pigment { rgb <0.2, 0.7, 0.9> }
    finish { specular 0.6 roughness 0.02 }
    rotate <-20, 30, 0>
    translate 0.2 * x
}
quadric {
    <1, 4, 2>, <0, 0, 0>, <0, 0, 0>, -0.6
    pigment { rgb <0.9, 0.9, 0.5> }
    finish { phong 0.5 }
    rotate 30 * z
    translate <1.8, 0.1, 0.5>
}
