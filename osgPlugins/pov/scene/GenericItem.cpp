// SPDX-License-Identifier: MIT
#include "GenericItem.h"

namespace osgPov::scene
{

const GenericItem* GenericEntry::block() const
{
    if (values.size() != 1)
    {
        return nullptr;
    }
    const GenericItemRef* item = std::get_if<GenericItemRef>(&values.front());
    return item && *item && (*item)->keyword == keyword ? item->get() : nullptr;
}

std::optional<double> GenericEntry::firstNumber() const
{
    for (const GenericValue& v : values)
    {
        if (const double* d = std::get_if<double>(&v))
        {
            return *d;
        }
    }
    return std::nullopt;
}

std::optional<glm::dvec3> GenericEntry::firstColour() const
{
    for (const GenericValue& v : values)
    {
        if (const auto* c = std::get_if<GenericVector>(&v))
        {
            return glm::dvec3((*c)[0], (*c)[1], (*c)[2]);
        }
        if (const double* d = std::get_if<double>(&v))
        {
            return glm::dvec3(*d);
        }
    }
    return std::nullopt;
}

const GenericEntry* GenericItem::find(std::string_view name) const
{
    for (const GenericEntry& entry : entries)
    {
        if (entry.keyword == name)
        {
            return &entry;
        }
    }
    return nullptr;
}

} // namespace osgPov::scene
