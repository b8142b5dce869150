// A fisheye of 270 degrees: the whole room but the back, in a circle.
#declare Floor_Reflection = 0.25; // the mirror a cube shows from the eye's image in it
#include "room.inc"
camera {
    fisheye angle 270
    location <0.5, 1.5, 0.3>
    right x * 4 / 3
    look_at <0, 1, 5>
}
