// A cylinder 1 camera: 240 degrees around the up axis.
#include "room.inc"
camera {
    cylinder 1 angle 240
    location <0.5, 1.5, 0.3>
    right x * 4 / 3
    look_at <0, 1, 5>
}
