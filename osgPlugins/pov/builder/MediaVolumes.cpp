// SPDX-License-Identifier: MIT
// SceneBuilder's media: an object's `interior { media {...} }` as an osgPovMaterial media
// volume, for the containers it can cast rays through: spheres and boxes under any transform,
// each child of a union on its own, and merges, intersections and differences of a few of them.
#include "SceneBuilder.h"

#include "Convert.h"

#include <osgShadowExt/ShadowAtlas>

#include <glm/matrix.hpp>
#include <osg/BoundingBox>
#include <osg/Matrixd>
#include <osg/Program>

#include <algorithm>
#include <cstdint>

namespace osgPov::builder
{

namespace
{

/// Whether a media is drawn: it acts, and no density is untyped (density_file ...), which
/// would leave it filling the whole container.
bool mediaDrawable(const scene::Media& media)
{
    return media.acts() &&
           std::none_of(media.densities.begin(), media.densities.end(),
                        [](const scene::Pigment& d) { return d.unrendered && !d.pattern; });
}

/// A sphere or a box as a media solid placed by `toWorld`; false for other shapes.
bool solidOf(const scene::Shape& shape, const glm::dmat4& toWorld,
             osgPovMaterial::MediaSolid& solid)
{
    using Shape = osgPovMaterial::MediaSolid::Shape;
    solid.toWorld = toOsg(toWorld);
    if (const auto* sphere = std::get_if<scene::Sphere>(&shape))
    {
        solid.shape = Shape::Sphere;
        solid.centre = toOsg(sphere->center);
        solid.radius = static_cast<float>(sphere->radius);
        return true;
    }
    if (const auto* box = std::get_if<scene::Box>(&shape))
    {
        solid.shape = Shape::Box;
        solid.boxMin = toOsg(glm::min(box->corner1, box->corner2));
        solid.boxMax = toOsg(glm::max(box->corner1, box->corner2));
        return true;
    }
    return false;
}

/// What holds the media of `object`, placed by `toWorld`: the object itself when it is a
/// sphere or a box, or a merge, intersection or difference of up to MediaVolumeParams::
/// maxSolids of them (none `inverse`); false otherwise.
bool containerOf(const scene::Object& object, const glm::dmat4& toWorld,
                 osgPovMaterial::MediaVolumeParams& volume)
{
    using Combine = osgPovMaterial::MediaVolumeParams::Combine;
    volume.toWorld = toOsg(toWorld);
    volume.solids.assign(1, osgPovMaterial::MediaSolid{});
    volume.combine = Combine::Merge;
    if (object.inverse)
    {
        return false;
    }
    if (solidOf(object.shape, toWorld, volume.solids.front()))
    {
        return true;
    }
    const auto* csg = std::get_if<scene::Csg>(&object.shape);
    if (!csg || !csg->children || csg->children->empty() ||
        csg->children->size() > osgPovMaterial::MediaVolumeParams::maxSolids)
    {
        return false;
    }
    switch (csg->kind)
    {
    case scene::CsgKind::Merge:
    case scene::CsgKind::Union:
        volume.combine = Combine::Merge;
        break;
    case scene::CsgKind::Intersection:
        volume.combine = Combine::Intersection;
        break;
    case scene::CsgKind::Difference:
        volume.combine = Combine::Difference;
        break;
    }
    volume.solids.clear();
    for (const scene::Object& child : *csg->children)
    {
        osgPovMaterial::MediaSolid solid;
        if (child.inverse || !solidOf(child.shape, toWorld * child.transform.matrix, solid))
        {
            return false;
        }
        volume.solids.push_back(solid);
    }
    return true;
}

/// Whether world point p lies inside `solid`.
bool insideSolid(const osgPovMaterial::MediaSolid& solid, const osg::Matrixd& toLocal,
                 const osg::Vec3d& p)
{
    const osg::Vec3d q = p * toLocal;
    if (solid.shape == osgPovMaterial::MediaSolid::Shape::Sphere)
    {
        return (q - osg::Vec3d(solid.centre)).length2() <= double(solid.radius) * solid.radius;
    }
    return q.x() >= solid.boxMin.x() && q.y() >= solid.boxMin.y() && q.z() >= solid.boxMin.z() &&
           q.x() <= solid.boxMax.x() && q.y() <= solid.boxMax.y() && q.z() <= solid.boxMax.z();
}

/// Points spread over the container (`objectToWorld` its own coordinates → world), in its own
/// coordinates: a fixed sequence, so that each build sees the same. Empty when none of the
/// tries falls inside (a shell thinner than the tries can find).
std::vector<glm::dvec3> pointsInside(const osgPovMaterial::MediaVolumeParams& volume,
                                     const glm::dmat4& objectToWorld)
{
    using Combine = osgPovMaterial::MediaVolumeParams::Combine;
    std::vector<osg::Matrixd> toLocal;
    for (const osgPovMaterial::MediaSolid& s : volume.solids)
    {
        toLocal.push_back(osg::Matrixd::inverse(s.toWorld));
    }
    const osg::BoundingBox box = osgPovMaterial::worldBound(volume);
    const glm::dmat4 toObject = glm::inverse(objectToWorld);
    std::vector<glm::dvec3> points;
    constexpr std::size_t wanted = 512;
    constexpr int tries = 1 << 16;
    std::uint32_t state = 12345u;
    auto next = [&state]()
    {
        state = state * 1664525u + 1013904223u; // Numerical Recipes' LCG
        return (state >> 8) / double(1u << 24);
    };
    for (int t = 0; t < tries && points.size() < wanted; ++t)
    {
        const osg::Vec3d p(box.xMin() + next() * (box.xMax() - box.xMin()),
                           box.yMin() + next() * (box.yMax() - box.yMin()),
                           box.zMin() + next() * (box.zMax() - box.zMin()));
        bool inside = volume.combine != Combine::Merge;
        for (std::size_t i = 0; i < volume.solids.size(); ++i)
        {
            const bool in = insideSolid(volume.solids[i], toLocal[i], p);
            switch (volume.combine)
            {
            case Combine::Merge:
                inside = inside || in;
                break;
            case Combine::Intersection:
                inside = inside && in;
                break;
            default:
                inside = inside && (i == 0 ? in : !in);
                break;
            }
        }
        if (inside)
        {
            points.emplace_back(toObject * glm::dvec4(p.x(), p.y(), p.z(), 1.0));
        }
    }
    return points;
}

} // namespace

glm::dvec3 SceneBuilder::meanExtinction(const std::vector<scene::Media>& all,
                                        const std::vector<glm::dvec3>& points,
                                        bool& patterned) const
{
    glm::dvec3 sigma(0.0);
    patterned = false;
    // Constant densities (or no point found inside: a shell too thin for the tries) are read
    // once, at the container's origin.
    const std::vector<glm::dvec3> origin{glm::dvec3(0.0)};
    for (const scene::Media& media : all)
    {
        if (!mediaDrawable(media))
        {
            continue; // not drawn either (createMediaNode)
        }
        const bool varies =
            !points.empty() && std::any_of(media.densities.begin(), media.densities.end(),
                                           [](const scene::Pigment& d) { return d.pattern; });
        patterned = patterned || varies;
        const std::vector<glm::dvec3>& at = varies ? points : origin;
        glm::dvec3 sum(0.0);
        for (const glm::dvec3& q : at)
        {
            glm::dvec3 d(1.0);
            for (const scene::Pigment& density : media.densities)
            {
                d *= density.pattern ? density.pattern->at(q, _noiseGenerator).rgb
                                     : density.color.rgb;
            }
            sum += d;
        }
        sigma += sum / double(at.size()) * (media.absorption + media.extinction * media.scattering);
    }
    return sigma;
}

bool SceneBuilder::collectMedia(const scene::Object& object, const glm::dmat4& parentToWorld,
                                const std::optional<scene::Interior>& inherited,
                                const std::vector<scene::LightSource>& lights, bool shadowed,
                                std::vector<osg::ref_ptr<osg::Node>>& out)
{
    const std::optional<scene::Interior> own = scene::interiorOf(object);
    const std::optional<scene::Interior>& interior = own ? own : inherited;
    if (object.noImage)
    {
        return !interior || !interior->mediaAct(); // not drawn
    }
    const glm::dmat4 toWorld = parentToWorld * object.transform.matrix;
    const auto* csg = std::get_if<scene::Csg>(&object.shape);
    if (csg && csg->kind == scene::CsgKind::Union && csg->children)
    {
        // A union's children hold media each on its own (their own interior, or the union's).
        bool all = true;
        for (const scene::Object& child : *csg->children)
        {
            all = collectMedia(child, toWorld, interior, lights, shadowed, out) && all;
        }
        if (all)
        {
            _mediaDrawn.insert(&object);
        }
        return all;
    }
    if (!interior || !interior->mediaAct())
    {
        return true; // nothing to draw
    }
    osgPovMaterial::MediaVolumeParams volume;
    if (!containerOf(object, toWorld, volume))
    {
        return false;
    }
    const bool dims =
        std::any_of(interior->media.begin(), interior->media.end(),
                    [](const scene::Media& m)
                    { return m.absorption != glm::dvec3(0.0) || m.scattering != glm::dvec3(0.0); });
    if (dims && shadowed && !object.noShadow)
    {
        // POV-Ray's shadow rays that cross the container lose what its media take out (its
        // no_shadow leaves it out of them).
        bool patterned = false;
        const glm::dvec3 sigma =
            meanExtinction(interior->media, pointsInside(volume, toWorld), patterned);
        if (sigma != glm::dvec3(0.0))
        {
            osgPovMaterial::MediaShadowParams shadow;
            shadow.solids = volume.solids;
            shadow.combine = volume.combine;
            shadow.extinction = toOsg(sigma);
            _mediaShadows.push_back({shadow, object.loc});
            if (patterned)
            {
                warnNotRendered("shadow rays through patterned media (dimmed by the media's "
                                "mean density)",
                                object.loc);
            }
        }
    }
    if (osg::ref_ptr<osg::Node> node =
            createMediaNode(volume, interior->media, lights, shadowed, object.loc))
    {
        out.push_back(node);
        _mediaDrawn.insert(&object);
        return true;
    }
    return false;
}

osg::ref_ptr<osg::Node>
SceneBuilder::createAtmosphere(const std::vector<scene::Media>& media,
                               const std::vector<scene::LightSource>& lights, bool shadowed,
                               const scene::SourceLoc& loc)
{
    osgPovMaterial::MediaVolumeParams volume;
    volume.combine = osgPovMaterial::MediaVolumeParams::Combine::Everywhere;
    volume.solids.clear();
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
        if (!mediaDrawable(media))
        {
            // An untyped density leaves the media out (mediaDrawable).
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
