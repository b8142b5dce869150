// SPDX-License-Identifier: MIT
#include "ShadowTiles.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <optional>

namespace osgShadowExt
{

namespace
{

/// The cube faces: forward and up of each, in the order pov_shadow.frag's povCubeFace numbers
/// them (+x, −x, +y, −y, +z, −z); right is forward × up, as in osg::Matrix::lookAt.
struct CubeFace
{
    osg::Vec3d forward;
    osg::Vec3d up;
};
const CubeFace cubeFaces[6] = {{{1, 0, 0}, {0, 1, 0}}, {{-1, 0, 0}, {0, 1, 0}},
                               {{0, 1, 0}, {0, 0, 1}}, {{0, -1, 0}, {0, 0, 1}},
                               {{0, 0, 1}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}}};

/// Beyond this half-angle one perspective map wastes more texels than a cube.
constexpr double maxSpotHalfAngle = 80.0;

/// One perspective map: its axis and half-angle in degrees.
struct PerspectiveFrame
{
    osg::Vec3d forward;
    double halfAngle;
};

/// How far along `forward` from `eye` the box's centre lies: where a map's distances start.
double reachOf(const osg::Vec3d& eye, const osg::Vec3d& forward, const osg::BoundingBox& box)
{
    return box.valid() ? std::max(0.0, (osg::Vec3d(box.center()) - eye) * forward) : 0.0;
}

/// A map's camera at `eye` looking along `forward`, its eye moved `reach` units ahead.
ShadowTile tileAt(const osg::Vec3d& eye, const osg::Vec3d& forward, const osg::Vec3d& up,
                  double reach, const osg::Matrixd& projection)
{
    ShadowTile t;
    // Rounded to float first: the caster and the receiver must read the same reach.
    t.reach = static_cast<float>(reach);
    const osg::Vec3d ahead = eye + forward * double(t.reach);
    t.view = osg::Matrixd::lookAt(ahead, ahead + forward, up);
    // Eye coordinates from `ahead` are those from `eye` plus (0, 0, reach).
    t.projection = osg::Matrixd::translate(0.0, 0.0, -double(t.reach)) * projection;
    return t;
}

osg::Vec3d perpendicular(const osg::Vec3d& d)
{
    const osg::Vec3d helper = std::abs(d.y()) < 0.9 ? osg::Vec3d(0, 1, 0) : osg::Vec3d(1, 0, 0);
    osg::Vec3d up = helper - d * (helper * d);
    up.normalize();
    return up;
}

/// The narrowest cone from the light's samples that holds every caster: aimed from the
/// light's position at the casters' bounding sphere. None when a sample is inside that sphere
/// or the cone is too wide for one map.
std::optional<PerspectiveFrame> casterCone(const osg::Vec3d& position,
                                           const std::vector<osg::Vec4d>& samples,
                                           const osg::BoundingBox& box)
{
    const osg::Vec3d centre = box.center();
    const double radius = box.radius();
    osg::Vec3d forward = centre - position;
    if (forward.normalize() <= 0.0)
    {
        return std::nullopt;
    }
    double half = 0.0;
    for (const osg::Vec4d& sample : samples)
    {
        const osg::Vec3d v = centre - (position + osg::Vec3d(sample.x(), sample.y(), sample.z()));
        const double d = v.length();
        if (d <= radius * 1.001)
        {
            return std::nullopt;
        }
        const double off = std::acos(std::clamp((v / d) * forward, -1.0, 1.0));
        half = std::max(half, off + std::asin(radius / d));
    }
    half = osg::RadiansToDegrees(half) * 1.01;
    if (half > maxSpotHalfAngle)
    {
        return std::nullopt;
    }
    return PerspectiveFrame{forward, half};
}

/// The perspective map of a point or spot light, or none for a cube: the narrower of the
/// spotlight's cone and the cone that holds the casters.
std::optional<PerspectiveFrame> perspectiveFor(const ShadowLight& light,
                                               const std::vector<osg::Vec4d>& samples,
                                               const osg::BoundingBox& box)
{
    std::optional<PerspectiveFrame> fit;
    if (box.valid())
    {
        fit = casterCone(light.position, samples, box);
    }
    if (light.kind == ShadowLight::Kind::Spot && light.spotHalfAngle <= maxSpotHalfAngle)
    {
        osg::Vec3d axis = light.direction;
        axis.normalize();
        const PerspectiveFrame cone{axis, std::max(light.spotHalfAngle, 0.5)};
        if (!fit || cone.halfAngle < fit->halfAngle)
        {
            return cone;
        }
    }
    return fit;
}

/// True when no caster can be inside the spotlight's cone from any sample: then no receiver the
/// spot lights has a caster in front (the segment to the light stays in the convex cone).
bool castersOutsideSpot(const ShadowLight& light, const std::vector<osg::Vec4d>& samples,
                        const osg::BoundingBox& box)
{
    if (light.kind != ShadowLight::Kind::Spot || light.spotHalfAngle >= 90.0)
    {
        return false;
    }
    osg::Vec3d axis = light.direction;
    axis.normalize();
    const double half = osg::DegreesToRadians(light.spotHalfAngle);
    for (const osg::Vec4d& sample : samples)
    {
        const osg::Vec3d v = osg::Vec3d(box.center()) -
                             (light.position + osg::Vec3d(sample.x(), sample.y(), sample.z()));
        const double d = v.length();
        if (d <= box.radius())
        {
            return false;
        }
        const double off = std::acos(std::clamp((v / d) * axis, -1.0, 1.0));
        if (off - std::asin(box.radius() / d) <= half)
        {
            return false;
        }
    }
    return true;
}

/// Every map covers its inner window plus one texel on each side, so the shader's 2×2 filter
/// stays inside its tile: the camera's extent is the window's × n / (n − 2).
double borderScale(unsigned n)
{
    return double(n) / double(n - 2);
}

} // namespace

int subdivisionDepth(int n)
{
    return n <= 2 ? 0 : 1 + subdivisionDepth((n - 1) / 2 + 1);
}

LightMaps planLightMaps(const ShadowLight& light, const std::vector<osg::Vec4d>& samples,
                        const osg::BoundingBox& box, unsigned tileEdge, float tolerance,
                        unsigned firstSample, unsigned firstTile)
{
    LightMaps maps;
    std::vector<ShadowTile>& tiles = maps.tiles;
    const double k = borderScale(tileEdge);
    // An infinite caster (a plane) lies beyond every finite box: it reaches receivers outside
    // any map fitted to the finite casters, and depths past the farthest of them.
    const bool unbounded = light.unboundedCasterInView;
    if (light.kind == ShadowLight::Kind::None || (!box.valid() && !unbounded) ||
        (!unbounded && castersOutsideSpot(light, samples, box)))
    {
        return maps; // no map: nothing can shadow what the light reaches
    }

    // The farthest caster from any sample bounds every depth range; half the nearest (when
    // every sample lies outside the casters' sphere, and no unbounded caster is nearer)
    // starts it. A range from 10^-3 to 1400 units left every caster out of the map in float
    // clip space (tests/image/shadows/far_light.pov: no shadow at all).
    double farthest = 0.0;
    double nearest = DBL_MAX;
    for (const osg::Vec4d& sample : samples)
    {
        const osg::Vec3d p = light.position + osg::Vec3d(sample.x(), sample.y(), sample.z());
        if (!box.valid())
        {
            continue;
        }
        for (unsigned c = 0; c < 8; ++c)
        {
            farthest = std::max(farthest, (osg::Vec3d(box.corner(c)) - p).length());
        }
        nearest = std::min(nearest, (osg::Vec3d(box.center()) - p).length() - box.radius());
    }
    if (unbounded)
    {
        // A plane's points reach as far as POV-Ray's rays (10^7); the maps keep their
        // distances in floats, and the depth buffer only picks the nearest caster.
        farthest = std::max(farthest, 1e7);
    }
    const double nearPlane = std::max({double(tolerance), farthest * 1e-7,
                                       0.5 * std::min(nearest, light.unboundedCasterDistance)});
    const double farPlane = std::max(farthest * 1.01, nearPlane * 2.0);
    const float first = static_cast<float>(firstSample);
    const float tile0 = static_cast<float>(firstTile);

    if (light.kind != ShadowLight::Kind::Parallel)
    {
        // A map fitted to the finite casters would leave a plane's shadow out: only a
        // spotlight's own cone bounds it then.
        std::optional<PerspectiveFrame> frame = perspectiveFor(light, samples, box);
        if (unbounded && frame &&
            !(light.kind == ShadowLight::Kind::Spot && light.spotHalfAngle <= maxSpotHalfAngle &&
              std::abs(frame->halfAngle - std::max(light.spotHalfAngle, 0.5)) < 1e-9))
        {
            frame.reset();
        }
        if (!frame)
        {
            for (const osg::Vec4d& sample : samples)
            {
                const osg::Vec3d p =
                    light.position + osg::Vec3d(sample.x(), sample.y(), sample.z());
                // A cube's light lies amid its casters: no reach is needed.
                for (const CubeFace& face : cubeFaces)
                {
                    const double e = k * nearPlane;
                    tiles.push_back(
                        tileAt(p, face.forward, face.up, 0.0,
                               osg::Matrixd::frustum(-e, e, -e, e, nearPlane, farPlane)));
                }
                maps.origins.emplace_back(p.x(), p.y(), p.z(), 0.0);
            }
            maps.info = osg::Vec4(1.0f, first, float(samples.size()), tile0);
            maps.forward = osg::Vec4(0, 0, 1, tolerance);
            return maps;
        }
        // One map per sample, all aimed alike: a receiver outside it has no caster in front.
        const osg::Vec3d forward = frame->forward;
        const osg::Vec3d up = perpendicular(forward);
        const osg::Vec3d right = forward ^ up;
        const double tanHalf = std::tan(osg::DegreesToRadians(frame->halfAngle));
        for (const osg::Vec4d& sample : samples)
        {
            const osg::Vec3d p = light.position + osg::Vec3d(sample.x(), sample.y(), sample.z());
            const double e = k * tanHalf * nearPlane;
            tiles.push_back(tileAt(p, forward, up, reachOf(p, forward, box),
                                   osg::Matrixd::frustum(-e, e, -e, e, nearPlane, farPlane)));
            const osg::Vec3d origin = p + forward * double(tiles.back().reach);
            maps.origins.emplace_back(origin.x(), origin.y(), origin.z(), tiles.back().reach);
        }
        maps.info = osg::Vec4(2.0f, first, float(samples.size()), tile0);
        maps.right = osg::Vec4(osg::Vec3(right), float(tanHalf));
        maps.up = osg::Vec4(osg::Vec3(up), float(tanHalf));
        maps.forward = osg::Vec4(osg::Vec3(forward), tolerance);
        return maps;
    }

    osg::Vec3d forward = light.direction;
    forward.normalize();
    const osg::Vec3d up = perpendicular(forward);
    const osg::Vec3d right = forward ^ up;
    // Parallel and cylinder lights: the window is what the casters cover seen along the axis
    // (a receiver outside it has no caster in front), cut to the cylinder's radius. Casters
    // behind the light's plane cast nothing, as POV-Ray's shadow ray stops there (§4.2).
    const osg::Vec3d& p = light.position; // an area grid does not soften a parallel light
    double lo[2] = {DBL_MAX, DBL_MAX};
    double hi[2] = {-DBL_MAX, -DBL_MAX};
    double deepest = 0.0;
    for (unsigned c = 0; c < 8; ++c)
    {
        const osg::Vec3d v = osg::Vec3d(box.corner(c)) - p;
        const double a[2] = {v * right, v * up};
        for (int i = 0; i < 2; ++i)
        {
            lo[i] = std::min(lo[i], a[i]);
            hi[i] = std::max(hi[i], a[i]);
        }
        deepest = std::max(deepest, v * forward);
    }
    if (light.cylinderRadius > 0.0)
    {
        for (int i = 0; i < 2; ++i)
        {
            lo[i] = std::max(lo[i], -light.cylinderRadius);
            hi[i] = std::min(hi[i], light.cylinderRadius);
        }
    }
    if (deepest <= 0.0 || lo[0] > hi[0] || lo[1] > hi[1])
    {
        return maps; // no caster in front of the light
    }
    const double cx = 0.5 * (lo[0] + hi[0]);
    const double cy = 0.5 * (lo[1] + hi[1]);
    const double half = std::max({0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]), 1e-9}) * 1.001;
    const osg::Vec3d eye = p + right * cx + up * cy;
    ShadowTile t =
        tileAt(eye, forward, up, reachOf(eye, forward, box),
               osg::Matrixd::ortho(-k * half, k * half, -k * half, k * half, 0.0, deepest * 1.01));
    t.orthographic = true;
    tiles.push_back(t);
    // The window's centre lies on the origin's axis: receivers read (right, up) from it.
    const osg::Vec3d origin = eye + forward * double(t.reach);
    maps.origins.assign(samples.size(), osg::Vec4d(origin, t.reach));
    maps.info = osg::Vec4(3.0f, first, 1.0f, tile0);
    maps.right = osg::Vec4(osg::Vec3(right), float(half));
    maps.up = osg::Vec4(osg::Vec3(up), float(half));
    maps.forward = osg::Vec4(osg::Vec3(forward), tolerance);
    return maps;
}

} // namespace osgShadowExt
