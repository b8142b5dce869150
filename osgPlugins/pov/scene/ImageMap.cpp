// SPDX-License-Identifier: MIT
#include "ImageMap.h"

#include "Math.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

constexpr double pi = 3.14159265358979323846;

/// `v` brought into [0, period).
double wrapped(double v, double period)
{
    const double w = std::fmod(v, period);
    return w < 0.0 ? w + period : w;
}

} // namespace

glm::dvec4 cornerWeights(double p, double q, bool normalisedDistance)
{
    if (!normalisedDistance)
    {
        return {p * q, (1 - p) * q, p * (1 - q), (1 - p) * (1 - q)};
    }
    const auto inverse = [](double a, double b)
    {
        const double d = a * a + b * b;
        return d > 0.0 ? 1.0 / d : 1e30;
    };
    const glm::dvec4 w(inverse(1 - p, 1 - q), inverse(p, 1 - q), inverse(1 - p, q), inverse(p, q));
    return w / (w[0] + w[1] + w[2] + w[3]);
}

std::optional<glm::dvec2> ImageMap::pixelAt(const glm::dvec3& p) const
{
    const double w = image->width;
    const double h = image->height;
    double u = 0.0;
    double v = 0.0;
    switch (mapping)
    {
    case Mapping::Planar:
        if (once && (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0))
        {
            return std::nullopt;
        }
        u = std::fmod(p.x * w, w);
        v = std::fmod(p.y * h, h);
        break;
    case Mapping::Spherical:
    {
        const double len = glm::length(p);
        if (len == 0.0)
        {
            return std::nullopt;
        }
        const glm::dvec3 n = p / len;
        const double across = std::sqrt(n.x * n.x + n.z * n.z);
        u = (across == 0.0 ? 0.0 : turnAroundY(n.x, n.z)) * w;
        v = (0.5 + std::asin(std::clamp(n.y, -1.0, 1.0)) / pi) * h;
        break;
    }
    case Mapping::Cylindrical:
    {
        if (once && (p.y < 0.0 || p.y > 1.0))
        {
            return std::nullopt;
        }
        v = std::fmod(p.y * h, h);
        const double len = glm::length(p);
        if (len == 0.0 || (p.x == 0.0 && p.z == 0.0))
        {
            return std::nullopt;
        }
        u = turnAroundY(p.x / len, p.z / len) * w;
        break;
    }
    case Mapping::Torus:
    {
        const double across = std::sqrt(p.x * p.x + p.z * p.z);
        if (across == 0.0)
        {
            return std::nullopt;
        }
        const double turn = turnAroundY(p.x, p.z);
        const double ring = across - 1.0; // the major radius: POV-Ray's default 1
        const double len = std::sqrt(ring * ring + p.y * p.y);
        double phi = std::acos(std::clamp(-ring / len, -1.0, 1.0));
        if (p.y > 0.0)
        {
            phi = 2.0 * pi - phi;
        }
        u = turn * w;
        v = phi / (2.0 * pi) * h;
        break;
    }
    }
    constexpr double epsilon = 1e-10; // POV-Ray's nudge off the pixel boundaries
    u += epsilon;
    v += epsilon;
    if (once && (u >= w || v >= h || u < 0.0 || v < 0.0))
    {
        return std::nullopt;
    }
    // Rows count from the top: the image's y runs down.
    return glm::dvec2(wrapped(u, w), wrapped(-v, h));
}

Color ImageMap::colorAt(const glm::dvec3& p) const
{
    Color c;
    const std::optional<glm::dvec2> at = image ? pixelAt(p) : std::nullopt;
    if (!at)
    {
        c.rgb = glm::dvec3(1.0);
        c.transmit = 1.0;
        return c;
    }
    const int w = image->width;
    const int h = image->height;
    // One pixel, clamped to the edge with `once` and wrapped without.
    const auto texel = [&](double x, double y)
    {
        int ix = static_cast<int>(std::floor(x));
        int iy = static_cast<int>(std::floor(y));
        if (once)
        {
            ix = std::clamp(ix, 0, w - 1);
            iy = std::clamp(iy, 0, h - 1);
        }
        else
        {
            ix = ((ix % w) + w) % w;
            iy = ((iy % h) + h) % h;
        }
        const float* t = &image->rgba[(static_cast<std::size_t>(iy) * w + ix) * 4];
        return glm::dvec4(t[0], t[1], t[2], t[3]);
    };
    glm::dvec4 rgba;
    if (interpolate == 0)
    {
        rgba = texel(at->x, at->y);
    }
    else
    {
        // The four pixel centres around the point (POV-Ray's Interp), weighted bilinearly or,
        // with interpolate 4, by their inverse squared distances (bicubic is drawn bilinear).
        const double x = at->x + 0.5;
        const double y = at->y + 0.5;
        const double ix = std::floor(x);
        const double iy = std::floor(y);
        const glm::dvec4 w = cornerWeights(x - ix, y - iy, interpolate == 4);
        rgba = texel(ix, iy) * w[0] + texel(ix - 1, iy) * w[1] + texel(ix, iy - 1) * w[2] +
               texel(ix - 1, iy - 1) * w[3];
    }
    c.rgb = glm::dvec3(rgba);
    c.filter = filterAll;
    c.transmit = (1.0 - rgba.a) + transmitAll;
    return c;
}

bool ImageMap::seeThrough() const
{
    return once || filterAll != 0.0 || transmitAll != 0.0 || (image && image->hasAlpha);
}

} // namespace osgPov::scene
