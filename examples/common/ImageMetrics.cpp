// SPDX-License-Identifier: MIT
#include "ImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace osgPov::compare
{

void requireSameSize(const RgbImage& a, const RgbImage& b)
{
    const std::size_t expected = static_cast<std::size_t>(a.width) * a.height * 3;
    if (a.width != b.width || a.height != b.height || a.pixels.size() != expected ||
        b.pixels.size() != expected)
    {
        throw std::invalid_argument("images differ in size: " + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " and " + std::to_string(b.width) +
                                    "x" + std::to_string(b.height));
    }
}

ImageMetrics compareImages(const RgbImage& a, const RgbImage& b)
{
    requireSameSize(a, b);
    ImageMetrics m;
    const std::size_t pixelCount = static_cast<std::size_t>(a.width) * a.height;
    if (pixelCount == 0)
    {
        m.psnr = ImageMetrics::maxPsnr;
        return m;
    }
    double sumSquares = 0.0;
    double sumAbs = 0.0;
    std::size_t over8 = 0;
    for (std::size_t p = 0; p < pixelCount; ++p)
    {
        int worst = 0;
        for (std::size_t c = 0; c < 3; ++c)
        {
            const int d = std::abs(int(a.pixels[p * 3 + c]) - int(b.pixels[p * 3 + c]));
            sumSquares += double(d) * d;
            sumAbs += d;
            worst = std::max(worst, d);
        }
        m.maxAbsError = std::max(m.maxAbsError, worst);
        if (worst > 8)
        {
            ++over8;
        }
    }
    const double samples = double(pixelCount) * 3.0;
    m.rmse = std::sqrt(sumSquares / samples);
    m.meanAbsError = sumAbs / samples;
    m.shareOver8 = double(over8) / double(pixelCount);
    m.psnr = m.rmse > 0.0 ? std::min(ImageMetrics::maxPsnr, 20.0 * std::log10(255.0 / m.rmse))
                          : ImageMetrics::maxPsnr;
    return m;
}

double coverageDifference(const RgbImage& a, const RgbImage& b, int threshold)
{
    requireSameSize(a, b);
    const std::size_t pixelCount = static_cast<std::size_t>(a.width) * a.height;
    if (pixelCount == 0)
    {
        return 0.0;
    }
    auto covered = [threshold](const RgbImage& image, std::size_t p)
    {
        const std::uint8_t* rgb = &image.pixels[p * 3];
        return std::max({rgb[0], rgb[1], rgb[2]}) > threshold;
    };
    std::size_t differing = 0;
    for (std::size_t p = 0; p < pixelCount; ++p)
    {
        differing += covered(a, p) != covered(b, p) ? 1 : 0;
    }
    return double(differing) / double(pixelCount);
}

RgbImage differenceImage(const RgbImage& a, const RgbImage& b, int gain)
{
    requireSameSize(a, b);
    RgbImage out{a.width, a.height, std::vector<std::uint8_t>(a.pixels.size())};
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
    {
        const int d = std::abs(int(a.pixels[i]) - int(b.pixels[i])) * gain;
        out.pixels[i] = static_cast<std::uint8_t>(std::min(d, 255));
    }
    return out;
}

} // namespace osgPov::compare
