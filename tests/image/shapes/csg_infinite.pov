// Shape mask scene (see mask.inc): CSG whose leaves are infinite, closed only by each other:
// a hexagonal pyramid of planes (POV-Ray bounds it by infinity), a half pipe cut from two
// infinite quadric cylinders by three planes, and a box less a quadric cylinder.
#include "mask.inc"
intersection {
    #for (I, 0, 5)
        plane { x, 0 rotate z * 30 translate x * 0.5 rotate y * 60 * I }
    #end
    plane { y, 0 inverse }
    rotate <-20, 15, 0>
    translate <-1.5, -0.6, 0>
}
intersection {
    quadric { <0, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 scale <1, 0.6, 0.6> }
    quadric { <0, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 scale <1, 0.45, 0.45> inverse }
    plane { y, 0 inverse }
    plane { x, -0.7 inverse }
    plane { x, 0.7 }
    rotate <0, 65, 10>
    translate <0.1, 0.3, 0>
}
difference {
    box { <-0.4, -0.4, -0.4>, <0.4, 0.4, 0.4> }
    quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.0625 }
    rotate <-70, 10, 0>
    translate <1.5, -0.5, 0>
}
