// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace osgPov::compare
{

/// An 8-bit RGB image, 3 bytes per pixel, rows in one fixed order (whichever both compared
/// images share).
struct RgbImage
{
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;

    std::uint8_t at(int x, int y, int channel) const
    {
        return pixels[(static_cast<std::size_t>(y) * width + x) * 3 + channel];
    }
};

/// Error between two images of the same size, in 8-bit levels (0–255).
struct ImageMetrics
{
    /// 20·log10(255 / RMSE); capped at maxPsnr for identical images.
    double psnr = 0.0;
    double rmse = 0.0;
    double meanAbsError = 0.0;
    int maxAbsError = 0;
    /// Share (0–1) of pixels where some channel differs by more than 8 levels.
    double shareOver8 = 0.0;

    static constexpr double maxPsnr = 100.0;
};

/// Throws std::invalid_argument unless both images have the same size and full pixel arrays.
void requireSameSize(const RgbImage& a, const RgbImage& b);

/// Compares every channel of every pixel. Sizes must match (throws std::invalid_argument).
ImageMetrics compareImages(const RgbImage& a, const RgbImage& b);

/// Coverage masks: a pixel is covered when some channel exceeds `threshold`. The share (0–1)
/// of pixels covered in one image and not in the other: the silhouette error of shapes drawn
/// in a flat colour on black.
double coverageDifference(const RgbImage& a, const RgbImage& b, int threshold = 127);

/// |a − b| per channel, multiplied by `gain` and clipped to 255, so small errors show.
RgbImage differenceImage(const RgbImage& a, const RgbImage& b, int gain);

} // namespace osgPov::compare
