// SPDX-License-Identifier: MIT
#pragma once

#include "SourceManager.h"

#include <array>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace osgPov::scene
{

// TODO(sdl #3): owned by the generic-statement work; the lead only fixed the name so that
// sdl::Value can hold it. Replace this placeholder with the real definition.
/// A statement the scene model has no typed form for yet (an object, texture, media, ...),
/// kept with every value already evaluated, so the builder can report "not rendered: X".
struct GenericItem
{
    std::string keyword;
    SourceLoc loc;
};

} // namespace osgPov::scene
