// SPDX-License-Identifier: MIT
#include "GenericItem.h"

#include "Object.h"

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

const Object* GenericItem::typedBase() const
{
    if (keyword != "object" || entries.empty() || !entries.front().keyword.empty() ||
        entries.front().values.size() != 1)
    {
        return nullptr;
    }
    const auto* object = std::get_if<std::shared_ptr<const Object>>(&entries.front().values[0]);
    return object ? object->get() : nullptr;
}

} // namespace osgPov::scene
