// An ultra_wide_angle camera of 200 degrees.
#include "room.inc"
camera {
    ultra_wide_angle angle 200
    location <0.5, 1.5, 0.3>
    right x * 4 / 3
    look_at <0, 1, 5>
}
