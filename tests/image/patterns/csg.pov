// Pattern test: patterns on CSG. A difference wears its texture (the cut faces too) and is
// moved after it; an intersection's child has its own pattern; a declared CSG is placed twice,
// its pattern moving with each copy; a union's children wear the union's pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.7, 0> right x*4/3 angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } finish { ambient 0.3 diffuse 0.6 } }
difference {
  box { <-1, 0, -1>, <1, 2, 1> }
  sphere { <0.6, 1.6, -0.6>, 0.9 }
  pigment { checker rgb <0.9, 0.3, 0.2>, rgb <1, 0.9, 0.7> scale 0.4 }
  rotate y*25 translate <-2.2, 0, 0.5>
}
intersection {
  sphere { 0, 1 pigment { gradient y color_map { [0 rgb <0.1, 0.2, 0.7>] [1 rgb <0.9, 1, 1>] }
                          scale 0.5 } }
  box { <-0.8, -2, -2>, <2, 2, 2> }
  pigment { rgb <0.9, 0.6, 0.1> }
  scale 1.2 translate <0, 1.2, -0.3>
}
#declare Ring = difference {
  cylinder { <0, 0, 0>, <0, 0.5, 0>, 0.7 }
  cylinder { <0, -1, 0>, <0, 1, 0>, 0.4 }
  pigment { radial frequency 6 color_map { [0 rgb <0.2, 0.6, 0.3>] [0.5 rgb 1] [1 rgb <0.2, 0.6, 0.3>] } }
}
object { Ring translate <2.2, 0, -0.8> }
object { Ring rotate x*-60 translate <2.2, 1.4, 1> }
union {
  sphere { <-0.8, 0.3, -2.3>, 0.3 } sphere { <0.4, 0.3, -2.5>, 0.3 }
  pigment { onion color_map { [0 rgb <0.4, 0, 0.5>] [1 rgb <1, 0.8, 0.2>] } scale 0.2 }
  translate x*0.2
}
