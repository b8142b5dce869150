// A perspective camera with a lens `normal`: POV-Ray tilts each ray's unit direction as a
// surface's normal, by the pattern at the ray's lens coordinates <x0, y0, 0> (here −0.5 .. 0.5
// across the image). Waves have their own formula; crackle's tilt is its value's slope.
#declare Floor_Reflection = 0.25;
#include "room.inc"
camera {
    location <0.5, 1.5, 0.3>
    right x * 4 / 3
    look_at <0, 1, 5>
    angle 70
    normal { waves 0.2 frequency 6 phase 0.3 }
}
