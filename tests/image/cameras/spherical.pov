// A spherical camera: all around, 160 degrees up and down.
#include "room.inc"
camera {
    spherical angle 360, 160
    location <0.5, 1.5, 0.3>
    right x * 4 / 3
    look_at <0, 1, 5>
}
