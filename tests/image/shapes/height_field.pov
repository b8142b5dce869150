// Shape mask scene (see mask.inc): height fields from a palette PNG of povray-includes (its
// indices are the heights), smoothed, and from a function cut at a water level, seen from the
// side so that their profiles make the silhouette.
#include "mask.inc"
height_field {
    png "plasma3.png"
    smooth
    translate <-0.5, 0, -0.5>
    scale <1.8, 0.8, 1.8>
    rotate <-8, 30, 0>
    translate <-1.1, -0.1, 0>
}
height_field {
    function 40, 30 { 0.5 + 0.4 * sin(x * 9) * cos(y * 5) }
    water_level 0.35
    translate <-0.5, 0, -0.5>
    scale <2, 1, 1.6>
    rotate <-12, -25, 0>
    translate <1.2, -0.7, 0>
}
