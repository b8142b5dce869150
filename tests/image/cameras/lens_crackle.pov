// A camera's lens `normal` of a value pattern: the slope of crackle at four points `accuracy`
// apart around each ray's lens coordinates, scaled (camera/normal.pov uses crackle too).
#declare Floor_Reflection = 0.25;
#include "room.inc"
camera {
    location <0.5, 1.5, 0.3>
    right x * 4 / 3
    look_at <0, 1, 5>
    angle 70
    normal { crackle 0.1 scale 0.2 }
}
