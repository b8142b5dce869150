// SPDX-License-Identifier: MIT
// MaterialLibrary::addMediaShadows: the media containers that shadow rays cross, as the
// uniforms of pov_light.glsl's povMediaShadow. Each container lists its solids (world → the
// solid's own coordinates, its sphere or box) and the constant extinction of its media.
#include <osgPovMaterial/MaterialLibrary>

#include <osg/Matrixd>

#include <string>

namespace osgPovMaterial
{

unsigned MaterialLibrary::addMediaShadows(osg::StateSet& scene,
                                          const std::vector<MediaShadowParams>& containers)
{
    std::vector<const MediaShadowParams*> kept;
    unsigned solids = 0;
    for (const MediaShadowParams& c : containers)
    {
        if (kept.size() == maxMediaShadows || c.solids.empty() ||
            c.solids.size() > MediaVolumeParams::maxSolids ||
            solids + c.solids.size() > maxMediaShadowSolids ||
            c.combine == MediaVolumeParams::Combine::Everywhere)
        {
            break; // the first ones are kept
        }
        kept.push_back(&c);
        solids += static_cast<unsigned>(c.solids.size());
    }
    if (kept.empty())
    {
        return 0;
    }
    const unsigned n = static_cast<unsigned>(kept.size());
    scene.setDefine("POV_MEDIA_SHADOWS", std::to_string(n));
    scene.setDefine("POV_MEDIA_SHADOW_SOLIDS", std::to_string(solids));
    // Per container: the extinction and how its solids combine (0 merge, 1 intersection,
    // 2 difference); its first solid and their count.
    osg::ref_ptr<osg::Uniform> volume =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povMediaShadowVolume", n);
    osg::ref_ptr<osg::Uniform> parts =
        new osg::Uniform(osg::Uniform::FLOAT_VEC2, "povMediaShadowParts", n);
    // Per solid: three rows of world → own coordinates, then its sphere (centre, radius) or its
    // box's minimum corner, and the box's maximum corner (w: 1 box, 0 sphere).
    osg::ref_ptr<osg::Uniform> rows =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povMediaShadowToLocal", 3 * solids);
    osg::ref_ptr<osg::Uniform> shapes =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povMediaShadowShape", 2 * solids);
    unsigned s = 0;
    for (unsigned i = 0; i < n; ++i)
    {
        const MediaShadowParams& c = *kept[i];
        const float combine = c.combine == MediaVolumeParams::Combine::Intersection ? 1.0f
                              : c.combine == MediaVolumeParams::Combine::Difference ? 2.0f
                                                                                    : 0.0f;
        volume->setElement(i, osg::Vec4(c.extinction, combine));
        parts->setElement(i, osg::Vec2(float(s), float(c.solids.size())));
        for (const MediaSolid& solid : c.solids)
        {
            // OSG multiplies row vectors: own coordinate j is Σ_k p_k · M(k, j).
            const osg::Matrixd toLocal = osg::Matrixd::inverse(solid.toWorld);
            for (unsigned j = 0; j < 3; ++j)
            {
                rows->setElement(3 * s + j, osg::Vec4(float(toLocal(0, j)), float(toLocal(1, j)),
                                                      float(toLocal(2, j)), float(toLocal(3, j))));
            }
            const bool box = solid.shape == MediaSolid::Shape::Box;
            shapes->setElement(2 * s, box ? osg::Vec4(solid.boxMin, 0.0f)
                                          : osg::Vec4(solid.centre, solid.radius));
            shapes->setElement(2 * s + 1, osg::Vec4(solid.boxMax, box ? 1.0f : 0.0f));
            ++s;
        }
    }
    for (osg::Uniform* u : {volume.get(), parts.get(), rows.get(), shapes.get()})
    {
        scene.removeUniform(u->getName());
        scene.addUniform(u);
    }
    return n;
}

} // namespace osgPovMaterial
