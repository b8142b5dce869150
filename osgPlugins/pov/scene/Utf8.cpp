// SPDX-License-Identifier: MIT
#include "Utf8.h"

namespace osgPov::scene
{

std::vector<std::uint32_t> decodeUtf8(const std::string& s)
{
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < s.size();)
    {
        const auto b = static_cast<unsigned char>(s[i]);
        const int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : 0;
        std::uint32_t cp = extra == 0 ? b : b & (0x3Fu >> extra);
        std::size_t j = i + 1;
        for (int k = 0; k < extra && j < s.size(); ++k, ++j)
        {
            cp = (cp << 6) | (static_cast<unsigned char>(s[j]) & 0x3Fu);
        }
        out.push_back(cp);
        i = j;
    }
    return out;
}

} // namespace osgPov::scene
