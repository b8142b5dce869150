// Shape mask scene (see mask.inc): a mesh of flat and smooth triangles, one with its own
// texture, and a degenerate one that POV-Ray drops
#include "mask.inc"
#declare T = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
mesh {
    triangle { <-1.5, -1, -0.5>, <1.4, -1.1, -0.2>, <0, 1.3, 0> }
    triangle { <1.4, -1.1, -0.2>, <0.3, -0.6, 1.2>, <0, 1.3, 0> texture { T } }
    smooth_triangle { <-1.5, -1, -0.5>, <-1, 0, -1>, <0.3, -0.6, 1.2>, <0, -1, 0>, <0, 1.3, 0>, <0, 1, 0> }
    triangle { <-1.9, 0.8, 0>, <-1.2, 1.1, 0>, <-1.6, 1.6, 0> }
    triangle { <1, 1, 0>, <1.5, 1, 0>, <2, 1, 0> }
    inside_vector y
    rotate <10, 25, 0>
}
