// Shape mask scene (see mask.inc): a torus written as a quartic, R = 1.2, r = 0.35:
// (x² + y² + z² + R² − r²)² − 4R²(x² + z²), expanded into POV-Ray's 35 coefficients.
#include "mask.inc"
#declare R2 = 1.2 * 1.2;
#declare K = R2 - 0.35 * 0.35;
quartic {
    < 1, 0, 0, 0, 2, 0, 0, 2, 0, 2 * K - 4 * R2,
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
      1, 0, 0, 2, 0, 2 * K, 0, 0, 0, 0,
      1, 0, 2 * K - 4 * R2, 0, K * K >
    rotate <-60, 0, 20>
}
