// Shape mask scene (see mask.inc): a blob of three spheres (one scaled), a cylinder and a
// negative sphere that bites into them.
#include "mask.inc"
blob {
    threshold 0.5
    sphere { <-1.1, 0, 0>, 0.9, 1 }
    sphere { <0, 0.2, 0>, 0.7, 1 scale <1.3, 1, 1> }
    sphere { <1.2, -0.1, 0>, 0.8, 1 }
    cylinder { <-1.2, -0.8, 0>, <1.2, -0.8, 0>, 0.5, 1 }
    sphere { <1.9, 0, 0>, 0.6, -1 }
    rotate <-20, 10, 0>
}
