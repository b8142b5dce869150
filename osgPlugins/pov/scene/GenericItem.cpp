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
