// Pattern test: a palette picture's own filter and transmit per entry (image_palette.png, 4 × 2,
// entry 0 clear by its tRNS chunk). A slide lit from behind casts its entries' colours on the
// floor; the left one assigns entries one by one after `transmit all` (which on a palette sets
// each entry, its alpha too), the right one filters and interpolates.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.4, -6.5> look_at <0, 0.9, 0> right x*4/3 angle 55 }
light_source { <0, 4.5, 2.5> color rgb 1.4 }
light_source { <-3, 6, -6> color rgb 0.3 shadowless }
plane { y, 0 pigment { rgb 0.9 } }
plane { z, 4 pigment { checker rgb 0.7 rgb 0.4 } }
box { <0, 0, 0>, <1, 1, 0.02>
  pigment { image_map { png "image_palette.png" transmit all 0.2 transmit 1, 0.9 transmit 4, 0.6 } }
  finish { ambient 0.3 diffuse 0.6 }
  scale <2, 1.4, 1> rotate x*-30 translate <-2.3, 0.9, 0> }
box { <0, 0, 0>, <1, 1, 0.02>
  pigment { image_map { png "image_palette.png" filter 2, 0.8 filter 3, 0.5 transmit 3, 0.3 transmit 4, 0.9 interpolate 2 } }
  finish { ambient 0.3 diffuse 0.6 }
  scale <2, 1.4, 1> rotate x*-30 translate <0.3, 0.9, 0> }
