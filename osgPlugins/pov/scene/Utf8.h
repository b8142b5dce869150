// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace osgPov::scene
{

/// The code points of a UTF-8 string: POV-Ray counts and indexes characters, not bytes, and
/// text {} draws one glyph per character. A truncated sequence keeps the bits it has.
std::vector<std::uint32_t> decodeUtf8(const std::string& s);

} // namespace osgPov::scene
