// Pattern test: image maps. A floor of a planar map, bilinear and scaled; a sphere of the
// spherical map; a cylinder of the cylindrical map `once` (clear above and below); a torus of
// the torus map, normalised-distance interpolation; a box of a picture with alpha over
// transmit all (no_shadow: shadows of patterned see-through casters take one colour); a sphere
// whose pigment is a function of an image's channel; a sky of the spherical map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -7> look_at <0, 1.2, 0> right x*4/3 angle 62 }
light_source { <-4, 8, -6> color rgb 1 }
sky_sphere { pigment { image_map { png "image_rgb.png" map_type 1 interpolate 2 } } }
plane { y, 0
  pigment { image_map { png "image_rgb.png" interpolate 2 } rotate x*90 scale 3 translate -x }
  finish { ambient 0.15 diffuse 0.8 } }
sphere { <-2.4, 1, 0.5>, 1
  pigment { image_map { png "image_rgb.png" map_type 1 } rotate y*40 }
  finish { phong 0.4 } }
cylinder { <0, 0, 0>, <0, 2, 0>, 0.9
  pigment { image_map { png "image_rgb.png" map_type 2 once } scale <1, 1.6, 1> translate 0.2*y }
  translate <0, 0, 0.3> }
torus { 0.8, 0.25 pigment { image_map { png "image_rgb.png" map_type 5 interpolate 4 } }
        rotate x*-60 translate <2.3, 1.4, 0> }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5>
  pigment { image_map { png "image_alpha.png" transmit all 0.2 } translate <-0.5, 0, 0> }
  no_shadow translate <1.5, 0, -1.8> }
#declare Picture = function { pigment { image_map { png "image_rgb.png" interpolate 2 } } }
sphere { <2.4, 0.45, -1.2>, 0.45
  pigment { function { Picture(x, y, z).green } color_map { [0 rgb <0.1, 0.1, 0.5>] [1 rgb <1, 0.9, 0.2>] }
            scale 0.9 } }
