// Refracting children of unions (interior/crystal.pov's glass in a union with its floor): each
// bends through cubes of its own, centred on it in world space; a child's own interior
// replaces its union's, and a child without one wears the union's.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 1.6, -5> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 8, -6> rgb 1 }
background { rgb <0.25, 0.35, 0.55> }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.2, 0.4, 0.2> } }
box { <-3, 0, 2>, <3, 2.5, 2.2>
  pigment { gradient x color_map { [0 rgb <1, 0.3, 0.2>] [0.5 rgb <0.2, 0.3, 1>]
                                   [1 rgb <1, 0.3, 0.2>] } } }
union {
  box { <-2.2, 0, -0.6>, <2.4, 0.1, 0.9> pigment { checker rgb 1 rgb <0.8, 0.2, 0.2> scale 0.3 } }
  sphere { <-0.9, 1.1, 0>, 1 pigment { rgbf <1, 1, 1, 0.95> }
    finish { phong 0.9 phong_size 80 } interior { ior 1.5 } }
  union {
    sphere { <1.3, 0.8, -0.2>, 0.7 }
    pigment { rgbt <0.6, 1, 0.7, 0.8> }
  }
  interior { ior 1.33 fade_distance 0.5 fade_power 2 fade_color <0.2, 0.6, 0.3> }
  translate x*0.1
}
