// Lit height fields: POV-Ray's smoothed normals (blended from the four vertex normals of a
// cell) on a palette PNG, and the flat normals of each cell's two triangles on a function.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 shadowless }
light_source { <6, 3, -4> color rgb 0.4 shadowless }
background { rgb <0.1, 0.1, 0.15> }
#declare F = finish { phong 0.5 phong_size 30 }
height_field {
    png "plasma3.png"
    smooth
    pigment { rgb <0.9, 0.6, 0.3> } finish { F }
    translate <-0.5, 0, -0.5> scale <2, 0.6, 2> rotate y * 20 translate <-1.1, 0, 0>
}
height_field {
    function 24, 24 { 0.5 + 0.35 * sin(x * 7) * cos(y * 6) }
    water_level 0.3
    pigment { rgb <0.4, 0.7, 0.9> } finish { F }
    translate <-0.5, 0, -0.5> scale <2, 0.8, 2> rotate y * -20 translate <1.1, -0.3, 0>
}
