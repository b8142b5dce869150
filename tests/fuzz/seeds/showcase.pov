// osgPov showcase: what the foundation renders, side by side with POV-Ray.
// Spheres, a box and a plane; ambient, diffuse, brilliance, phong, specular and metallic
// finishes; two coloured point lights. Lights sit near the camera so that the shadows POV-Ray
// casts (osgPov's shadows come with issue #6) fall mostly behind the objects.
#version 3.7;

global_settings { assumed_gamma 1.0 }

#declare Ratio = image_width / image_height;
#declare Shiny = finish { ambient 0.08 diffuse 0.7 phong 0.8 phong_size 60 }

camera {
  location <0, 2.2, -7>
  look_at  <0, 0.8, 0>
  right    x * Ratio
  angle    52
}

light_source { <-1.5, 4, -10> color rgb <1, 0.95, 0.9> }
light_source { < 3, 2.5, -9> color rgb <0.25, 0.3, 0.45> }

background { color rgb <0.12, 0.16, 0.24> }

plane { y, 0
  pigment { color rgb <0.55, 0.5, 0.45> }
  finish  { ambient 0.1 diffuse 0.8 }
}

sphere { <-1.8, 1, 0>, 1
  pigment { color rgb <0.9, 0.2, 0.15> }
  finish  { Shiny }
}

sphere { <0.4, 0.75, -1.2>, 0.75
  pigment { color rgb <0.2, 0.55, 0.9> }
  finish  { ambient 0.05 diffuse 0.6 specular 0.7 roughness 0.02 brilliance 1.5 }
}

sphere { <2.1, 0.9, 0.6>, 0.9
  pigment { color rgb <0.95, 0.75, 0.3> }
  finish  { ambient 0.05 diffuse 0.4 phong 0.9 phong_size 30 metallic }
}

box { <-0.6, 0, 0.8>, <0.6, 1.6, 2.0>
  rotate y * 25
  pigment { color rgb <0.35, 0.8, 0.4> }
  finish  { ambient 0.1 diffuse 0.6 specular 0.3 }
}
