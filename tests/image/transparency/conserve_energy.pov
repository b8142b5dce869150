// Transparency test: conserve_energy. A see-through sphere and box that reflect, over a
// checkered floor: with conserve_energy what shows through them is dimmed per channel by
// 1 − their reflectivity (a coloured one on the sphere, a variable one on the box); a third
// surface without it keeps all that shows through.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -5.5> look_at <0, 0.7, 0> angle 55 }
light_source { <-5, 8, -6> rgb 1 }
background { rgb <0.25, 0.35, 0.55> }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.2, 0.4, 0.2> } }
sphere { <-1.2, 1, 0.3>, 1
  pigment { rgbf <1, 0.9, 0.8, 0.8> }
  finish { reflection rgb <0.5, 0.3, 0.1> conserve_energy phong 0.5 } }
box { <-0.5, 0, -0.5>, <0.5, 1.4, 0.5> rotate y * 30 translate <1.3, 0, 0.4>
  pigment { rgbt <0.6, 0.8, 1, 0.7> }
  finish { reflection { 0.4, 0.9 falloff 2 } conserve_energy } }
sphere { <0.1, 0.45, -1.6>, 0.45
  pigment { rgbt <1, 1, 1, 0.6> }
  finish { reflection 0.5 } }
