// SPDX-License-Identifier: MIT
#pragma once
#include "Noise.h"
#include <string_view>
namespace osgPov::scene
{
/// How many parameters POV-Ray's internal function `id` takes (x, y, z first, then its own
/// P0, P1, ...), or -1 when `id` is none we evaluate.
int internalFunctionArity(int id);
/// Its name in functions.inc ("f_sphere"), or "" when `id` is unknown; for messages.
std::string_view internalFunctionName(int id);
/// The value of internal function `id` at args[0 .. arity). Finite or not as POV-Ray's is
/// (no exceptions). Only called with an id whose arity is >= 0.
///
/// f_noise3d (76) is POV-Ray's Noise() with the scene's noise generator: 2 (range corrected)
/// by default, and whatever `global_settings { noise_generator N }` says from the point of the
/// parse where that statement stands on (povray 3.7.0.10 checked: f_noise3d before and after
/// the statement differ). This function knows no scene and evaluates it with generator 2; a
/// caller that knows the scene's generator N can evaluate f_noise_generator (78) with P0 = N.
/// f_noise_generator and the noise-based fractals (29, 58, 59) take their generator as
/// int(P) & 3, where 0 behaves as 1 (POV-Ray's).
double internalFunction(int id, const double* args);
} // namespace osgPov::scene
