// pigment_pattern { PIGMENT } (textures/patterns/pigment_pattern.pov, advanced/wallstucco.pov):
// the grey of a whole pigment is the value of a pattern, in pigments and normals. The inner
// pigment lies in the outer pattern's space with its own transforms; the outer colour map,
// frequency and turbulence shape its grey; a normal's slope is taken from it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.6, 0> angle 45 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <8, 6, -3> rgb 0.4 shadowless }
#declare Spots = pigment { leopard color_map { [0 rgb <0.2, 0.3, 0.8>] [1 rgb <1, 0.9, 0.2>] } sine_wave scale 0.12 }
#declare Waves = pigment { wrinkles color_map { [0 rgb <1, 0.5, 0>] [0.5 rgb 1] [1 rgb 1] } }
#declare Mixed = pigment { bozo pigment_map { [0 Spots] [1 Waves] } triangle_wave scale 0.9 }
// The mixed pigment's grey through an orange map, and its slope as a normal.
sphere { <-2.2, 1, 0>, 1
  pigment { pigment_pattern { Mixed } color_map { [0 rgb <0.3, 0.05, 0>] [1 rgb <1, 0.6, 0.2>] } }
  normal { pigment_pattern { Mixed } 4 }
  finish { phong 0.6 phong_size 30 }
}
// A checker's grey with turbulence and frequency; a gradient normal from a pigment's grey.
sphere { <0, 1, 0>, 1
  pigment { pigment_pattern { checker rgb 0.2, rgb 0.9 scale 0.4 rotate y*30 } turbulence 0.3
            frequency 2 color_map { [0 rgb <0.1, 0.4, 0.1>] [1 rgb <0.9, 1, 0.6>] } }
  normal { pigment_pattern { gradient y color_map { [0 rgb 0] [1 rgb 1] } scale 0.3 } 1.5 }
}
// A function of a pigment_pattern pigment (as wallstucco's height field reads one).
#declare Grey = function { pigment { pigment_pattern { onion scale 0.35 } color_map { [0 rgb 0] [1 rgb 1] } } }
sphere { <2.2, 1, 0>, 1
  pigment { function { Grey(x, y, z).red * 0.7 + 0.2 * y } color_map { [0 rgb <0.5, 0.1, 0.5>] [1 rgb <0.9, 0.9, 1>] } }
  normal { function { Grey(x, y, z).red } 0.8 }
}
plane { y, 0 pigment { pigment_pattern { Spots scale 4 } color_map { [0 rgb 0.3] [1 rgb 0.8] } } }
