// SPDX-License-Identifier: MIT
#include "LightExport.h"

#include "SdlText.h"

#include <osg/Math>

#include <algorithm>
#include <cmath>

namespace osgPov::writer
{

namespace
{

osg::Vec3d toD(const osg::Vec3& v)
{
    return {v.x(), v.y(), v.z()};
}

double degreesOfCosine(float c)
{
    return osg::RadiansToDegrees(std::acos(std::clamp(static_cast<double>(c), -1.0, 1.0)));
}

} // namespace

std::string lightText(const osgPovMaterial::LightParams& light,
                      const osgShadowExt::ShadowLight* area)
{
    using Cone = osgPovMaterial::LightParams::Cone;
    std::string text =
        "light_source { " + vec3(toD(light.position)) + " color " + colour(toD(light.color));
    if (light.cone == Cone::Spot)
    {
        text += " spotlight radius " + number(degreesOfCosine(light.radius)) + " falloff " +
                number(degreesOfCosine(light.falloff)) + " tightness " + number(light.tightness);
    }
    else if (light.cone == Cone::Cylinder)
    {
        text += " cylinder radius " + number(light.radius) + " falloff " + number(light.falloff) +
                " tightness " + number(light.tightness);
    }
    if (light.parallel && light.cone != Cone::Cylinder)
    {
        text += " parallel";
    }
    if (light.cone != Cone::None || light.parallel)
    {
        text += " point_at " + vec3(toD(light.pointAt)); // after the keyword that allows it
    }
    if (light.fadeDistance > 0.0f && light.fadePower > 0.0f)
    {
        text += " fade_distance " + number(light.fadeDistance) + " fade_power " +
                number(light.fadePower);
    }
    if (light.shadowless)
    {
        text += " shadowless";
    }
    if (light.fogAttenuation || light.extinction != osg::Vec3())
    {
        text += " media_attenuation on"; // the fogs and media on its way dim it
    }
    if (area && (area->size1 > 1 || area->size2 > 1))
    {
        text += " area_light " + vec3(area->axis1) + ", " + vec3(area->axis2) + ", " +
                std::to_string(area->size1) + ", " + std::to_string(area->size2);
        if (area->adaptive < 100)
        {
            text += " adaptive " + std::to_string(area->adaptive);
        }
        if (area->circular)
        {
            text += " circular";
        }
        if (area->orient)
        {
            text += " orient";
        }
    }
    return text + " }";
}

std::string fixedFunctionLightText(const osg::Light& light, const osg::Matrixd& toPov,
                                   const osg::Vec3d& centre, double reach)
{
    const osg::Vec4& d = light.getDiffuse();
    // Exact where the light falls square on a surface: OSG shades display values.
    const osg::Vec3d c = srgbToLinear(osg::Vec3d(d.r(), d.g(), d.b()));
    const osg::Vec4d p(light.getPosition());
    std::string text;
    if (p.w() == 0.0)
    {
        osg::Vec3d toward = osg::Matrixd::transform3x3(osg::Vec3d(p.x(), p.y(), p.z()), toPov);
        if (toward.length2() == 0.0)
        {
            toward.set(0.0, 1.0, 0.0);
        }
        toward.normalize();
        return "light_source { " + vec3(centre + toward * reach) + " color " + colour(c) +
               " parallel point_at " + vec3(centre) + " }";
    }
    const osg::Vec3d at = osg::Vec3d(p.x(), p.y(), p.z()) / p.w() * toPov;
    text = "light_source { " + vec3(at) + " color " + colour(c);
    if (light.getSpotCutoff() < 180.0f)
    {
        const osg::Vec3d axis = osg::Matrixd::transform3x3(osg::Vec3d(light.getDirection()), toPov);
        const double cutoff = std::min(static_cast<double>(light.getSpotCutoff()), 89.9);
        text += " spotlight radius " + number(0.95 * cutoff) + " falloff " + number(cutoff) +
                " tightness " + number(light.getSpotExponent()) + " point_at " + vec3(at + axis);
    }
    // OSG's 1/(c + l·d + q·d²) as POV-Ray's 2/(1 + (d/D)^p), alike far from the light.
    const double q = light.getQuadraticAttenuation();
    const double l = light.getLinearAttenuation();
    if (q > 0.0)
    {
        text += " fade_distance " + number(std::sqrt(1.0 / (2.0 * q))) + " fade_power 2";
    }
    else if (l > 0.0)
    {
        text += " fade_distance " + number(1.0 / (2.0 * l)) + " fade_power 1";
    }
    return text + " }";
}

} // namespace osgPov::writer
