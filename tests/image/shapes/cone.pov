// Shape mask scene (see mask.inc): a cone to an apex
#include "mask.inc"
cone { <0, -1.1, 0>, 1.2, <0, 1.1, 0>, 0 rotate 25*z }
