// SPDX-License-Identifier: MIT
// crand (pov-model.md §1.4): each light's diffuse intensity less a uniform random share of
// crand. POV-Ray draws it from its own random stream, which a rasterizer cannot replay, so the
// grain cannot match pixel for pixel (PSNR is meaningless here): instead the mean and the
// standard deviation of each surface's pixels, per channel, must match POV-Ray's render of
// tests/image/crand/crand.pov at 160×120. Measured: means within 0.13 of an 8-bit level,
// deviations within 1.4 %. Mutated renderings (crand left out, crand doubled) must fail.

#include "ImageCompare.h"
#include "ImageFiles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

using namespace osgPov::compare;
using namespace osgPov::imagetest;

namespace
{

struct Statistics
{
    double mean[3] = {0, 0, 0};
    double deviation[3] = {0, 0, 0};
};

Statistics statistics(const RgbImage& image, int x0, int x1, int y0, int y1)
{
    Statistics s;
    const double n = double(x1 - x0) * double(y1 - y0);
    for (int c = 0; c < 3; ++c)
    {
        double sum = 0.0, squares = 0.0;
        for (int y = y0; y < y1; ++y)
        {
            for (int x = x0; x < x1; ++x)
            {
                const double v = image.at(x, y, c);
                sum += v;
                squares += v * v;
            }
        }
        s.mean[c] = sum / n;
        s.deviation[c] = std::sqrt(std::max(0.0, squares / n - s.mean[c] * s.mean[c]));
    }
    return s;
}

/// Whether osgPov's grain has POV-Ray's mean and deviation on both surfaces; says where not.
testing::AssertionResult grainMatches(const std::string& name, const std::string& osgScene = {})
{
    const ComparisonReport r = compare("crand/crand.pov", name, osgScene);
    if (!r.ok)
    {
        return testing::AssertionFailure() << r.error;
    }
    const std::optional<RgbImage> pov = readRgbImage(outDir(name) + "/pov.png");
    const std::optional<RgbImage> osg = readRgbImage(outDir(name) + "/osg.png");
    if (!pov || !osg)
    {
        return testing::AssertionFailure() << "images not read";
    }
    // The two surfaces, each half of the view, five pixels clear of their edges.
    const int half = pov->width / 2;
    for (const int x0 : {5, half + 5})
    {
        const Statistics p = statistics(*pov, x0, x0 + half - 10, 5, pov->height - 5);
        const Statistics o = statistics(*osg, x0, x0 + half - 10, 5, osg->height - 5);
        for (int c = 0; c < 3; ++c)
        {
            if (!(std::abs(o.mean[c] - p.mean[c]) < 1.0) ||
                !(std::abs(o.deviation[c] / p.deviation[c] - 1.0) < 0.06))
            {
                return testing::AssertionFailure()
                       << "surface at x " << x0 << ", channel " << c << ": mean " << o.mean[c]
                       << " against " << p.mean[c] << ", deviation " << o.deviation[c]
                       << " against " << p.deviation[c];
            }
        }
    }
    return testing::AssertionSuccess();
}

std::string mutated(const std::string& from, const std::string& to, const std::string& name)
{
    std::ifstream in(std::string(OSGPOV_SOURCE_DIR) + "/tests/image/crand/crand.pov");
    std::stringstream text;
    text << in.rdbuf();
    std::string source = text.str();
    const std::size_t at = source.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos)
    {
        source.replace(at, from.size(), to);
    }
    // Beside the comparison's folder, which the comparison empties first.
    std::filesystem::create_directories(outDir(name + "-scene"));
    const std::string path = outDir(name + "-scene") + "/mutated.pov";
    std::ofstream(path) << source;
    return path;
}

} // namespace

TEST(CrandImage, GrainHasPovRaysMeanAndDeviation)
{
    EXPECT_TRUE(grainMatches("crand"));
}

TEST(CrandImage, WrongGrainIsCaught)
{
    EXPECT_FALSE(
        grainMatches("crand-wrong-ignored",
                     mutated("finish { crand 0.3", "finish { crand 0", "crand-wrong-ignored")));
    EXPECT_FALSE(
        grainMatches("crand-wrong-doubled",
                     mutated("finish { crand 0.1", "finish { crand 0.2", "crand-wrong-doubled")));
}
