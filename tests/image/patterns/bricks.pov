// Pattern test: brick (mortar and brick entries, brick_size, mortar) and hexagon (three entries)
// on walls and a floor; a union wears one patterned texture, moved with it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 1, 0> right x*4/3 angle 55 }
light_source { <-3, 7, -6> color rgb 1 }
plane { y, 0 pigment { hexagon rgb <0.8, 0.2, 0.2>, rgb <0.9, 0.9, 0.85>, rgb <0.2, 0.3, 0.6> scale 0.5 }
        finish { ambient 0.25 diffuse 0.6 } }
box   { <-3, 0, 1>, <3, 3, 1.5> pigment { brick rgb 0.8, rgb <0.6, 0.25, 0.15> scale 0.1 }
        finish { ambient 0.25 diffuse 0.6 } }
union { sphere { <-1.5, 0.8, -0.5>, 0.8 } box { <0.8, 0, -1.2>, <2.2, 1.4, 0.2> }
        pigment { brick rgb <0.95, 0.95, 0.9>, rgb <0.3, 0.5, 0.3> brick_size <1, 0.5, 0.7>
                  mortar 0.1 scale 0.5 }
        rotate y*15 translate <0, 0.1, 0> }
