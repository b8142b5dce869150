// SPDX-License-Identifier: MIT
#include "ImageMetrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace osgPov::compare;

namespace
{
RgbImage filled(int w, int h, std::uint8_t value)
{
    return RgbImage{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, value)};
}
} // namespace

TEST(ImageMetrics, IdenticalImagesHaveNoErrorAndCappedPsnr)
{
    const ImageMetrics m = compareImages(filled(4, 3, 77), filled(4, 3, 77));
    EXPECT_EQ(m.rmse, 0.0);
    EXPECT_EQ(m.meanAbsError, 0.0);
    EXPECT_EQ(m.maxAbsError, 0);
    EXPECT_EQ(m.shareOver8, 0.0);
    EXPECT_EQ(m.psnr, ImageMetrics::maxPsnr);
}

TEST(ImageMetrics, UniformOffsetGivesKnownFigures)
{
    // Every sample off by 10: RMSE 10, MAE 10, PSNR 20·log10(25.5) = 28.13 dB, all pixels > 8.
    const ImageMetrics m = compareImages(filled(5, 5, 100), filled(5, 5, 110));
    EXPECT_DOUBLE_EQ(m.rmse, 10.0);
    EXPECT_DOUBLE_EQ(m.meanAbsError, 10.0);
    EXPECT_EQ(m.maxAbsError, 10);
    EXPECT_DOUBLE_EQ(m.shareOver8, 1.0);
    EXPECT_NEAR(m.psnr, 20.0 * std::log10(25.5), 1e-12);
}

TEST(ImageMetrics, OneChannelOfOnePixel)
{
    // 2×2 image, one green sample off by 12: 12 samples in all.
    RgbImage a = filled(2, 2, 50);
    RgbImage b = a;
    b.pixels[4] = 62; // pixel 1, green
    const ImageMetrics m = compareImages(a, b);
    EXPECT_NEAR(m.rmse, std::sqrt(144.0 / 12.0), 1e-12);
    EXPECT_NEAR(m.meanAbsError, 1.0, 1e-12);
    EXPECT_EQ(m.maxAbsError, 12);
    EXPECT_DOUBLE_EQ(m.shareOver8, 0.25);
}

TEST(ImageMetrics, ThresholdIsMoreThanEightLevels)
{
    const ImageMetrics eight = compareImages(filled(1, 1, 0), filled(1, 1, 8));
    EXPECT_EQ(eight.shareOver8, 0.0);
    const ImageMetrics nine = compareImages(filled(1, 1, 0), filled(1, 1, 9));
    EXPECT_EQ(nine.shareOver8, 1.0);
}

TEST(ImageMetrics, SymmetricInItsArguments)
{
    RgbImage a = filled(3, 1, 10);
    RgbImage b = filled(3, 1, 200);
    b.pixels[0] = 0;
    const ImageMetrics ab = compareImages(a, b);
    const ImageMetrics ba = compareImages(b, a);
    EXPECT_EQ(ab.rmse, ba.rmse);
    EXPECT_EQ(ab.maxAbsError, 190);
}

TEST(ImageMetrics, SizeMismatchIsAnError)
{
    EXPECT_THROW(compareImages(filled(2, 2, 0), filled(2, 3, 0)), std::invalid_argument);
    RgbImage truncated = filled(2, 2, 0);
    truncated.pixels.pop_back();
    EXPECT_THROW(compareImages(filled(2, 2, 0), truncated), std::invalid_argument);
}

TEST(CoverageDifference, CountsPixelsCoveredInOnlyOneImage)
{
    RgbImage a = filled(4, 2, 0);
    RgbImage b = filled(4, 2, 0);
    EXPECT_EQ(coverageDifference(a, b), 0.0);
    a.pixels[0] = 200;         // pixel 0 covered in a only (by its red channel)
    b.pixels[3 * 5 + 2] = 128; // pixel 5 covered in b only (by its blue channel)
    a.pixels[3 * 6 + 1] = 127; // pixel 6: 127 is not above the threshold
    EXPECT_DOUBLE_EQ(coverageDifference(a, b), 2.0 / 8.0);
    EXPECT_DOUBLE_EQ(coverageDifference(b, a), 2.0 / 8.0);
    EXPECT_DOUBLE_EQ(coverageDifference(a, b, 100), 3.0 / 8.0);
}

TEST(DifferenceImage, ScalesAndClips)
{
    RgbImage a = filled(2, 1, 100);
    RgbImage b = filled(2, 1, 100);
    b.pixels[0] = 103; // 3 × 8 = 24
    b.pixels[3] = 0;   // 100 × 8 clips to 255
    const RgbImage d = differenceImage(a, b, 8);
    EXPECT_EQ(d.pixels[0], 24);
    EXPECT_EQ(d.pixels[1], 0);
    EXPECT_EQ(d.pixels[3], 255);
}
