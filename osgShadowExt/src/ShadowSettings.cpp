// SPDX-License-Identifier: MIT
#include <osgShadowExt/ShadowSettings>

namespace osgShadowExt
{

// Out of line so the class's vtable and RTTI live in this library.
ShadowSettings::~ShadowSettings() = default;

} // namespace osgShadowExt
