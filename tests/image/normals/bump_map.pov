// bump_map (textures/normals/bumpmap.pov, normal.pov, advanced/mtmand.pov): POV-Ray's three
// heights at the point's pixel and one pixel left and right on the next row, the normal of
// their triangle laid in the surface normal's frame. The heights are bump_size × the colours'
// grey, or with use_index a palette file's indices (checked with povray).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -7> look_at <0, 0.3, 0> angle 50 }
light_source { <-4, 6, -6> rgb 1 }
light_source { <5, 2, -3> rgb 0.3 shadowless }
box { <-2.6, -0.6, 0>, <-0.9, 1.1, 0.2> pigment { rgb 0.8 }
  normal { bump_map { png "bump_palette.png" bump_size 0.2 use_index } scale 1.7 translate <-2.6, -0.6, 0> }
  finish { phong 0.6 phong_size 30 } }
box { <-0.8, -0.6, 0>, <0.9, 1.1, 0.2> pigment { rgb <0.9, 0.7, 0.5> }
  normal { bump_map { png "bump_palette.png" bump_size 4 interpolate 2 }
           scale 1.7 translate <-0.8, -0.6, 0> }
  finish { phong 0.6 phong_size 30 } }
sphere { <1.9, 0.3, 0>, 0.9 pigment { rgb <0.5, 0.7, 0.9> }
  normal { bump_map { png "bump_rgb.png" map_type 1 bump_size 3 interpolate 4 } }
  finish { phong 0.8 phong_size 60 } }
