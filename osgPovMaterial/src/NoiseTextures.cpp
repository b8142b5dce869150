// SPDX-License-Identifier: MIT
#include "NoiseTextures.h"

#include "scene/Noise.h"

#include <osg/Image>
#include <osg/Uniform>

namespace osgPovMaterial
{

namespace
{

/// A texel-exact lookup table: no filtering, no mipmaps, no resizing to a power of two.
osg::ref_ptr<osg::Texture1D> lookupTexture(osg::Image* image)
{
    osg::ref_ptr<osg::Texture1D> texture = new osg::Texture1D(image);
    texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    texture->setResizeNonPowerOfTwoHint(false);
    texture->setUseHardwareMipMapGeneration(false);
    return texture;
}

osg::ref_ptr<osg::Texture1D> hashTexture()
{
    const auto& hash = osgPov::scene::noiseHashTable();
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(static_cast<int>(hash.size()), 1, 1, GL_RED, GL_FLOAT);
    image->setInternalTextureFormat(GL_R32F);
    auto* texels = reinterpret_cast<float*>(image->data());
    for (std::size_t i = 0; i < hash.size(); ++i)
    {
        texels[i] = static_cast<float>(hash[i]); // at most 4095: exact in a float
    }
    return lookupTexture(image.get());
}

osg::ref_ptr<osg::Texture1D> valuesTexture()
{
    const auto& values = osgPov::scene::noiseValueTable();
    const int n = static_cast<int>(values.size());
    const auto value = [&](int k) { return k < n ? static_cast<float>(values[k]) : 0.0f; };
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(n, 1, 1, GL_RGBA, GL_FLOAT);
    image->setInternalTextureFormat(GL_RGBA32F_ARB);
    auto* texels = reinterpret_cast<float*>(image->data());
    for (int k = 0; k < n; ++k)
    {
        texels[4 * k + 0] = 0.5f * value(k);
        texels[4 * k + 1] = value(k + 1);
        texels[4 * k + 2] = value(k + 2);
        texels[4 * k + 3] = value(k + 3);
    }
    return lookupTexture(image.get());
}

/// crackle's cell points: texel s holds the point's offset in its cell for a cell whose hash
/// is s (scene::patternRandomTable entries s, s + 1, s + 2); then generator 3's tables: texel
/// 4096 + k holds Perlin gradient k (rgb) and permutation value k (a).
osg::ref_ptr<osg::Texture1D> crackleTexture()
{
    const auto& random = osgPov::scene::patternRandomTable();
    const int cells = 4096;
    const int perlin = static_cast<int>(osgPov::scene::perlinTableSize());
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(cells + perlin, 1, 1, GL_RGBA, GL_FLOAT);
    image->setInternalTextureFormat(GL_RGBA32F_ARB);
    auto* texels = reinterpret_cast<float*>(image->data());
    for (int s = 0; s < cells; ++s)
    {
        for (int c = 0; c < 3; ++c)
        {
            texels[4 * s + c] = static_cast<float>(random[s + c]);
        }
        texels[4 * s + 3] = 0.0f;
    }
    for (int k = 0; k < perlin; ++k)
    {
        const glm::dvec3 g = osgPov::scene::perlinGradient(static_cast<std::size_t>(k));
        float* t = texels + 4 * (cells + k);
        t[0] = static_cast<float>(g.x);
        t[1] = static_cast<float>(g.y);
        t[2] = static_cast<float>(g.z);
        t[3] = static_cast<float>(osgPov::scene::perlinPermutation(static_cast<std::size_t>(k)));
    }
    return lookupTexture(image.get());
}

} // namespace

void NoiseTextures::bind(osg::StateSet& ss, const std::string& prefix)
{
    if (!_hash)
    {
        _hash = hashTexture();
        _values = valuesTexture();
        _crackle = crackleTexture();
    }
    // Bound as attributes only: the shader samples them, fixed-function texturing stays off.
    ss.setTextureAttribute(hashUnit, _hash.get(), osg::StateAttribute::ON);
    ss.setTextureAttribute(valuesUnit, _values.get(), osg::StateAttribute::ON);
    ss.setTextureAttribute(crackleUnit, _crackle.get(), osg::StateAttribute::ON);
    ss.addUniform(new osg::Uniform((prefix + "NoiseHash").c_str(), static_cast<int>(hashUnit)));
    ss.addUniform(new osg::Uniform((prefix + "NoiseValues").c_str(), static_cast<int>(valuesUnit)));
    ss.addUniform(
        new osg::Uniform((prefix + "CrackleCells").c_str(), static_cast<int>(crackleUnit)));
}

} // namespace osgPovMaterial
