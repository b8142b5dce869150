// Shape mask scene (see mask.inc): a polygon with a hole and a tilted star (a loop that
// crosses itself: even-odd leaves its centre empty).
#include "mask.inc"
polygon { 10, <-0.8, -0.8>, <0.8, -0.8>, <0.8, 0.8>, <-0.8, 0.8>, <-0.8, -0.8>,
          <-0.3, -0.4>, <0.4, -0.3>, <0.3, 0.4>, <-0.4, 0.3>, <-0.3, -0.4>
          rotate <-30, 20, 0> translate -1.1 * x }
polygon { 6, <0, 0.9>, <0.53, -0.73>, <-0.86, 0.28>, <0.86, 0.28>, <-0.53, -0.73>, <0, 0.9>
          rotate <40, -30, 0> translate 1.1 * x }
