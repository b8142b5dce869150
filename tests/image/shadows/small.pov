// Shadow test: the point-light scene at 10^-2: occluders within POV-Ray's 1e-3 tolerance of
// the receiver (the spheres' contact shadows) no longer count.
#declare S = 1e-2;
#include "scaled.inc"
