// SPDX-License-Identifier: MIT
#include "NetpbmFile.h"
#include "ImageFile.h"

#include <algorithm>
#include <cctype>

namespace osgPov::scene
{

namespace
{

/// Reads the file's bytes from `at` on: its header numbers, `#` comments skipped.
struct NetpbmHeader
{
    const std::string& bytes;
    std::size_t at = 2;

    bool number(unsigned long& value)
    {
        for (;;)
        {
            while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at])))
            {
                ++at;
            }
            if (at < bytes.size() && bytes[at] == '#')
            {
                while (at < bytes.size() && bytes[at] != '\n')
                {
                    ++at;
                }
                continue;
            }
            break;
        }
        if (at >= bytes.size() || !std::isdigit(static_cast<unsigned char>(bytes[at])))
        {
            return false;
        }
        value = 0;
        while (at < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[at])))
        {
            value = value * 10 + static_cast<unsigned long>(bytes[at] - '0');
            if (value > 1000000)
            {
                return false;
            }
            ++at;
        }
        return true;
    }
};

} // namespace

bool readNetpbmPixels(const std::string& path, PixelExpansion expansion, ImagePixels& pixels,
                      std::string& error)
{
    std::string bytes;
    if (!readFileBytes(path, bytes, error))
    {
        return false;
    }
    const char kind = bytes.size() >= 2 && bytes[0] == 'P' ? bytes[1] : '\0';
    if (kind != '2' && kind != '3' && kind != '5' && kind != '6')
    {
        error = "'" + path + "' is no PGM or PPM image (P2, P3, P5 or P6)";
        return false;
    }
    NetpbmHeader header{bytes};
    unsigned long width = 0;
    unsigned long height = 0;
    unsigned long maxValue = 0;
    if (!header.number(width) || !header.number(height) || !header.number(maxValue) ||
        maxValue < 1 || maxValue > 65535)
    {
        error = "'" + path + "' has a damaged PGM or PPM header";
        return false;
    }
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
    {
        error = "'" + path + "' is " + std::to_string(width) + " × " + std::to_string(height) +
                " pixels: at most 16384 along each side are read";
        return false;
    }
    const bool colour = kind == '3' || kind == '6';
    const bool binary = kind == '5' || kind == '6';
    const int stored = colour ? 3 : 1;
    const bool sixteen = maxValue > 255;
    // Binary data begins after one whitespace byte.
    std::size_t at = header.at + 1;
    const std::size_t sampleBytes = sixteen ? 2 : 1;
    const std::size_t samples = width * height * static_cast<std::size_t>(stored);
    if (binary && bytes.size() < at + samples * sampleBytes)
    {
        error = "'" + path + "' is cut short";
        return false;
    }
    const int channels = expansion == PixelExpansion::Rgba ? 4 : stored;
    pixels.palette = false;
    pixels.hasAlpha = false;
    pixels.fileGamma = 1.0; // linear, as POV-Ray 3.7 decodes them (checked with povray)
    pixels.allocate(static_cast<int>(width), static_cast<int>(height), channels, sixteen);
    // Values scaled to the full 8 or 16 bits of the stored depth.
    const unsigned long full = sixteen ? 65535 : 255;
    for (unsigned long y = 0; y < height; ++y)
    {
        for (unsigned long x = 0; x < width; ++x)
        {
            unsigned long value[3] = {0, 0, 0};
            for (int k = 0; k < stored; ++k)
            {
                if (binary)
                {
                    value[k] = sixteen ? (static_cast<unsigned char>(bytes[at]) << 8) |
                                             static_cast<unsigned char>(bytes[at + 1])
                                       : static_cast<unsigned char>(bytes[at]);
                    at += sampleBytes;
                }
                else if (!header.number(value[k]))
                {
                    error = "'" + path + "' is cut short";
                    return false;
                }
                value[k] = std::min(value[k], maxValue) * full / maxValue;
            }
            for (int k = 0; k < channels; ++k)
            {
                const unsigned long v = k == 3 ? full : value[colour ? k : 0];
                pixels.set(static_cast<int>(x), static_cast<int>(y), k, static_cast<unsigned>(v));
            }
        }
    }
    return true;
}

} // namespace osgPov::scene
