// SPDX-License-Identifier: MIT
// outputEncodingFor() and OutputEncoding: POV-Ray 3.7's gamma cases (pov-model.md §3).
#include "scene/OutputEncoding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

using namespace osgPov;

namespace
{

/// A scene header: `#version` (nullopt: none written) and `assumed_gamma` (nullopt: none).
scene::Scene sceneWith(std::optional<double> version, std::optional<double> assumedGamma)
{
    scene::Scene s;
    if (version)
    {
        s.version.value = static_cast<int>(std::lround(*version * 100.0));
        s.version.set = true;
    }
    s.globals.assumedGamma = assumedGamma;
    return s;
}

double srgbEncode(double x)
{
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

int quantise(double v)
{
    return static_cast<int>(std::floor(255.0 * v + 0.5));
}

} // namespace

TEST(OutputEncoding, Version37WithGammaOneIsSrgb)
{
    const scene::OutputEncoding e = scene::outputEncodingFor(sceneWith(3.7, 1.0));
    EXPECT_TRUE(e.gammaHandling);
    EXPECT_FALSE(e.legacyTransparency);
    EXPECT_EQ(e.encode8(0.5), 188);
    EXPECT_NEAR(e.encode(0.5), srgbEncode(0.5), 1e-12);
    EXPECT_NEAR(e.encode(0.5), 0.7354, 1e-4);
}

TEST(OutputEncoding, Version37WithoutGammaImpliesOne)
{
    const scene::OutputEncoding e = scene::outputEncodingFor(sceneWith(3.7, std::nullopt));
    EXPECT_TRUE(e.gammaHandling);
    EXPECT_EQ(e.workingGamma, 1.0);
    EXPECT_EQ(e.encode8(0.5), 188);
}

TEST(OutputEncoding, Version37WithGamma22)
{
    const scene::OutputEncoding e = scene::outputEncodingFor(sceneWith(3.7, 2.2));
    EXPECT_EQ(e.encode8(0.5), 128);
    EXPECT_NEAR(e.encode(0.5), srgbEncode(std::pow(0.5, 2.2)), 1e-12);
}

TEST(OutputEncoding, Version36WithoutGammaIsRaw)
{
    const scene::OutputEncoding e = scene::outputEncodingFor(sceneWith(3.6, std::nullopt));
    EXPECT_FALSE(e.gammaHandling);
    EXPECT_TRUE(e.legacyTransparency);
    EXPECT_EQ(e.encode8(0.5), 128);
    EXPECT_DOUBLE_EQ(e.encode(0.3), 0.3);
}

TEST(OutputEncoding, Version36WithGammaOneIsSrgb)
{
    const scene::OutputEncoding e = scene::outputEncodingFor(sceneWith(3.6, 1.0));
    EXPECT_TRUE(e.gammaHandling);
    EXPECT_TRUE(e.legacyTransparency); // the 3.6 rules stay for everything but the output
    EXPECT_EQ(e.encode8(0.5), 188);
}

TEST(OutputEncoding, NoVersionIsTreatedAs362WithoutGamma)
{
    scene::Scene s; // as the parser leaves it without #version
    EXPECT_EQ(s.version.value, 362);
    EXPECT_FALSE(s.version.set);
    const scene::OutputEncoding e = scene::outputEncodingFor(s);
    EXPECT_FALSE(e.gammaHandling);
    EXPECT_TRUE(e.legacyTransparency);
    EXPECT_EQ(e.encode8(0.5), 128);
}

TEST(OutputEncoding, NoVersionButColorsIncIsVersion37)
{
    // colors.inc runs `#version` (saving and restoring 3.7), which marks the version as set.
    scene::Scene s;
    s.version.value = 370;
    s.version.set = true;
    EXPECT_EQ(scene::outputEncodingFor(s).encode8(0.5), 188);
}

TEST(OutputEncoding, NoVersionWithGammaOneIsSrgb)
{
    const scene::OutputEncoding e = scene::outputEncodingFor(sceneWith(std::nullopt, 1.0));
    EXPECT_TRUE(e.gammaHandling);
    EXPECT_EQ(e.encode8(0.5), 188);
}

TEST(OutputEncoding, Gamma22EncodesPointThreeTo75)
{
    // Measured with povray 3.7: assumed_gamma 2.2, pigment 0.3 → 75.
    const scene::OutputEncoding e = scene::outputEncodingFor(sceneWith(3.7, 2.2));
    EXPECT_EQ(e.encode8(0.3), 75);
    EXPECT_EQ(e.encode8(0.3), quantise(srgbEncode(std::pow(0.3, 2.2))));
}

TEST(OutputEncoding, Gamma18EncodesPointThreeTo95)
{
    const scene::OutputEncoding e = scene::outputEncodingFor(sceneWith(3.7, 1.8));
    EXPECT_EQ(e.encode8(0.3), 95);
    EXPECT_EQ(e.encode8(0.3), quantise(srgbEncode(std::pow(0.3, 1.8))));
}

TEST(OutputEncoding, GammaWithinOnePercentOfOneIsNeutral)
{
    // pov-model.md §3.1: a working gamma within ±1 % of 1 counts as linear, so 1.005 writes
    // what 1.0 writes (a true 0.5^1.005 would quantise to 187).
    for (const double g : {0.995, 1.005, 1.009})
    {
        const scene::OutputEncoding e = scene::outputEncodingFor(sceneWith(3.7, g));
        EXPECT_EQ(e.encode8(0.5), 188) << "assumed_gamma " << g;
        EXPECT_NEAR(e.encode(0.5), srgbEncode(0.5), 1e-12) << "assumed_gamma " << g;
    }
    // Outside the tolerance the power law applies.
    const scene::OutputEncoding e = scene::outputEncodingFor(sceneWith(3.7, 1.05));
    EXPECT_NEAR(e.encode(0.5), srgbEncode(std::pow(0.5, 1.05)), 1e-12);
}

TEST(OutputEncoding, AssumedGammaSrgbIsNeutral)
{
    scene::Scene s = sceneWith(3.7, 2.2); // what the parser stores for `assumed_gamma srgb`
    s.globals.assumedGammaIsSrgb = true;
    const scene::OutputEncoding e = scene::outputEncodingFor(s);
    EXPECT_TRUE(e.gammaHandling);
    EXPECT_TRUE(e.workingIsSrgb);
    EXPECT_DOUBLE_EQ(e.encode(0.3), 0.3);
    EXPECT_DOUBLE_EQ(e.encode(0.5), 0.5);
    EXPECT_EQ(e.encode8(0.5), 128);
    EXPECT_EQ(e.encode8(0.3), quantise(0.3));
}

TEST(OutputEncoding, SrgbCurveHasLinearToe)
{
    scene::OutputEncoding e; // gamma on, G = 1
    EXPECT_NEAR(e.encode(0.002), 12.92 * 0.002, 1e-15);
    EXPECT_NEAR(e.encode(0.0031308), 12.92 * 0.0031308, 1e-12);
    EXPECT_NEAR(e.encode(0.01), 1.055 * std::pow(0.01, 1.0 / 2.4) - 0.055, 1e-12);
    EXPECT_EQ(e.encode8(0.0), 0);
    EXPECT_EQ(e.encode8(1.0), 255);
}

TEST(OutputEncoding, NonFiniteAndOutOfRangeClipSafely)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    scene::OutputEncoding legacy;
    legacy.gammaHandling = false;
    scene::OutputEncoding gamma22;
    gamma22.workingGamma = 2.2;
    for (const scene::OutputEncoding& e : {scene::OutputEncoding{}, legacy, gamma22})
    {
        EXPECT_EQ(e.encode8(nan), 0);
        EXPECT_EQ(e.encode8(-inf), 0);
        EXPECT_EQ(e.encode8(inf), 255);
        EXPECT_EQ(e.encode8(-0.5), 0);
        EXPECT_EQ(e.encode8(-1e300), 0);
        EXPECT_EQ(e.encode8(2.0), 255);
        EXPECT_EQ(e.encode8(1e300), 255);
        for (const double v : {nan, inf, -inf, -0.5, 2.0})
        {
            const double out = e.encode(v);
            EXPECT_FALSE(std::isnan(out));
            EXPECT_GE(out, 0.0);
            EXPECT_LE(out, 1.0);
        }
    }
}
