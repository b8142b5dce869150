// SPDX-License-Identifier: MIT
#pragma once

// A function pattern (`pigment { function { ... } }`) as GLSL: the user function and those it
// calls, translated from the scene's stack code into expressions, so the pattern is evaluated
// per pixel as POV-Ray evaluates it per ray. Knows the scene model, not OSG.

#include "scene/Function.h"
#include "scene/Texture.h"

#include <string>
#include <vector>

namespace osgPov::builder
{

struct FunctionShader
{
    /// GLSL 1.20 that defines `float povFunctionPattern(vec3 p)`: the pattern's raw value at
    /// pattern-space point p (above 1: its fraction, as POV-Ray takes it). Names start with
    /// "pov", so that the node kit can rename the whole of it with the pattern's code.
    std::string source;
    /// The patterned pigments it reads (`function { pigment { P } }` and `function { pattern
    /// { P } }` callees): callee i is the pattern code's copy "povC<i>", evaluated at the
    /// callee's arguments taken into its pattern space by its own povC<i>PatternMatrix.
    std::vector<const scene::PigmentPattern*> patterns;
    /// Non-empty when some part has no GLSL form here (then `source` is empty): what it is.
    std::string unsupported;
    /// It calls functions.inc's noise functions, which read the pattern code's noise tables.
    bool readsNoise = false;
};

/// The GLSL of a function pattern's code.
FunctionShader functionShader(const scene::FunctionCode& function);

/// `pigment_pattern { P }` as a function pattern: P's grey at the point (P's pattern the one
/// callee; a solid P, its colour's grey). Not wrapped above 1, as POV-Ray does not.
FunctionShader pigmentPatternShader(const scene::Pigment& pigment);

} // namespace osgPov::builder
