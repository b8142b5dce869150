// Shadow test: the point-light scene at 10^-4, smaller than POV-Ray's 1e-3 shadow tolerance:
// POV-Ray shows no shadow at all, and neither may osgPov.
#declare S = 1e-4;
#include "scaled.inc"
