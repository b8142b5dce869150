// SPDX-License-Identifier: MIT
#include "Interior.h"

#include "Media.h"
#include "Object.h"

#include <glm/glm.hpp>

#include <cmath>
#include <vector>

namespace osgPov::scene
{

namespace
{

/// Applies an interior block's entries in order: a declared interior first sets everything it
/// holds, later keywords override (as POV-Ray copies the declared interior, then parses on).
void apply(const GenericItem& block, Interior& interior)
{
    for (const GenericEntry& entry : block.entries)
    {
        if (entry.keyword.empty())
        {
            for (const GenericValue& v : entry.values)
            {
                if (const auto* item = std::get_if<GenericItemRef>(&v);
                    item && *item && (*item)->keyword == "interior")
                {
                    apply(**item, interior);
                }
            }
        }
        else if (entry.keyword == "ior")
        {
            interior.ior = entry.firstNumber().value_or(interior.ior);
        }
        else if (entry.keyword == "fade_distance")
        {
            interior.fadeDistance = entry.firstNumber().value_or(interior.fadeDistance);
        }
        else if (entry.keyword == "fade_power")
        {
            interior.fadePower = entry.firstNumber().value_or(interior.fadePower);
        }
        else if (entry.keyword == "fade_color" || entry.keyword == "fade_colour")
        {
            interior.fadeColor = entry.firstColour().value_or(interior.fadeColor);
        }
        else if (const GenericItem* media = entry.block(); media && entry.keyword == "media")
        {
            addMedia(*media, interior.media);
        }
        else if (entry.keyword == "caustics")
        {
            interior.caustics = entry.firstNumber().value_or(0.0) != 0.0;
        }
        else if (entry.keyword == "dispersion")
        {
            interior.dispersion = entry.firstNumber().value_or(1.0) != 1.0;
        }
    }
}

/// The interior blocks among `item`'s entries and inside its material blocks, in the order
/// written: each later one changes the interior the ones before made (as POV-Ray parses them).
void collectInteriors(const GenericItem& item, std::vector<const GenericItem*>& blocks)
{
    for (const GenericEntry& entry : item.entries)
    {
        if (const GenericItem* block = entry.block())
        {
            if (block->keyword == "interior")
            {
                blocks.push_back(block);
            }
            else if (block->keyword == "material")
            {
                collectInteriors(*block, blocks);
            }
            continue;
        }
        // A declared material: `material { M }` (its value inside the material block).
        for (const GenericValue& v : entry.values)
        {
            if (const auto* declared = std::get_if<GenericItemRef>(&v);
                declared && *declared && (*declared)->keyword == "material")
            {
                collectInteriors(**declared, blocks);
            }
        }
    }
}

} // namespace

glm::dvec3 Interior::fade(double distance) const
{
    if (fadeDistance <= 0.0 || fadePower <= 0.0)
    {
        return glm::dvec3(1.0);
    }
    if (fadePower >= 1000.0)
    {
        return glm::exp(-(glm::dvec3(1.0) - fadeColor) * (distance / fadeDistance));
    }
    return fadeColor +
           (glm::dvec3(1.0) - fadeColor) / (1.0 + std::pow(distance / fadeDistance, fadePower));
}

std::optional<Interior> interiorOf(const Object& object)
{
    if (!object.unrendered)
    {
        return std::nullopt;
    }
    std::vector<const GenericItem*> blocks;
    collectInteriors(*object.unrendered, blocks);
    if (blocks.empty())
    {
        return std::nullopt;
    }
    Interior interior;
    for (const GenericItem* block : blocks)
    {
        apply(*block, interior);
    }
    return interior;
}

} // namespace osgPov::scene
