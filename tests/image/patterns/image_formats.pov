// Image files beside PNG: a GIF with a transparent index, a run-length Targa with alpha, a
// palette Targa and a binary PPM as image maps (each decoded from sRGB, as POV-Ray 3.7 does
// without a gAMA chunk); a palette GIF as a height field (its indices × 256) and Fractint's
// POT heights (advanced/mtmand.pov's mtmand.pot, from POV-Ray's include folder).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-4, 8, -6> rgb 1 }
background { rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } }
box { <-2.6, 0, 0>, <-1.2, 1.4, 0.1>
  pigment { image_map { gif "image_formats.gif" } scale 1.4 translate -2.6 * x } }
box { <-1, 0, 0>, <0.4, 1.4, 0.1>
  pigment { image_map { tga "image_formats.tga" } scale 1.4 translate -x } }
box { <0.6, 0, 0>, <2, 1.4, 0.1>
  pigment { image_map { tga "image_formats_mapped.tga" interpolate 2 } scale 1.4 translate 0.6 * x } }
sphere { <2.6, 0.6, -0.6>, 0.6 pigment { image_map { ppm "image_formats.ppm" map_type 1 } } }
height_field { gif "image_formats.gif" smooth
  pigment { rgb <0.9, 0.6, 0.3> } scale <1.6, 0.5, 1.2> translate <-2.2, 0, -2> }
height_field { pot "mtmand.pot"
  pigment { rgb <0.4, 0.8, 0.5> } scale <1.8, 0.6, 1.4> translate <0.2, 0, -2.3> }
