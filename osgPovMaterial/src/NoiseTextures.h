// SPDX-License-Identifier: MIT
#pragma once

#include <osg/StateSet>
#include <osg/Texture1D>
#include <osg/ref_ptr>

#include <string>

namespace osgPovMaterial
{

/// POV-Ray's noise tables as 1-D float textures for shaders/pov_pattern.frag's povNoise:
/// the hash permutation (8192 texels) and, per table entry k, (value[k] / 2, value[k + 1],
/// value[k + 2], value[k + 3]); and for crackle, per hash value s, the offset of a cell's point
/// in its cell (pattern random entries s, s + 1, s + 2). Made once per library and shared by
/// every StateSet that reads noise.
class NoiseTextures
{
public:
    /// Texture units, clear of the shadow atlases (6 and 7).
    static constexpr unsigned hashUnit = 4;
    static constexpr unsigned valuesUnit = 5;
    static constexpr unsigned crackleUnit = 8;

    /// Binds the textures and their sampler uniforms (PREFIX + "NoiseHash", "NoiseValues",
    /// "CrackleCells": "pov" for the pigment's pattern code, "povN" for the normal's) on `ss`.
    void bind(osg::StateSet& ss, const std::string& prefix);

private:
    osg::ref_ptr<osg::Texture1D> _hash;
    osg::ref_ptr<osg::Texture1D> _values;
    osg::ref_ptr<osg::Texture1D> _crackle;
};

} // namespace osgPovMaterial
