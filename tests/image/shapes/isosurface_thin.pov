// Shape mask scene (see mask.inc): a closed isosurface in a thin box container, its surface
// closer to the container's bottom than a cell of a grid of cubes (advanced/benchmark's floor):
// a heightfield-like slab 0.02 to 0.1 thick, seen from above at a grazing angle.
#include "mask.inc"
isosurface {
    function { y - 0.06 - 0.04 * sin(4 * x) * sin(3 * z) }
    contained_by { box { <-2, 0, -1.5>, <2, 0.2, 1.5> } }
    max_gradient 1.2
    rotate y*20 translate <0, -0.5, 0>
}
