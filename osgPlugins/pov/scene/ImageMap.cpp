// SPDX-License-Identifier: MIT
#include "ImageMap.h"

#include "Math.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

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
        const std::size_t pixel = static_cast<std::size_t>(iy) * w + ix;
        const float* t = &image->rgba[pixel * 4];
        const glm::dvec2 ft = pixelFilterTransmit(pixel);
        return std::make_pair(glm::dvec3(t[0], t[1], t[2]), ft);
    };
    std::pair<glm::dvec3, glm::dvec2> rgbFT{glm::dvec3(0.0), glm::dvec2(0.0)};
    if (interpolate == 0)
    {
        rgbFT = texel(at->x, at->y);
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
        // POV-Ray blends the corners' filter and transmit with their colours.
        const std::pair<glm::dvec3, glm::dvec2> corners[4] = {
            texel(ix, iy), texel(ix - 1, iy), texel(ix, iy - 1), texel(ix - 1, iy - 1)};
        for (int k = 0; k < 4; ++k)
        {
            rgbFT.first += corners[k].first * w[k];
            rgbFT.second += corners[k].second * w[k];
        }
    }
    c.rgb = rgbFT.first;
    c.filter = rgbFT.second.x + filterAll;
    c.transmit = rgbFT.second.y + transmitAll;
    return c;
}

glm::dvec2 ImageMap::pixelFilterTransmit(std::size_t pixel) const
{
    const double fileTransmit = 1.0 - image->rgba[pixel * 4 + 3];
    if (palette.empty() || pixel >= image->indices.size())
    {
        return glm::dvec2(0.0, fileTransmit);
    }
    const std::size_t index = image->indices[pixel];
    if (index >= palette.size())
    {
        return glm::dvec2(0.0, fileTransmit);
    }
    const PaletteEntry& entry = palette[index];
    return glm::dvec2(entry.filter.value_or(0.0), entry.transmit.value_or(fileTransmit));
}

bool ImageMap::filtersEntries() const
{
    return std::any_of(palette.begin(), palette.end(),
                       [](const PaletteEntry& e) { return e.filter.value_or(0.0) != 0.0; });
}

bool ImageMap::seeThrough() const
{
    const bool entries =
        std::any_of(palette.begin(), palette.end(),
                    [](const PaletteEntry& e)
                    { return e.filter.value_or(0.0) != 0.0 || e.transmit.value_or(0.0) != 0.0; });
    return once || filterAll != 0.0 || transmitAll != 0.0 || entries || (image && image->hasAlpha);
}

} // namespace osgPov::scene
