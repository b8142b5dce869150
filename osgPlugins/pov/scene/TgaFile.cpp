// SPDX-License-Identifier: MIT
#include "TgaFile.h"
#include "ImageFile.h"

#include <array>

namespace osgPov::scene
{

namespace
{

unsigned littleEndian16(const std::string& b, std::size_t at)
{
    return static_cast<unsigned char>(b[at]) | (static_cast<unsigned char>(b[at + 1]) << 8);
}

/// One stored colour of `bytes` bytes (BGR, BGRA, or 5 bits a channel in 15 and 16) as RGBA.
std::array<unsigned, 4> colourOf(const unsigned char* p, int bytes, bool alpha)
{
    if (bytes == 2)
    {
        const unsigned v = p[0] | (p[1] << 8);
        const auto five = [](unsigned c) { return (c << 3) | (c >> 2); };
        return {five((v >> 10) & 31), five((v >> 5) & 31), five(v & 31),
                alpha && !(v & 0x8000) ? 0u : 255u};
    }
    if (bytes == 1)
    {
        return {p[0], p[0], p[0], 255};
    }
    return {p[2], p[1], p[0], bytes == 4 && alpha ? p[3] : 255u};
}

} // namespace

bool readTgaPixels(const std::string& path, PixelExpansion expansion, ImagePixels& pixels,
                   std::string& error)
{
    std::string b;
    if (!readFileBytes(path, b, error))
    {
        return false;
    }
    const auto damaged = [&](const char* why)
    {
        error = "'" + path + "' " + why;
        return false;
    };
    if (b.size() < 18)
    {
        return damaged("is no Targa image");
    }
    const unsigned idLength = static_cast<unsigned char>(b[0]);
    const unsigned mapType = static_cast<unsigned char>(b[1]);
    const unsigned type = static_cast<unsigned char>(b[2]);
    const unsigned mapFirst = littleEndian16(b, 3);
    const unsigned mapLength = littleEndian16(b, 5);
    const unsigned mapBits = static_cast<unsigned char>(b[7]);
    const int width = static_cast<int>(littleEndian16(b, 12));
    const int height = static_cast<int>(littleEndian16(b, 14));
    const unsigned bits = static_cast<unsigned char>(b[16]);
    const unsigned descriptor = static_cast<unsigned char>(b[17]);
    const unsigned base = type > 8 ? type - 8 : type;
    const bool mapped = base == 1;
    const bool grey = base == 3;
    if ((base != 1 && base != 2 && base != 3) || (mapped && (bits != 8 || mapType != 1)) ||
        (grey && bits != 8) || (base == 2 && bits != 15 && bits != 16 && bits != 24 && bits != 32))
    {
        return damaged("is no Targa image of a kind read here (palette, grey or colour)");
    }
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
    {
        error = "'" + path + "' is " + std::to_string(width) + " × " + std::to_string(height) +
                " pixels: at most 16384 along each side are read";
        return false;
    }
    const bool alphaBits = (descriptor & 0x0F) != 0;
    // The palette, as RGBA.
    std::size_t at = 18 + idLength;
    std::vector<std::array<unsigned, 4>> palette;
    if (mapType == 1)
    {
        const int entryBytes = static_cast<int>((mapBits + 7) / 8);
        if (entryBytes < 2 || entryBytes > 4 || b.size() < at + mapLength * entryBytes)
        {
            return damaged("has a damaged palette");
        }
        for (unsigned i = 0; i < mapLength; ++i)
        {
            palette.push_back(colourOf(reinterpret_cast<const unsigned char*>(b.data()) + at,
                                       entryBytes, mapBits == 32 || mapBits == 16));
            at += static_cast<std::size_t>(entryBytes);
        }
    }
    // The pixels in file order, run-length packets undone.
    const int pixelBytes = static_cast<int>((bits + 7) / 8);
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<unsigned char> stored;
    stored.reserve(count * static_cast<std::size_t>(pixelBytes));
    if (type > 8)
    {
        while (stored.size() < count * static_cast<std::size_t>(pixelBytes))
        {
            if (at >= b.size())
            {
                return damaged("is cut short");
            }
            const unsigned head = static_cast<unsigned char>(b[at++]);
            const unsigned run = (head & 0x7F) + 1;
            const bool repeated = (head & 0x80) != 0;
            const std::size_t need = static_cast<std::size_t>(pixelBytes) * (repeated ? 1 : run);
            if (b.size() < at + need)
            {
                return damaged("is cut short");
            }
            for (unsigned i = 0; i < run; ++i)
            {
                const std::size_t from =
                    at + (repeated ? 0 : i * static_cast<std::size_t>(pixelBytes));
                stored.insert(stored.end(), b.begin() + static_cast<std::ptrdiff_t>(from),
                              b.begin() + static_cast<std::ptrdiff_t>(from + pixelBytes));
            }
            at += need;
        }
        stored.resize(count * static_cast<std::size_t>(pixelBytes));
    }
    else
    {
        if (b.size() < at + count * static_cast<std::size_t>(pixelBytes))
        {
            return damaged("is cut short");
        }
        stored.assign(b.begin() + static_cast<std::ptrdiff_t>(at),
                      b.begin() + static_cast<std::ptrdiff_t>(at + count * pixelBytes));
    }
    const bool indices = expansion == PixelExpansion::Indices;
    pixels.palette = mapped;
    pixels.paletteSize = mapped ? static_cast<int>(palette.size()) : 0;
    pixels.hasAlpha = mapped ? mapBits == 32 || mapBits == 16 : alphaBits;
    pixels.fileGamma = 0.0; // sRGB
    pixels.allocate(width, height, indices ? (mapped || grey ? 1 : 3) : 4, false);
    const bool topFirst = (descriptor & 0x20) != 0;
    const bool rightFirst = (descriptor & 0x10) != 0;
    for (int row = 0; row < height; ++row)
    {
        const int y = topFirst ? row : height - 1 - row; // row 0 of ImagePixels is the top
        for (int column = 0; column < width; ++column)
        {
            const int x = rightFirst ? width - 1 - column : column;
            const unsigned char* p =
                stored.data() + (static_cast<std::size_t>(row) * width + column) *
                                    static_cast<std::size_t>(pixelBytes);
            if (indices && (mapped || grey))
            {
                pixels.set(x, y, 0, p[0]); // the index (the grey)
                continue;
            }
            std::array<unsigned, 4> c{0, 0, 0, 255};
            if (mapped)
            {
                const unsigned index = p[0] >= mapFirst ? p[0] - mapFirst : mapLength;
                if (index < palette.size())
                {
                    c = palette[index];
                }
            }
            else
            {
                c = colourOf(p, pixelBytes, alphaBits);
            }
            for (int k = 0; k < pixels.channels; ++k)
            {
                pixels.set(x, y, k, c[static_cast<std::size_t>(k)]);
            }
        }
    }
    return true;
}

} // namespace osgPov::scene
