// SPDX-License-Identifier: MIT
// SceneBuilder's media: an object's `interior { media {...} }` as an osgPovMaterial media
// volume, for the containers it can cast rays through (a sphere or a box, under any transform).
#include "SceneBuilder.h"

#include "Convert.h"

#include <osgShadowExt/ShadowAtlas>

#include <osg/Program>

#include <algorithm>

namespace osgPov::builder
{

namespace
{

/// The container's shape in the node kit's terms; false for shapes media are not drawn in.
bool containerShape(const scene::Shape& shape, osgPovMaterial::MediaVolumeParams& volume)
{
    using Shape = osgPovMaterial::MediaVolumeParams::Shape;
    if (const auto* sphere = std::get_if<scene::Sphere>(&shape))
    {
        volume.shape = Shape::Sphere;
        volume.centre = toOsg(sphere->center);
        volume.radius = static_cast<float>(sphere->radius);
        return true;
    }
    if (const auto* box = std::get_if<scene::Box>(&shape))
    {
        volume.shape = Shape::Box;
        volume.boxMin = toOsg(glm::min(box->corner1, box->corner2));
        volume.boxMax = toOsg(glm::max(box->corner1, box->corner2));
        return true;
    }
    return false;
}

} // namespace

bool SceneBuilder::drawsMedia(const scene::Object& object)
{
    osgPovMaterial::MediaVolumeParams unused;
    return !object.noImage && containerShape(object.shape, unused);
}

osg::ref_ptr<osg::Node>
SceneBuilder::createMediaVolume(const scene::Object& object, const scene::Interior& interior,
                                const std::vector<scene::LightSource>& lights, bool shadowed)
{
    osgPovMaterial::MediaVolumeParams volume;
    if (!drawsMedia(object) || !containerShape(object.shape, volume))
    {
        return nullptr;
    }
    volume.toWorld = toOsg(object.transform.matrix);
    const bool dims =
        std::any_of(interior.media.begin(), interior.media.end(),
                    [](const scene::Media& m)
                    { return m.absorption != glm::dvec3(0.0) || m.scattering != glm::dvec3(0.0); });
    if (dims && shadowed && !object.noShadow)
    {
        // POV-Ray's shadow rays that cross the container lose what its media take out.
        warnNotRendered("light dimmed by the media it crosses (shadow rays through media)",
                        object.loc);
    }
    return createMediaNode(volume, interior.media, lights, shadowed, object.loc);
}

osg::ref_ptr<osg::Node>
SceneBuilder::createAtmosphere(const std::vector<scene::Media>& media,
                               const std::vector<scene::LightSource>& lights, bool shadowed,
                               const scene::SourceLoc& loc)
{
    osgPovMaterial::MediaVolumeParams volume;
    volume.shape = osgPovMaterial::MediaVolumeParams::Shape::Everywhere;
    return createMediaNode(volume, media, lights, shadowed, loc);
}

osg::ref_ptr<osg::Node> SceneBuilder::createMediaNode(osgPovMaterial::MediaVolumeParams& volume,
                                                      const std::vector<scene::Media>& all,
                                                      const std::vector<scene::LightSource>& lights,
                                                      bool shadowed, const scene::SourceLoc& loc)
{
    for (const scene::Media& media : all)
    {
        if (!media.acts())
        {
            continue;
        }
        osgPovMaterial::MediaParams p;
        p.absorption = toOsg(media.absorption);
        p.emission = toOsg(media.emission);
        p.scattering = toOsg(media.scattering);
        p.scatteringType = static_cast<int>(media.scatteringType);
        p.eccentricity = static_cast<float>(media.eccentricity);
        p.extinction = static_cast<float>(media.extinction);
        const auto untyped = [](const scene::Pigment& d) { return d.unrendered && !d.pattern; };
        if (std::any_of(media.densities.begin(), media.densities.end(), untyped))
        {
            // An untyped density (density_file ...) leaves the media out: drawn without it, it
            // would fill the whole container.
            for (const scene::Pigment& density : media.densities)
            {
                warnUntypedPattern("density", density.pattern != nullptr, density.unrendered);
            }
            continue;
        }
        for (const scene::Pigment& density : media.densities)
        {
            warnUntypedPattern("density", density.pattern != nullptr, density.unrendered);
            osgPovMaterial::MediaParams::Density d;
            d.solid = toOsg(density.color.rgb);
            if (density.pattern)
            {
                // The densities lie in the container's own space, as its media do.
                d.pattern = createPattern(*density.pattern, glm::dmat4(1.0), loc);
            }
            p.densities.push_back(d);
        }
        volume.media.push_back(p);
    }
    if (volume.media.empty())
    {
        return nullptr;
    }
    for (const scene::LightSource& light : lights)
    {
        volume.lightScatters.push_back(light.mediaInteraction);
    }
    volume.steps = _options.mediaSteps;
    osg::ref_ptr<osg::Geode> geode = _materials->createMedia(volume);
    if (shadowed)
    {
        osg::StateSet* ss = geode->getDrawable(0)->getStateSet();
        auto* program = dynamic_cast<osg::Program*>(ss->getAttribute(osg::StateAttribute::PROGRAM));
        if (program)
        {
            osgShadowExt::ShadowAtlas::addReceiverShader(*program);
        }
    }
    return geode;
}

} // namespace osgPov::builder
