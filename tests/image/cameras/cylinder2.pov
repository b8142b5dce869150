// A cylinder 2 camera: 150 degrees around the right axis.
#include "room.inc"
camera {
    cylinder 2 angle 150
    location <0.5, 1.5, 0.3>
    right x * 4 / 3
    look_at <0, 1, 5>
}
