// SPDX-License-Identifier: MIT
#include "HeightGrid.h"

#include "Function.h"

#include "GifFile.h"
#include "ImageFile.h"

// jpeglib.h needs size_t and FILE declared first.
#include <cstddef>
#include <cstdio>
#include <jpeglib.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <memory>

namespace osgPov::scene
{

namespace
{

/// The sample of one pixel (its channels, each 0 .. max) as POV-Ray's image_height_at.
std::uint16_t heightOf(const unsigned* c, int channels, bool palette, bool sixteen)
{
    if (palette)
    {
        return static_cast<std::uint16_t>(c[0] * 256u); // POV-Ray's ×256 (not 257), kept
    }
    if (channels < 3) // grey, grey + alpha: the grey value as a float, then × 65535
    {
        const float grey =
            sixteen ? static_cast<float>(c[0]) / 65535.0f : static_cast<float>(c[0]) / 255.0f;
        return static_cast<std::uint16_t>(grey * 65535.0f);
    }
    const float r = static_cast<float>(c[0]) / (sixteen ? 65535.0f : 255.0f);
    const float g = static_cast<float>(c[1]) / (sixteen ? 65535.0f : 255.0f);
    const float b = static_cast<float>(c[2]) / (sixteen ? 65535.0f : 255.0f);
    if (sixteen)
    {
        return static_cast<std::uint16_t>((0.297f * r + 0.589f * g + 0.114f * b) * 65535.0f);
    }
    // 8-bit colour: red the high byte, green the low one (old 16-bit height field images).
    return static_cast<std::uint16_t>((r * 255.0 + g) * 255.0);
}

/// Records the grid's lowest and highest sample once its heights are in.
void keepRange(HeightGrid& grid)
{
    const auto [lo, hi] = std::minmax_element(grid.heights.begin(), grid.heights.end());
    grid.lowest = lo == grid.heights.end() ? 0 : *lo;
    grid.highest = hi == grid.heights.end() ? 0 : *hi;
}

} // namespace

bool readImageHeights(const std::string& path, const std::string& kind, HeightGrid& grid,
                      std::string& error)
{
    ImagePixels png;
    if (!readImagePixels(path, kind, PixelExpansion::Indices, png, error))
    {
        return false;
    }
    if (png.width < 2 || png.height < 2)
    {
        error = "'" + path + "' is " + std::to_string(png.width) + " × " +
                std::to_string(png.height) +
                " pixels: a height field takes 2 or more along each side";
        return false;
    }
    grid.width = png.width;
    grid.depth = png.height;
    grid.heights.assign(static_cast<std::size_t>(png.width) * png.height, 0);
    for (int y = 0; y < png.height; ++y)
    {
        // Row z = 0 is the image's bottom row, as in POV-Ray.
        const std::size_t z = static_cast<std::size_t>(png.height - 1 - y);
        for (int x = 0; x < png.width; ++x)
        {
            unsigned c[4] = {0, 0, 0, 0};
            for (int k = 0; k < std::min(png.channels, 4); ++k)
            {
                c[k] = png.sample(x, y, k);
            }
            grid.heights[z * static_cast<std::size_t>(png.width) + static_cast<std::size_t>(x)] =
                heightOf(c, png.channels, png.palette, png.sixteen);
        }
    }
    keepRange(grid);
    return true;
}

bool readPotHeights(const std::string& path, HeightGrid& grid, std::string& error)
{
    ImagePixels gif;
    if (!readGifPixels(path, PixelExpansion::Indices, gif, error))
    {
        return false;
    }
    const int width = gif.width / 2;
    if (!gif.palette || width < 2 || gif.height < 2)
    {
        error = "'" + path +
                "' is no POT file of 2 × 2 samples or more (a palette GIF twice "
                "as wide as the field)";
        return false;
    }
    grid.width = width;
    grid.depth = gif.height;
    grid.heights.assign(static_cast<std::size_t>(width) * gif.height, 0);
    for (int y = 0; y < gif.height; ++y)
    {
        const std::size_t z = static_cast<std::size_t>(gif.height - 1 - y); // bottom row first
        for (int x = 0; x < width; ++x)
        {
            grid.heights[z * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
                static_cast<std::uint16_t>((gif.sample(x, y, 0) << 8) |
                                           gif.sample(x + width, y, 0));
        }
    }
    keepRange(grid);
    return true;
}

namespace
{

/// libjpeg reports errors through error_exit, which must not return: back to the reader.
struct JpegErrors
{
    jpeg_error_mgr manager;
    std::jmp_buf back;
    char message[JMSG_LENGTH_MAX];
};

void jpegErrorExit(j_common_ptr info)
{
    auto* errors = reinterpret_cast<JpegErrors*>(info->err);
    (*info->err->format_message)(info, errors->message);
    std::longjmp(errors->back, 1);
}

} // namespace

bool readJpegHeights(const std::string& path, HeightGrid& grid, std::string& error)
{
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                               &std::fclose);
    if (!file)
    {
        error = "cannot open '" + path + "'";
        return false;
    }
    jpeg_decompress_struct info{};
    JpegErrors errors{};
    info.err = jpeg_std_error(&errors.manager);
    errors.manager.error_exit = &jpegErrorExit;
    std::vector<unsigned char> row;
    // Nothing with a destructor is created past this point but before the longjmp target.
    if (setjmp(errors.back))
    {
        jpeg_destroy_decompress(&info);
        error = "'" + path + "' is no readable JPEG image (" + errors.message + ")";
        return false;
    }
    jpeg_create_decompress(&info);
    jpeg_stdio_src(&info, file.get());
    jpeg_read_header(&info, TRUE);
    info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_start_decompress(&info);
    const JDIMENSION width = info.output_width;
    const JDIMENSION height = info.output_height;
    const int channels = info.output_components;
    if (width < 2 || height < 2 || width > 16384 || height > 16384)
    {
        jpeg_destroy_decompress(&info);
        error = "'" + path + "' is " + std::to_string(width) + " × " + std::to_string(height) +
                " pixels: a height field takes 2 to 16384 along each side";
        return false;
    }
    grid.width = static_cast<int>(width);
    grid.depth = static_cast<int>(height);
    grid.heights.assign(static_cast<std::size_t>(width) * height, 0);
    row.resize(static_cast<std::size_t>(width) * channels);
    while (info.output_scanline < height)
    {
        const JDIMENSION y = info.output_scanline;
        unsigned char* rows[1] = {row.data()};
        jpeg_read_scanlines(&info, rows, 1);
        const std::size_t z = height - 1 - y; // row z = 0 is the image's bottom row
        for (JDIMENSION x = 0; x < width; ++x)
        {
            unsigned c[4] = {0, 0, 0, 0};
            for (int k = 0; k < std::min(channels, 3); ++k)
            {
                c[k] = row[static_cast<std::size_t>(x) * channels + k];
            }
            grid.heights[z * width + x] = heightOf(c, channels, false, false);
        }
    }
    jpeg_finish_decompress(&info);
    jpeg_destroy_decompress(&info);
    keepRange(grid);
    return true;
}

HeightGrid heightsFromFunction(const FunctionCode& function, int width, int height)
{
    HeightGrid grid;
    grid.width = width;
    grid.depth = height;
    grid.heights.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    for (int j = 0; j < height; ++j)
    {
        for (int i = 0; i < width; ++i)
        {
            const double args[3] = {static_cast<double>(i) / (width - 1),
                                    static_cast<double>(j) / (height - 1), 0.0};
            double v = 0.0;
            if (function.isColor())
            {
                const Color c = function.color(args);
                v = c.grey();
            }
            else
            {
                v = function.evaluate(args);
            }
            const double scaled = std::trunc(v * 65535.0);
            // Out of range wraps to 16 bits as POV-Ray's conversion does; NaN gives 0.
            const auto h = std::isfinite(scaled) && std::abs(scaled) < 9e15
                               ? static_cast<std::uint16_t>(static_cast<long long>(scaled) & 0xffff)
                               : std::uint16_t(0);
            grid.heights[static_cast<std::size_t>(height - 1 - j) * width + i] = h;
        }
    }
    keepRange(grid);
    return grid;
}

} // namespace osgPov::scene
