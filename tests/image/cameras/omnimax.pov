// An omnimax camera (its dome's fixed projection; no angle).
#include "room.inc"
camera {
    omnimax
    location <0.5, 1.5, 0.3>
    right x * 4 / 3
    look_at <0, 1, 5>
}
