// SPDX-License-Identifier: MIT
#include "Flip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <utility>

using namespace osgPov::compare;

namespace
{
RgbImage filled(int w, int h, std::uint8_t value)
{
    return RgbImage{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, value)};
}

void setPixel(RgbImage& image, int x, int y, std::uint8_t value)
{
    for (int c = 0; c < 3; ++c)
    {
        image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 3 + c] = value;
    }
}

/// Reproducible values in [−1, 1] (a 32-bit LCG), so the noise tests do not depend on a
/// library's generator.
class Noise
{
public:
    double next()
    {
        state_ = state_ * 1664525u + 1013904223u;
        return double(state_ >> 8) / double(1u << 23) - 1.0;
    }

private:
    std::uint32_t state_ = 12345u;
};

/// Every channel of every pixel independently random in 0–255.
RgbImage randomImage(int w, int h, Noise& noise)
{
    RgbImage image = filled(w, h, 0);
    for (std::uint8_t& v : image.pixels)
    {
        v = static_cast<std::uint8_t>(std::lround((noise.next() + 1.0) * 127.5));
    }
    return image;
}

/// A vertical step edge: `dark` left of column `edge`, `bright` from it on.
RgbImage stepEdge(int w, int h, int edge, std::uint8_t dark, std::uint8_t bright)
{
    RgbImage image = filled(w, h, dark);
    for (int y = 0; y < h; ++y)
    {
        for (int x = edge; x < w; ++x)
        {
            setPixel(image, x, y, bright);
        }
    }
    return image;
}

float errorAt(const FlipResult& r, int x, int y)
{
    return r.error[static_cast<std::size_t>(y) * r.width + x];
}

// cmax by hand, from the formulas (linear RGB → XYZ with the reference's matrix, D65 white
// = its row sums (0.950429, 1, 1.088900), CIELAB, Hunt: a, b × 0.01·L):
//   green (0,1,0): XYZ/white = (0.376242, 0.715183, 0.109466), cube roots (0.721920,
//     0.894278, 0.478365): L = 87.7362, a = −86.1787, b = 83.1826; Hunt a = −75.6099,
//     b = 72.9812.
//   blue (0,0,1): XYZ/white = (0.189862, 0.072180, 0.872782), cube roots (0.574751,
//     0.416364, 0.955657): L = 32.2982, a = 79.1936, b = −107.8586; Hunt a = 25.5781,
//     b = −34.8364.
//   HyAB = |87.7362 − 32.2982| + √(101.1880² + 107.8176²) = 55.4380 + 147.8636 = 203.3017;
//   cmax = 203.3017^0.7 = 41.2761, and the knee pc·cmax = 16.5104.
constexpr double handCmax = 41.2761;

/// The colour pipeline straight from the paper's formulas, slowly: each channel filtered with
/// the full 2D kernel (no separation), edges replicated, in double precision, with the
/// reference's published XYZ→RGB inverse rather than one computed. An independent check of
/// the separable filtering and of the clamp back into the RGB cube.
namespace direct
{
using Vec3 = std::array<double, 3>;
constexpr double pi = 3.14159265358979323846;
constexpr double toXyz[3][3] = {
    {10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0},
    {2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0},
    {1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0}};
constexpr double toRgb[3][3] = {{3.241003275, -1.537398934, -0.498615861},
                                {-0.969224334, 1.875930071, 0.041554224},
                                {0.055639423, -0.204011202, 1.057148933}};
constexpr Vec3 white = {0.950428545, 1.0, 1.088900371};

Vec3 times(const double m[3][3], const Vec3& v)
{
    Vec3 r{};
    for (int i = 0; i < 3; ++i)
    {
        r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
    }
    return r;
}

Vec3 ycxcz(const RgbImage& image, int x, int y)
{
    Vec3 rgb{};
    for (int c = 0; c < 3; ++c)
    {
        const double v = image.at(x, y, c) / 255.0;
        rgb[c] = v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    }
    const Vec3 xyz = times(toXyz, rgb);
    const double nx = xyz[0] / white[0], ny = xyz[1] / white[1], nz = xyz[2] / white[2];
    return {116.0 * ny - 16.0, 500.0 * (nx - ny), 200.0 * (ny - nz)};
}

/// The paper's eq. 2 at (dx, dy) pixels; (a1, b1, a2, b2) per channel from its Table 1.
double csf(int channel, int dx, int dy, double ppd)
{
    constexpr double p[3][4] = {
        {1.0, 0.0047, 0.0, 1e-5}, {1.0, 0.0053, 0.0, 1e-5}, {34.1, 0.04, 13.5, 0.025}};
    const double r2 = (double(dx) * dx + double(dy) * dy) / (ppd * ppd);
    const double* q = p[channel];
    return q[0] * std::sqrt(pi / q[1]) * std::exp(-pi * pi * r2 / q[1]) +
           q[2] * std::sqrt(pi / q[3]) * std::exp(-pi * pi * r2 / q[3]);
}

Vec3 huntLabOfFiltered(const RgbImage& image, int x, int y, double ppd, int radius)
{
    Vec3 filtered{};
    for (int c = 0; c < 3; ++c)
    {
        double weighted = 0.0, weights = 0.0;
        for (int dy = -radius; dy <= radius; ++dy)
        {
            for (int dx = -radius; dx <= radius; ++dx)
            {
                const int sx = std::clamp(x + dx, 0, image.width - 1);
                const int sy = std::clamp(y + dy, 0, image.height - 1);
                const double k = csf(c, dx, dy, ppd);
                weighted += k * ycxcz(image, sx, sy)[c];
                weights += k;
            }
        }
        filtered[c] = weighted / weights;
    }
    const double fy = (filtered[0] + 16.0) / 116.0;
    const Vec3 xyz = {(fy + filtered[1] / 500.0) * white[0], fy * white[1],
                      (fy - filtered[2] / 200.0) * white[2]};
    Vec3 rgb = times(toRgb, xyz);
    for (double& v : rgb)
    {
        v = std::clamp(v, 0.0, 1.0);
    }
    const Vec3 back = times(toXyz, rgb);
    Vec3 f{};
    for (int i = 0; i < 3; ++i)
    {
        const double t = back[i] / white[i];
        const double d = 6.0 / 29.0;
        f[i] = t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
    }
    const double l = 116.0 * f[1] - 16.0;
    return {l, 0.01 * l * 500.0 * (f[0] - f[1]), 0.01 * l * 200.0 * (f[1] - f[2])};
}

double colorError(const RgbImage& a, const RgbImage& b, int x, int y, double ppd, int radius)
{
    const Vec3 p = huntLabOfFiltered(a, x, y, ppd, radius);
    const Vec3 q = huntLabOfFiltered(b, x, y, ppd, radius);
    const double e = std::pow(std::abs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]), 0.7);
    const double knee = 0.4 * handCmax;
    return e < knee ? 0.95 * e / knee : 0.95 + (e - knee) / (handCmax - knee) * 0.05;
}
} // namespace direct
} // namespace

TEST(Flip, IdenticalImagesHaveNoErrorAnywhere)
{
    Noise noise;
    const RgbImage image = randomImage(40, 30, noise);
    const FlipResult r = computeFlip(image, image);
    ASSERT_EQ(r.width, 40);
    ASSERT_EQ(r.height, 30);
    ASSERT_EQ(r.error.size(), 40u * 30u);
    for (float e : r.error)
    {
        ASSERT_EQ(e, 0.0f);
    }
    EXPECT_EQ(r.mean, 0.0);
    EXPECT_EQ(r.max, 0.0);
}

TEST(Flip, MaxColorDifferenceIsGreenAgainstBlue)
{
    EXPECT_NEAR(detail::maxColorDifference(), handCmax, 1e-3);
}

TEST(Flip, BlackAgainstWhiteMatchesTheColourPipelineByHand)
{
    // Uniform images come out of filters normalised to sum 1 (edges replicated) unchanged,
    // and give no features (every detector's weights sum to 0), so ΔE = ΔE_c^1:
    //   white: L = 100, a = b = 0 (its XYZ is the reference white); black: L = 0.
    //   HyAB = 100, raised to 0.7: 10^1.4 = 25.1189, above the knee 16.5104, so
    //   ΔE_c = 0.95 + (25.1189 − 16.5104) / (41.2761 − 16.5104) · 0.05 = 0.967380.
    const FlipResult r = computeFlip(filled(12, 9, 0), filled(12, 9, 255));
    for (float e : r.error)
    {
        ASSERT_NEAR(e, 0.967380, 1e-4);
    }
    EXPECT_NEAR(r.mean, 0.967380, 1e-4);
    EXPECT_NEAR(r.max, 0.967380, 1e-4);
}

TEST(Flip, BlackAgainstMidGreyFallsBelowTheKnee)
{
    // sRGB 128 is linear ((128/255 + 0.055)/1.055)^2.4 = 0.215861, a neutral grey, so
    // L = 116 · 0.215861^(1/3) − 16 = 53.5850, a = b = 0. HyAB = 53.5850, raised to 0.7:
    // 16.2304, below the knee 16.5104, so ΔE_c = 0.95 · 16.2304 / 16.5104 = 0.933889.
    const FlipResult r = computeFlip(filled(7, 7, 0), filled(7, 7, 128));
    for (float e : r.error)
    {
        ASSERT_NEAR(e, 0.933889, 1e-4);
    }
}

TEST(Flip, UniformImagesHaveNoFeatureDifference)
{
    for (float f : detail::featureDifference(filled(10, 10, 0), filled(10, 10, 255)))
    {
        // Not exactly 0: the float detector weights sum to 0 only to about 1e-7, and the
        // square root (qf = 0.5) lifts that to about 3e-4.
        ASSERT_LT(f, 1e-3f);
    }
}

TEST(Flip, StepEdgeGivesTheFullEdgeResponse)
{
    // Black left of column 16, white (luminance 1) from it on, against all black. At columns
    // 15 and 16 the edge detector's negative weights (all of them on one side of its centre,
    // summing to −1) fall on white and its positive ones on black: response −1 along x, 0
    // along y (every row alike), so |Δedge| = 1. |Δpoint| ≤ 1, as the point detector's
    // positive weights sum to 1 and luminance stays in [0, 1]; so ΔE_f = (1/√2)^0.5 =
    // 0.840896.
    const std::vector<float> f =
        detail::featureDifference(stepEdge(32, 6, 16, 0, 255), filled(32, 6, 0));
    for (int x : {15, 16})
    {
        EXPECT_NEAR(f[3 * 32 + x], 0.840896, 1e-5) << x;
    }
    // At column 14 the weight one pixel from the centre falls on black. σ = 0.5 · 0.082 ·
    // 67.0206 = 2.74785, 2σ² = 15.1013; the weights i·exp(−i²/2σ²), i = 1…9: 0.93593,
    // 1.53460, 1.65308, 1.38650, 0.95500, 0.55314, 0.27285, 0.11549, 0.04215, sum 7.44873.
    // |Δedge| = 1 − 0.93593 / 7.44873 = 0.874351. The point response there is 0.5 (its
    // positive weights beyond 2σ on one side) minus the share of the negative weights at
    // i = 2, so below 0.5: ΔE_f = (0.874351/√2)^0.5 = 0.786295.
    EXPECT_NEAR(f[3 * 32 + 14], 0.786295, 1e-5);
    EXPECT_EQ(f[3 * 32 + 2], 0.0f); // black in both, farther than 9 pixels from the edge

    // Features see luminance only: a pure red edge has Y = 2613072/12288897 = 0.212637, so
    // ΔE_f = (0.212637/√2)^0.5 = 0.387759 at the edge.
    RgbImage red = filled(32, 6, 0);
    for (int y = 0; y < 6; ++y)
    {
        for (int x = 16; x < 32; ++x)
        {
            red.pixels[(static_cast<std::size_t>(y) * 32 + x) * 3] = 255;
        }
    }
    EXPECT_NEAR(detail::featureDifference(red, filled(32, 6, 0))[3 * 32 + 16], 0.387759, 1e-5);
}

TEST(Flip, SinglePointGivesThePointResponse)
{
    // One white pixel on black, against black. With σ = 2.74785 (1/σ² = 0.132439) the
    // Gaussian exp(−i²/2σ²), i = 0…9: 1, 0.93593, 0.76730, 0.55103, 0.34663, 0.19100,
    // 0.09219, 0.03898, 0.01444, 0.00468, sums to G = 6.88433 over −9…9. The point weights
    // (i²/σ² − 1)·exp(−i²/2σ²) are negative for |i| ≤ 2: −1, −0.81197, −0.36082, in all
    // −3.34558. At the white pixel only the centre weight meets it: along x and along y
    // alike (−1/3.34558)·(1/6.88433) = −0.0434164; the edge detector's centre weight is 0.
    // So |Δpoint| = √2 · 0.0434164 and ΔE_f = 0.0434164^0.5 = 0.208369.
    RgbImage point = filled(25, 25, 0);
    setPixel(point, 12, 12, 255);
    EXPECT_NEAR(detail::featureDifference(point, filled(25, 25, 0))[12 * 25 + 12], 0.208369, 1e-5);
}

TEST(Flip, ColourPipelineMatchesTheDirect2DFilter)
{
    // Saturated colours against random ones: the blue-yellow channel blurs far more than
    // the achromatic one, so filtered colours leave the RGB cube and the clamp matters.
    Noise noise;
    RgbImage reference = randomImage(23, 19, noise);
    for (std::uint8_t& v : reference.pixels)
    {
        v = v < 128 ? 0 : 255;
    }
    const RgbImage test = randomImage(23, 19, noise);
    // Radii by hand: 3 · √(0.04 / 2π²) · ppd = 0.135047 · ppd, rounded up.
    for (const auto& [ppd, radius] : {std::pair{67.0206, 10}, std::pair{20.0, 3}})
    {
        ASSERT_EQ(detail::colorFilterRadius(ppd), radius);
        const std::vector<float> color = detail::colorDifference(reference, test, {ppd});
        for (const auto& [x, y] :
             {std::pair{0, 0}, {22, 18}, {11, 9}, {3, 15}, {20, 2}, {7, 7}, {16, 12}})
        {
            EXPECT_NEAR(color[static_cast<std::size_t>(y) * 23 + x],
                        direct::colorError(reference, test, x, y, ppd, radius), 2e-4)
                << ppd << " ppd at " << x << ", " << y;
        }
    }
}

TEST(Flip, SymmetricInReferenceAndTest)
{
    // HyAB (|ΔL| + |Δ(a,b)|) and the feature term (|Δedge|, |Δpoint|) depend on their two
    // images only through absolute differences, so swapping them changes nothing, exactly.
    Noise noise;
    const RgbImage a = randomImage(33, 21, noise);
    const RgbImage b = randomImage(33, 21, noise);
    const FlipResult ab = computeFlip(a, b);
    const FlipResult ba = computeFlip(b, a);
    ASSERT_EQ(ab.error.size(), ba.error.size());
    for (std::size_t i = 0; i < ab.error.size(); ++i)
    {
        ASSERT_EQ(ab.error[i], ba.error[i]) << "pixel " << i;
    }
    EXPECT_GT(ab.mean, 0.0);
}

TEST(Flip, FilterRadiiAtThePapersDistance)
{
    // Colour: 3 · √(0.04 / 2π²) · 67.02 = 3 · 0.045016 · 67.02 = 9.05 → 10 pixels.
    // Features: 3 · 0.5 · 0.082 · 67.02 = 8.24 → 9 pixels.
    EXPECT_EQ(detail::colorFilterRadius(FlipOptions{}.pixelsPerDegree), 10);
    EXPECT_EQ(detail::featureFilterRadius(FlipOptions{}.pixelsPerDegree), 9);
    EXPECT_NEAR(FlipOptions{}.pixelsPerDegree, 67.0206, 1e-4);
}

TEST(Flip, SinglePixelChangeStaysWithinTheFilterRadius)
{
    // Both filters reach 10 pixels at most (see FilterRadiiAtThePapersDistance), so a
    // pixel farther than that (in x or y) from the change sees identical neighbourhoods.
    const int size = 48, cx = 20, cy = 27, reach = 10;
    const RgbImage reference = filled(size, size, 128);
    RgbImage test = reference;
    setPixel(test, cx, cy, 255);
    const FlipResult r = computeFlip(reference, test);
    EXPECT_GT(errorAt(r, cx, cy), 0.1f);
    EXPECT_EQ(errorAt(r, cx, cy), float(r.max));
    EXPECT_GT(errorAt(r, cx + 2, cy), 0.0f);
    for (int y = 0; y < size; ++y)
    {
        for (int x = 0; x < size; ++x)
        {
            if (std::max(std::abs(x - cx), std::abs(y - cy)) > reach)
            {
                ASSERT_EQ(errorAt(r, x, y), 0.0f) << x << ", " << y;
            }
        }
    }
}

TEST(Flip, MoreNoiseGivesALargerMean)
{
    // The same noise pattern, scaled: each step makes every pixel's difference larger.
    const RgbImage reference = filled(64, 48, 128);
    double previous = 0.0;
    for (double amplitude : {2.0, 8.0, 32.0, 100.0})
    {
        Noise noise;
        RgbImage test = reference;
        for (std::uint8_t& v : test.pixels)
        {
            v = static_cast<std::uint8_t>(std::lround(128.0 + amplitude * noise.next()));
        }
        const double mean = computeFlip(reference, test).mean;
        EXPECT_GT(mean, previous) << "amplitude " << amplitude;
        previous = mean;
    }
}

TEST(Flip, ShiftIsLessVisibleFromFarther)
{
    // More pixels per degree: each pixel subtends less of the eye, and both the colour
    // filters and the detectors span more pixels, so a one-pixel shift of an edge is
    // smoothed over more of them and its peak error falls. (The mean over a fixed grid of
    // pixels is no measure here: the error spreads over more pixels, and the concave qc
    // exponent makes the spread-out sum larger.)
    const RgbImage reference = stepEdge(96, 16, 48, 30, 220);
    const RgbImage test = stepEdge(96, 16, 49, 30, 220);
    double previous = 2.0;
    for (double ppd : {15.0, 30.0, 67.0, 140.0})
    {
        const double peak = computeFlip(reference, test, FlipOptions{ppd}).max;
        EXPECT_LT(peak, previous) << ppd << " pixels per degree";
        previous = peak;
    }
}

TEST(Flip, ShiftedEdgeHasAFeatureContribution)
{
    // The edge lies between columns 19 and 20 in the reference, 20 and 21 in the test. The
    // one pixel that changed, column 20, lies midway between the two, so it sees the same
    // edge strength in both; its neighbours 19 and 21 see the edge nearer in one image than
    // in the other, and there the features raise the error above the colour term's.
    const RgbImage reference = stepEdge(40, 20, 20, 40, 200);
    const RgbImage test = stepEdge(40, 20, 21, 40, 200);
    const FlipResult r = computeFlip(reference, test);
    const std::vector<float> color = detail::colorDifference(reference, test);
    const std::vector<float> features = detail::featureDifference(reference, test);
    for (int x : {19, 21})
    {
        const std::size_t p = 10 * 40 + x;
        EXPECT_GT(features[p], 0.1f) << x;
        EXPECT_GT(color[p], 0.0f) << x;
        EXPECT_LT(color[p], 1.0f) << x;
        EXPECT_GT(r.error[p], color[p] + 0.05f) << x;
    }
    for (std::size_t i = 0; i < r.error.size(); ++i)
    {
        // ΔE = ΔE_c^(1 − ΔE_f) at every pixel.
        ASSERT_NEAR(r.error[i], std::pow(double(color[i]), 1.0 - double(features[i])), 1e-6);
    }
}

TEST(Flip, RemapPutsTheKneeAtPt)
{
    const double cmax = detail::maxColorDifference();
    EXPECT_DOUBLE_EQ(detail::remapColorError(detail::pc * cmax), detail::pt);
    EXPECT_DOUBLE_EQ(detail::remapColorError(0.0), 0.0);
    EXPECT_DOUBLE_EQ(detail::remapColorError(0.5 * detail::pc * cmax), 0.5 * detail::pt);
    EXPECT_DOUBLE_EQ(detail::remapColorError(cmax), 1.0);
    EXPECT_DOUBLE_EQ(detail::pc, 0.4);
    EXPECT_DOUBLE_EQ(detail::pt, 0.95);
    EXPECT_DOUBLE_EQ(detail::qc, 0.7);
    EXPECT_DOUBLE_EQ(detail::qf, 0.5);
}

TEST(Flip, EmptyImagesHaveZeroMean)
{
    const FlipResult r = computeFlip(filled(0, 0, 0), filled(0, 0, 0));
    EXPECT_TRUE(r.error.empty());
    EXPECT_EQ(r.mean, 0.0);
    EXPECT_EQ(r.max, 0.0);
}

TEST(Flip, SizeMismatchAndBadDistanceAreErrors)
{
    EXPECT_THROW(computeFlip(filled(2, 2, 0), filled(2, 3, 0)), std::invalid_argument);
    RgbImage truncated = filled(2, 2, 0);
    truncated.pixels.pop_back();
    EXPECT_THROW(computeFlip(filled(2, 2, 0), truncated), std::invalid_argument);
    EXPECT_THROW(computeFlip(filled(2, 2, 0), filled(2, 2, 0), FlipOptions{0.0}),
                 std::invalid_argument);
    EXPECT_THROW(detail::colorDifference(filled(2, 2, 0), filled(3, 2, 0)), std::invalid_argument);
}

TEST(FlipHeatMap, MapsTheEndsAndMiddleOfMagma)
{
    // Magma's first entry (0.001462, 0.000466, 0.013866) · 255 → (0, 0, 4); its last
    // (0.987053, 0.991438, 0.749504) → (252, 253, 191); its middle, entry 128 (0.716387,
    // 0.214982, 0.475290) → (183, 55, 121). Out-of-range errors clamp to the ends.
    FlipResult r;
    r.width = 5;
    r.height = 1;
    r.error = {0.0f, 1.0f, 0.5f, -0.5f, 2.0f};
    const RgbImage map = flipHeatMap(r);
    ASSERT_EQ(map.width, 5);
    ASSERT_EQ(map.height, 1);
    ASSERT_EQ(map.pixels.size(), 15u);
    const std::vector<std::uint8_t> expected = {0,   0, 4, 252, 253, 191, 183, 55,
                                                121, 0, 0, 4,   252, 253, 191};
    EXPECT_EQ(map.pixels, expected);
}

TEST(FlipHeatMap, SameSizeAsTheImages)
{
    const FlipResult r = computeFlip(filled(13, 6, 10), filled(13, 6, 240));
    const RgbImage map = flipHeatMap(r);
    EXPECT_EQ(map.width, 13);
    EXPECT_EQ(map.height, 6);
    EXPECT_EQ(map.pixels.size(), 13u * 6u * 3u);
}
