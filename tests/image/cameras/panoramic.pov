// A panoramic camera: 180 degrees across, the poles at the top and bottom.
#include "room.inc"
camera {
    panoramic
    location <0.5, 1.5, 0.3>
    right x * 4 / 3
    look_at <0, 1, 5>
}
