// Shape mask scene (see mask.inc): parametric surfaces, a spiral band cut by its box, a torus
// in a sphere that cuts it, and a curved sheet in the default container (from -1 to 1).
// POV-Ray's hits lie within `accuracy` of the surface in u and v: at 0.005 the spiral (15
// radians per unit of v) grows by up to 5 pixels, so it is traced finely here.
#include "mask.inc"
parametric {
  function { u * v * sin(15 * v) }, function { v }, function { u * v * cos(15 * v) }
  <0, 0>, <1, 1>
  contained_by { box { <-1, -1, -1>, <1, 1, 1> } }
  accuracy 0.0002
  precompute 15 x, y, z
  rotate 180 * x scale 1.1 translate <-1.1, 0.5, 0>
}
parametric {
  function { (0.7 + 0.3 * cos(v)) * cos(u) }
  function { 0.3 * sin(v) }
  function { (0.7 + 0.3 * cos(v)) * sin(u) }
  <0, 0>, <2 * pi, 2 * pi>
  contained_by { sphere { <0.2, 0, 0>, 0.95 } }
  rotate <-60, 0, 0> translate <1.1, 0.1, 0>
}
parametric {
  function { 2 * u }, function { 0.5 * v }, function { 0.2 * u * u }
  <-1, -1>, <1, 1>
  translate <0, -1.3, 0>
}
