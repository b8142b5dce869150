// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

namespace osgPov::scene
{

/// Reads a whole string as a number, whatever the process locale (OSG applications may set one
/// with ',' as the decimal mark). False when anything but the number is in the text.
bool parseNumber(std::string_view text, double& value);

} // namespace osgPov::scene
