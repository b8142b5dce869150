// SPDX-License-Identifier: MIT
// The image readers (scene/ImageFile.h): each format's file, made by ImageMagick from the same
// pixels (tests/scene/images), decodes to the pixels libpng reads from the PNG of them; palette
// files keep their indices for height fields; damaged files are errors, not crashes.
#include "scene/GifFile.h"
#include "scene/HeightGrid.h"
#include "scene/ImageFile.h"
#include "scene/RasterImage.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace osgPov;

namespace
{

std::string image(const std::string& name)
{
    return std::string(OSGPOV_SOURCE_DIR) + "/tests/scene/images/" + name;
}

scene::ImagePixels read(const std::string& name, const std::string& kind,
                        scene::PixelExpansion expansion = scene::PixelExpansion::Rgba)
{
    scene::ImagePixels pixels;
    std::string error;
    EXPECT_TRUE(scene::readImagePixels(image(name), kind, expansion, pixels, error))
        << name << ": " << error;
    return pixels;
}

/// Every channel of every pixel the same (16-bit samples compared at their stored depth).
void expectSamePixels(const scene::ImagePixels& a, const scene::ImagePixels& b,
                      const std::string& what, int channels = 4)
{
    ASSERT_EQ(a.width, b.width) << what;
    ASSERT_EQ(a.height, b.height) << what;
    int differing = 0;
    for (int y = 0; y < a.height; ++y)
    {
        for (int x = 0; x < a.width; ++x)
        {
            for (int k = 0; k < channels; ++k)
            {
                differing += a.sample(x, y, k) != b.sample(x, y, k);
            }
        }
    }
    EXPECT_EQ(differing, 0) << what;
}

} // namespace

TEST(ImageFile, EachFormatDecodesToThePixelsOfItsPng)
{
    const scene::ImagePixels png = read("formats.png", "png");
    ASSERT_EQ(png.width, 16);
    ASSERT_EQ(png.height, 12);
    // An interlaced GIF's rows as stored, as POV-Ray 3.7 shows them (checked with povray).
    const scene::ImagePixels interlaced = read("formats.gif", "gif");
    ASSERT_EQ(interlaced.height, 12);
    int misplaced = 0;
    for (int r = 0; r < 12; ++r)
    {
        for (int x = 0; x < 16; ++x)
        {
            misplaced +=
                interlaced.sample(x, scene::interlacedRow(r, 12), 1) != png.sample(x, r, 1);
        }
    }
    EXPECT_EQ(misplaced, 0);
    EXPECT_EQ(scene::interlacedRow(8, 12), 1);
    EXPECT_EQ(scene::interlacedRow(4, 12), 2);
    EXPECT_EQ(scene::interlacedRow(10, 12), 5);
    EXPECT_EQ(scene::interlacedRow(1, 12), 6);
    expectSamePixels(read("formats.tga", "tga"), png, "Targa, 24 bits, bottom row first");
    expectSamePixels(read("formats_rle.tga", "tga"), png, "run-length Targa");
    expectSamePixels(read("formats_mapped.tga", "tga"), png, "palette Targa");
    expectSamePixels(read("formats.ppm", "ppm"), png, "binary PPM");
    expectSamePixels(read("formats_ascii.ppm", "ppm"), png, "ASCII PPM");
    // Transparency: a GIF's transparent index and a Targa's 8 alpha bits.
    const scene::ImagePixels alpha = read("formats_alpha.png", "png");
    const scene::ImagePixels gif = read("formats_alpha.gif", "gif");
    EXPECT_TRUE(gif.hasAlpha);
    expectSamePixels(gif, alpha, "GIF with a transparent index");
    expectSamePixels(read("formats_alpha_rle.tga", "tga"), alpha, "run-length Targa with alpha");
    // A Targa whose descriptor puts its first row at the top (bit 5), two by two.
    const std::string dir = std::string(OSGPOV_BINARY_DIR) + "/tests/";
    std::ofstream(dir + "top.tga", std::ios::binary)
        << std::string("\0\0\x02\0\0\0\0\0\0\0\0\0\x02\0\x02\0\x18\x20", 18)
        << std::string("\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c", 12);
    scene::ImagePixels top;
    std::string error;
    ASSERT_TRUE(
        scene::readImagePixels(dir + "top.tga", "tga", scene::PixelExpansion::Rgba, top, error))
        << error;
    EXPECT_EQ(top.sample(0, 0, 0), 3u); // stored blue, green, red
    EXPECT_EQ(top.sample(1, 0, 2), 4u);
    EXPECT_EQ(top.sample(0, 1, 0), 9u);
    int clear = 0;
    for (int y = 0; y < alpha.height; ++y)
    {
        for (int x = 0; x < alpha.width; ++x)
        {
            clear += alpha.sample(x, y, 3) == 0;
        }
    }
    EXPECT_GT(clear, 0); // the comparison saw transparent pixels
}

TEST(ImageFile, SixteenBitGreyAndPaletteIndicesAreKept)
{
    // A 16-bit PGM against the 16-bit PNG of the same greys.
    const scene::ImagePixels pgm = read("formats16.pgm", "pgm", scene::PixelExpansion::Indices);
    const scene::ImagePixels png =
        read("formats16_grey.png", "png", scene::PixelExpansion::Indices);
    EXPECT_TRUE(pgm.sixteen);
    ASSERT_EQ(pgm.channels, 1);
    expectSamePixels(pgm, png, "16-bit PGM", 1);
    // Palette GIFs and Targas give their indices, which name the same colours.
    const scene::ImagePixels gif = read("formats.gif", "gif", scene::PixelExpansion::Indices);
    const scene::ImagePixels tga =
        read("formats_mapped.tga", "tga", scene::PixelExpansion::Indices);
    EXPECT_TRUE(gif.palette);
    EXPECT_TRUE(tga.palette);
    const scene::ImagePixels gifRgba = read("formats.gif", "gif");
    const scene::ImagePixels tgaRgba = read("formats_mapped.tga", "tga");
    // Two pixels of one index have one colour, in each file.
    for (const auto* pair : {&gif, &tga})
    {
        const scene::ImagePixels& rgba = pair == &gif ? gifRgba : tgaRgba;
        for (int i = 0; i < pair->width * pair->height; ++i)
        {
            for (int j = i + 1; j < pair->width * pair->height; j += 7)
            {
                const int xi = i % pair->width, yi = i / pair->width;
                const int xj = j % pair->width, yj = j / pair->width;
                if (pair->sample(xi, yi, 0) == pair->sample(xj, yj, 0))
                {
                    EXPECT_EQ(rgba.sample(xi, yi, 0), rgba.sample(xj, yj, 0));
                    EXPECT_EQ(rgba.sample(xi, yi, 2), rgba.sample(xj, yj, 2));
                }
            }
        }
    }
}

TEST(ImageFile, DamagedAndUnknownFilesAreErrors)
{
    const std::string dir = std::string(OSGPOV_BINARY_DIR) + "/tests/";
    const auto write = [&](const std::string& name, const std::string& bytes)
    {
        std::ofstream(dir + name, std::ios::binary) << bytes;
        return dir + name;
    };
    const std::pair<std::string, std::string> damaged[] = {
        {write("cut.ppm", "P6\n16 12\n255\nabc"), "ppm"},
        {write("huge.pgm", "P5\n99999 2\n255\n"), "pgm"},
        {write("nohead.pgm", "P5\n16"), "pgm"},
        {write("cut.tga", std::string("\0\0\x02\0\0\0\0\0\0\0\0\0\x10\0\x0c\0\x18\0", 18)), "tga"},
        {write("rle.tga", std::string("\0\0\x0a\0\0\0\0\0\0\0\0\0\x10\0\x0c\0\x18\0\x85", 19)),
         "tga"},
        {write("short.tga", "TGA"), "tga"},
        {write("not.gif", "GIF89a nonsense"), "gif"},
        {image("formats.png"), "gif"},
        {image("formats.png"), "iff"}};
    for (const auto& [path, kind] : damaged)
    {
        scene::ImagePixels pixels;
        std::string error;
        EXPECT_FALSE(scene::readImagePixels(path, kind, scene::PixelExpansion::Rgba, pixels, error))
            << path;
        EXPECT_FALSE(error.empty()) << path;
    }
    EXPECT_TRUE(scene::readsImageKind("tga"));
    EXPECT_FALSE(scene::readsImageKind("iff"));
}

TEST(ImageFile, PotFilesAreSixteenBitHeightsInTwoHalves)
{
    // povray 3.7's trace() of height_field { pot "mtmand.pot" } at three of its grid points
    // gave heights 62007, 64514 and 59662 (/ 65536): the left half's index the high byte, the
    // right half's the low one.
    scene::HeightGrid grid;
    std::string error;
    ASSERT_TRUE(scene::readPotHeights("/usr/share/povray-3.7/include/mtmand.pot", grid, error))
        << error;
    EXPECT_EQ(grid.width, 160);
    EXPECT_EQ(grid.depth, 120);
    EXPECT_EQ(grid.at(50, 119 - 60), 62007);
    EXPECT_EQ(grid.at(100, 119 - 30), 64514);
    EXPECT_EQ(grid.at(31, 119 - 90), 59662);
    // A GIF read as a height field gives its indices × 256.
    scene::HeightGrid gif;
    ASSERT_TRUE(scene::readImageHeights(image("formats.gif"), "gif", gif, error)) << error;
    const scene::ImagePixels indices = read("formats.gif", "gif", scene::PixelExpansion::Indices);
    EXPECT_EQ(gif.at(3, 11 - 2), indices.sample(3, 2, 0) * 256);
}
