// SPDX-License-Identifier: MIT
#include "Media.h"

#include "Math.h"

#include <algorithm>
#include <array>

namespace osgPov::scene
{

namespace
{

/// A vector's three components, or a number's on every axis.
std::optional<glm::dvec3> vectorOf(const GenericEntry& entry)
{
    return entry.firstColour();
}

/// `scale`, `rotate`, `translate` or `matrix` inside the media block; none for other entries.
std::optional<Transform> transformOf(const GenericEntry& entry)
{
    if (entry.keyword == "matrix" && entry.values.size() == 12)
    {
        std::array<double, 12> m{};
        for (std::size_t i = 0; i < 12; ++i)
        {
            const double* d = std::get_if<double>(&entry.values[i]);
            m[i] = d ? *d : 0.0;
        }
        return povMatrix(m);
    }
    const std::optional<glm::dvec3> v = vectorOf(entry);
    if (!v)
    {
        return std::nullopt;
    }
    if (entry.keyword == "scale")
    {
        return scaling(*v);
    }
    if (entry.keyword == "rotate")
    {
        return rotation(*v);
    }
    if (entry.keyword == "translate")
    {
        return translation(*v);
    }
    return std::nullopt;
}

/// `scattering { TYPE, COLOUR [eccentricity F] [extinction F] }`
void readScattering(const GenericItem& block, Media& media)
{
    bool typeRead = false;
    for (const GenericEntry& entry : block.entries)
    {
        if (entry.keyword.empty())
        {
            for (const GenericValue& v : entry.values)
            {
                if (const double* d = std::get_if<double>(&v); d && !typeRead)
                {
                    const int type = static_cast<int>(*d);
                    // POV-Ray warns of unknown types and scatters them isotropically.
                    media.scatteringType = type >= 1 && type <= 5
                                               ? static_cast<Media::Scattering>(type)
                                               : Media::Scattering::Isotropic;
                    typeRead = true;
                }
                else if (const double* grey = std::get_if<double>(&v))
                {
                    media.scattering = glm::dvec3(*grey);
                }
                else if (const auto* c = std::get_if<GenericVector>(&v))
                {
                    media.scattering = glm::dvec3((*c)[0], (*c)[1], (*c)[2]);
                }
            }
        }
        else if (entry.keyword == "color" || entry.keyword == "colour")
        {
            media.scattering = entry.firstColour().value_or(media.scattering);
        }
        else if (entry.keyword == "eccentricity")
        {
            media.eccentricity = entry.firstNumber().value_or(media.eccentricity);
        }
        else if (entry.keyword == "extinction")
        {
            media.extinction = entry.firstNumber().value_or(media.extinction);
        }
    }
}

/// A density block as the parser typed it: its pigment, or its untyped remainder.
void readDensity(const GenericItem& block, Media& media)
{
    for (const GenericEntry& entry : block.entries)
    {
        for (const GenericValue& v : entry.values)
        {
            if (const auto* pigment = std::get_if<std::shared_ptr<const Pigment>>(&v);
                pigment && *pigment)
            {
                media.densities.push_back(**pigment);
                if ((*pigment)->unrendered)
                {
                    media.unrendered = (*pigment)->unrendered;
                }
            }
        }
    }
}

/// The colour of entry i (`emission rgb 1`), or of the `color ...` entry right after it, which
/// the generic reader keeps as an entry of its own (`emission color rgb 1`).
std::optional<glm::dvec3> colourAt(const std::vector<GenericEntry>& entries, std::size_t i)
{
    if (std::optional<glm::dvec3> c = entries[i].firstColour())
    {
        return c;
    }
    if (i + 1 < entries.size() && entries[i + 1].keyword == "color")
    {
        return entries[i + 1].firstColour();
    }
    return std::nullopt;
}

void apply(const GenericItem& block, Media& media)
{
    for (std::size_t i = 0; i < block.entries.size(); ++i)
    {
        const GenericEntry& entry = block.entries[i];
        if (entry.keyword.empty())
        {
            for (const GenericValue& v : entry.values)
            {
                if (const auto* item = std::get_if<GenericItemRef>(&v);
                    item && *item && (*item)->keyword == "media")
                {
                    apply(**item, media); // a declared media, copied
                }
            }
            continue;
        }
        if (const GenericItem* nested = entry.block())
        {
            if (nested->keyword == "scattering")
            {
                readScattering(*nested, media);
            }
            else if (nested->keyword == "density")
            {
                readDensity(*nested, media);
            }
            continue;
        }
        if (entry.keyword == "absorption")
        {
            media.absorption = colourAt(block.entries, i).value_or(media.absorption);
        }
        else if (entry.keyword == "emission")
        {
            media.emission = colourAt(block.entries, i).value_or(media.emission);
        }
        else if (entry.keyword == "intervals")
        {
            media.intervals = static_cast<int>(entry.firstNumber().value_or(media.intervals));
        }
        else if (entry.keyword == "samples")
        {
            std::vector<double> n;
            for (const GenericValue& v : entry.values)
            {
                if (const double* d = std::get_if<double>(&v))
                {
                    n.push_back(*d);
                }
            }
            if (!n.empty())
            {
                media.minSamples = static_cast<int>(n[0]);
                media.maxSamples = static_cast<int>(n.size() > 1 ? n[1] : n[0]);
            }
        }
        else if (entry.keyword == "method")
        {
            media.method = static_cast<int>(entry.firstNumber().value_or(media.method));
        }
        else if (const std::optional<Transform> t = transformOf(entry))
        {
            // POV-Ray moves the densities written so far.
            for (Pigment& density : media.densities)
            {
                transformPigment(density, *t);
            }
        }
    }
}

} // namespace

void addMedia(const GenericItem& block, std::vector<Media>& out)
{
    Media media;
    apply(block, media);
    out.push_back(std::move(media));
}

} // namespace osgPov::scene
