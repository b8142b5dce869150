// Shadow test: the point-light scene 10^6 times larger (coordinates up to 10^7).
#declare S = 1e6;
#include "scaled.inc"
