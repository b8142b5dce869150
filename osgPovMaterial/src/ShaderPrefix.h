// SPDX-License-Identifier: MIT
#pragma once

#include <osg/Shader>
#include <osg/ref_ptr>

#include <string>

namespace osgPovMaterial
{

/// A copy of a shader's source whose names start with `prefix` instead of "pov", and whose
/// defines start with the prefix in capitals instead of "POV" ("povS1": povS1Pattern…,
/// POVS1_PATTERN…): GLSL has no templates, so a program that needs the same code twice (a
/// sky's pigment layers) links renamed copies. The same rule as shaders/CMakeLists.txt's
/// normal-pattern copy.
std::string withPrefix(const std::string& source, const std::string& prefix);

/// A define's name under `prefix` ("POV_PATTERN" → "POVS1_PATTERN").
std::string defineWithPrefix(const std::string& define, const std::string& prefix);

/// The noise of fog turbulence: the pattern code's copy under "povF", compiled to nothing
/// unless a fog has turbulence (POVF_PATTERN, POVF_NOISE; createSceneStateSet). Every program
/// that links pov_common.glsl links this too.
osg::ref_ptr<osg::Shader> fogNoiseShader();

} // namespace osgPovMaterial
