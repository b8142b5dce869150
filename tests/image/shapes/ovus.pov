// Shape mask scene (see mask.inc): ovus with the top sphere smaller than the bottom one, larger
// (the lemon then wider than the bottom sphere), far larger, and tiny (a pointed egg); one cut
// by a box, which needs its inside.
#include "mask.inc"
ovus { 1.0, 0.65 scale 0.4 rotate <0, 0, 25> translate <-1.7, -0.4, 0> }
ovus { 0.35, 0.55 rotate <-60, 0, 0> translate <-0.6, 0.5, 0> }
ovus { 0.3, 0.55 rotate <0, 0, -100> translate <0.6, 0.6, 0> }
ovus { 0.45, 0.08 rotate <0, 0, 160> translate <1.7, 0.1, 0> }
difference {
    ovus { 0.5, 0.3 rotate <30, 0, 20> }
    box { <-1, 0.3, -1>, <0, 2, 1> }
    translate <0.1, -0.9, 0>
}
