// SPDX-License-Identifier: MIT
// POV-Ray 3.7's pigment patterns as scene/Pattern.h implements them. Every expected value below
// was printed by povray 3.7.0 itself; the comment on each names the probe scene that printed it.
// The noise patterns are checked against a live povray in NoiseTest.cpp.
#include "scene/Pattern.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

using namespace osgPov;
using scene::Color;
using scene::ColorMapEntry;
using scene::Pattern;
using scene::PatternKind;
using scene::PigmentPattern;
using scene::Wave;

namespace
{

/// povray prints pattern values with 16 decimals.
constexpr double valueEps = 1e-12;
/// povray keeps colours in 32-bit floats, so its colours match a double computation to ~1e-7.
constexpr double colorEps = 1e-6;

Pattern make(PatternKind kind)
{
    Pattern p;
    p.kind = kind;
    return p;
}

Pattern gradient(const glm::dvec3& v)
{
    Pattern p = make(PatternKind::Gradient);
    p.gradient = v;
    return p;
}

Pattern gradientX(Wave wave, double frequency = 1.0, double phase = 0.0)
{
    Pattern p = gradient({1, 0, 0});
    p.wave = wave;
    p.frequency = frequency;
    p.phase = phase;
    return p;
}

/// What `function { pattern { ... } }` prints: the list index, or the map pattern's value after
/// frequency, phase and wave.
double functionValue(const Pattern& p, const glm::dvec3& point)
{
    const double raw = scene::patternValue(p, point);
    return scene::listSize(p.kind) > 0 ? raw : scene::mapInput(p, raw);
}

Color rgbft(double r, double g, double b, double f = 0.0, double t = 0.0)
{
    Color c;
    c.rgb = {r, g, b};
    c.filter = f;
    c.transmit = t;
    return c;
}

void expectColorNear(const Color& actual, const Color& expected, double tolerance = colorEps)
{
    EXPECT_NEAR(actual.rgb.r, expected.rgb.r, tolerance);
    EXPECT_NEAR(actual.rgb.g, expected.rgb.g, tolerance);
    EXPECT_NEAR(actual.rgb.b, expected.rgb.b, tolerance);
    EXPECT_NEAR(actual.filter, expected.filter, tolerance);
    EXPECT_NEAR(actual.transmit, expected.transmit, tolerance);
}

PigmentPattern pigment(const Pattern& p, std::vector<ColorMapEntry> map = {},
                       std::vector<Color> list = {})
{
    PigmentPattern pp;
    pp.pattern = p;
    pp.colorMap = std::move(map);
    pp.list = std::move(list);
    return pp;
}

} // namespace

TEST(Pattern, ListSizes)
{
    EXPECT_EQ(scene::listSize(PatternKind::Checker), 2);
    EXPECT_EQ(scene::listSize(PatternKind::Hexagon), 3);
    EXPECT_EQ(scene::listSize(PatternKind::Brick), 2);
    for (PatternKind k :
         {PatternKind::Gradient, PatternKind::Radial, PatternKind::Onion, PatternKind::Spherical,
          PatternKind::Cylindrical, PatternKind::Boxed, PatternKind::Planar})
    {
        EXPECT_EQ(scene::listSize(k), 0);
    }
}

// Probes p1/p2: the cube [0,1)^3 is entry 0; entries alternate across every face.
TEST(Pattern, CheckerEntries)
{
    const Pattern p = make(PatternKind::Checker);
    EXPECT_EQ(scene::patternValue(p, {0.5, 0.5, 0.5}), 0.0);
    EXPECT_EQ(scene::patternValue(p, {1.5, 0.5, 0.5}), 1.0);
    EXPECT_EQ(scene::patternValue(p, {-0.5, 0.5, 0.5}), 1.0);
    EXPECT_EQ(scene::patternValue(p, {-0.5, -0.5, 0.5}), 0.0);
    EXPECT_EQ(scene::patternValue(p, {-0.5, -0.5, -0.5}), 1.0);
    EXPECT_EQ(scene::patternValue(p, {2.5, 3.5, -7.2}), 1.0);
}

// Probes p1/p2: povray adds 1e-10 before flooring, so a plane at y = 0 lies in one layer.
TEST(Pattern, CheckerBoundaryOffset)
{
    const Pattern p = make(PatternKind::Checker);
    EXPECT_EQ(scene::patternValue(p, {0, 0, 0}), 0.0);
    EXPECT_EQ(scene::patternValue(p, {-1e-11, 0, 0}), 0.0);
    EXPECT_EQ(scene::patternValue(p, {-0.9e-10, 0, 0}), 0.0);
    EXPECT_EQ(scene::patternValue(p, {-1.1e-10, 0, 0}), 1.0);
    EXPECT_EQ(scene::patternValue(p, {-1e-9, 0, 0}), 1.0);
}

// Probes p1/p7: hexagon's entries at the origin, at +z and at +x.
TEST(Pattern, HexagonEntries)
{
    const Pattern p = make(PatternKind::Hexagon);
    EXPECT_EQ(scene::patternValue(p, {0, 0, 0}), 0.0);
    EXPECT_EQ(scene::patternValue(p, {0, 0, 1}), 1.0);
    EXPECT_EQ(scene::patternValue(p, {1, 0, 0}), 2.0);
}

// Probe p11: hexagon's grid uses povray's rounded √3/2 = 0.866025404 (and 6 rows = 5.196152424),
// which moves row edges by ~1e-9 from the exact ones.
TEST(Pattern, HexagonUsesPovRaysRoundedConstants)
{
    const Pattern p = make(PatternKind::Hexagon);
    EXPECT_EQ(scene::patternValue(p, {0, 0, 4.3301270195}), 2.0);
    EXPECT_EQ(scene::patternValue(p, {0, 0, 4.33012701}), 2.0);
    EXPECT_EQ(scene::patternValue(p, {0, 0, 4.33012703}), 0.0);
    EXPECT_EQ(scene::patternValue(p, {0, 0, -0.8660254035}), 0.0);
    EXPECT_EQ(scene::patternValue(p, {0, 0, -0.866025406}), 2.0);
    EXPECT_EQ(scene::patternValue(p, {0, 0, -5.1961524245}), 0.0);
}

// Probes p7/p10: brick's entry 0 is the mortar, entry 1 the brick.
TEST(Pattern, BrickMortarIsEntryZero)
{
    const Pattern p = make(PatternKind::Brick); // brick_size <8,3,4.5>, mortar 0.5
    EXPECT_EQ(scene::patternValue(p, {0, -0.2, 0}), 0.0);
    EXPECT_EQ(scene::patternValue(p, {0, 0.2, 0}), 1.0);
    EXPECT_EQ(scene::patternValue(p, {0, 0, 0}), 1.0);
    EXPECT_EQ(scene::patternValue(p, {1, 1, 1}), 1.0);
}

// Probes p5 (row 476) and p6: povray stores the mortar as a 32-bit float, which moves joint
// edges; brick_size stays double.
TEST(Pattern, BrickMortarIsStoredAsFloat)
{
    Pattern p = make(PatternKind::Brick);
    p.brickSize = {1.3, 0.7, 0.9};
    p.mortar = 0.1;
    EXPECT_EQ(scene::patternValue(p, {0.99999999999, 1.999999999, -3.5}), 0.0);
}

// Probe p1: `gradient V` is normalised; its length does not matter.
TEST(Pattern, GradientIsNormalised)
{
    EXPECT_NEAR(scene::patternValue(gradient({2, 0, 0}), {0.25, 0, 0}), 0.25, valueEps);
    EXPECT_NEAR(scene::patternValue(gradient({1, 1, 0}), {0.25, 0.25, 0}), 0.3535533905932737,
                valueEps);
    // Probe p4: the sign does matter.
    EXPECT_NEAR(functionValue(gradient({0, -1, 0}), {0, 0.25, 0}), 0.75, valueEps);
    EXPECT_NEAR(functionValue(gradient({0, -1, 0}), {0, -0.25, 0}), 0.25, valueEps);
}

// Probes p1/p4: positive side wraps with period 1 (1 itself stays 1); the negative side wraps
// through mapInput's 1.00001 modulus and drifts by 1e-5 per period.
TEST(Pattern, GradientWrapping)
{
    const Pattern p = gradient({1, 0, 0});
    const std::vector<std::array<double, 2>> probes = {
        {0.25, 0.25},
        {1.25, 0.25},
        {1.0, 1.0},
        {2.0, 0.0},
        {10.5, 0.5},
        {0.999999, 0.999999},
        {1.000001, 0.000001},
        {-0.25, 0.75},
        {-1.0, 0.0},
        {-1.5, 0.5000100000000001},
        {-2.0, 0.0000100000000001},
        {-10.5, 0.5001000000000007},
    };
    for (const auto& [x, expected] : probes)
    {
        EXPECT_NEAR(functionValue(p, {x, 0, 0}), expected, valueEps) << "x = " << x;
    }
}

// Probes p1/p4: radial measures atan2(x, z); raw values reach 1.25 and wrap at 1.00001.
TEST(Pattern, Radial)
{
    const Pattern p = make(PatternKind::Radial);
    EXPECT_NEAR(functionValue(p, {1, 0, 0}), 1.0, valueEps);
    EXPECT_NEAR(functionValue(p, {0, 0, 1}), 0.75, valueEps);
    EXPECT_NEAR(functionValue(p, {-1, 0, 0}), 0.5, valueEps);
    EXPECT_NEAR(functionValue(p, {1, 0, 1}), 0.875, valueEps);
    EXPECT_NEAR(functionValue(p, {0, 0, -1}), 0.2499899999999999, valueEps);
    EXPECT_NEAR(functionValue(p, {-0.00001, 0, -1}), 0.2500015915494309, valueEps);
    EXPECT_NEAR(functionValue(p, {0.00001, 0, -1}), 0.2499884084505690, valueEps);
    // Near the y axis (a square of half-width 0.001) the value is 0.25.
    EXPECT_NEAR(functionValue(p, {0, 5, 0}), 0.25, valueEps);
    EXPECT_NEAR(functionValue(p, {0.0009, 0, 0.0009}), 0.25, valueEps);
    EXPECT_NEAR(functionValue(p, {0.0011, 0, 0.0009}), 0.8908627587152768, valueEps);
}

// Probes p1/p4.
TEST(Pattern, OnionWrapsAtWholeDistances)
{
    const Pattern p = make(PatternKind::Onion);
    EXPECT_NEAR(functionValue(p, {1.5, 0, 0}), 0.5, valueEps);
    EXPECT_NEAR(functionValue(p, {2.5, 0, 0}), 0.5, valueEps);
    EXPECT_NEAR(functionValue(p, {0.6, 0.8, 0}), 0.0, valueEps);
    EXPECT_NEAR(functionValue(p, {1.2, 1.6, 0}), 0.0, valueEps);
    EXPECT_NEAR(functionValue(p, {0, 0, 0}), 0.0, valueEps);
}

// Probes p1/p4: 1 − distance, and 0 from distance 1 outwards.
TEST(Pattern, ClippedDistancePatterns)
{
    const Pattern sph = make(PatternKind::Spherical);
    EXPECT_NEAR(functionValue(sph, {0.25, 0, 0}), 0.75, valueEps);
    EXPECT_NEAR(functionValue(sph, {0.3, 0.4, 0.5}), 0.2928932188134524, valueEps);
    EXPECT_NEAR(functionValue(sph, {0.6, 0.8, 0}), 0.0, valueEps);
    EXPECT_NEAR(functionValue(sph, {1.5, 0, 0}), 0.0, valueEps);
    EXPECT_NEAR(functionValue(sph, {0, 0, 0}), 1.0, valueEps);

    const Pattern cyl = make(PatternKind::Cylindrical);
    EXPECT_NEAR(functionValue(cyl, {0.3, 7, 0.4}), 0.5, valueEps);
    EXPECT_NEAR(functionValue(cyl, {0.6, 7, 0.8}), 0.0, valueEps);
    EXPECT_NEAR(functionValue(cyl, {0.9, 7, 0.8}), 0.0, valueEps);

    const Pattern box = make(PatternKind::Boxed);
    EXPECT_NEAR(functionValue(box, {0.2, -0.5, 0.3}), 0.5, valueEps);
    EXPECT_NEAR(functionValue(box, {0.2, -1, 0.3}), 0.0, valueEps);
    EXPECT_NEAR(functionValue(box, {1.2, -0.5, 0.3}), 0.0, valueEps);

    const Pattern pl = make(PatternKind::Planar);
    EXPECT_NEAR(functionValue(pl, {0, 0.3, 0}), 0.7, valueEps);
    EXPECT_NEAR(functionValue(pl, {0, -0.3, 0}), 0.7, valueEps);
    EXPECT_NEAR(functionValue(pl, {0, 1, 0}), 0.0, valueEps);
    EXPECT_NEAR(functionValue(pl, {0, 0.99999, 0}), 0.00001, valueEps);
    EXPECT_NEAR(functionValue(pl, {5, 1.5, 5}), 0.0, valueEps);
    EXPECT_NEAR(functionValue(pl, {0, 0, 0}), 1.0, valueEps);
}

// Probe p2: each wave on `gradient x`.
TEST(Pattern, Waves)
{
    struct Probe
    {
        Wave wave;
        double exponent;
        double x;
        double expected;
    };
    const std::vector<Probe> probes = {
        {Wave::Ramp, 1, 0.3873, 0.3873},
        {Wave::Triangle, 1, 0.0123, 0.0246},
        {Wave::Triangle, 1, 0.6373, 0.7254},
        {Wave::Sine, 1, 0.0123, 0.5386031354199956},
        {Wave::Sine, 1, 0.6373, 0.1202053775322949},
        {Wave::Sine, 1, 0.123456789, 0.8501086713638095},
        {Wave::Scallop, 1, 0.1373, 0.4180890517501959},
        {Wave::Scallop, 1, 0.7623, 0.6792619999528933},
        {Wave::Cubic, 1, 0.2623, 0.1703107132660000},
        {Wave::Cubic, 1, 0.8873, 0.9647590007660000},
        {Wave::Poly, 2.5, 0.3873, 0.0933509501062764},
        {Wave::Poly, 2.5, 1.0123, 0.0000167788726805},
        {Wave::Poly, 1, 0.5123, 0.5123}, // poly_wave without exponent
        // Probe p4: the exponent is stored as a float (0.7^0.3 would be 0.89852344179).
        {Wave::Poly, 0.3, 0.7, 0.8985234379702109},
    };
    for (const Probe& pr : probes)
    {
        Pattern p = gradientX(pr.wave);
        p.waveExponent = pr.exponent;
        EXPECT_NEAR(functionValue(p, {pr.x, 0, 0}), pr.expected, valueEps)
            << "wave " << static_cast<int>(pr.wave) << " x = " << pr.x;
    }
}

// Probes p2/p4: fmod by 1.00001, frequency 0 skips the phase, negatives wrap, float storage.
TEST(Pattern, FrequencyAndPhase)
{
    const Pattern f4 = gradientX(Wave::Ramp, 4);
    EXPECT_NEAR(functionValue(f4, {0.25, 0, 0}), 1.0, valueEps);
    EXPECT_NEAR(functionValue(f4, {0.5, 0, 0}), 0.9999899999999999, valueEps);
    EXPECT_NEAR(functionValue(f4, {0.75, 0, 0}), 0.9999799999999999, valueEps);
    EXPECT_NEAR(functionValue(f4, {0.2623, 0, 0}), 0.0491899999999998, valueEps);

    const Pattern f2 = gradientX(Wave::Ramp, 2);
    EXPECT_NEAR(functionValue(f2, {0.25, 0, 0}), 0.5, valueEps);
    EXPECT_NEAR(functionValue(f2, {0.5, 0, 0}), 1.0, valueEps);

    const Pattern f0 = gradientX(Wave::Ramp, 0, 0.3);
    EXPECT_NEAR(functionValue(f0, {0.0123, 0, 0}), 0.0123, valueEps);

    const Pattern fNeg = gradientX(Wave::Ramp, -2);
    EXPECT_NEAR(functionValue(fNeg, {0.0123, 0, 0}), 0.9754, valueEps);
    EXPECT_NEAR(functionValue(fNeg, {0.5123, 0, 0}), 0.9754100000000001, valueEps);

    const Pattern ph = gradientX(Wave::Ramp, 1, 0.3);
    EXPECT_NEAR(functionValue(ph, {0.0123, 0, 0}), 0.3123000119209289, valueEps);
    EXPECT_NEAR(functionValue(ph, {0.7623, 0, 0}), 0.0622900119209289, valueEps);

    const Pattern phNeg = gradientX(Wave::Ramp, 1, -0.3);
    EXPECT_NEAR(functionValue(phNeg, {0.7, 0, 0}), 0.3999999880790710, valueEps);
    EXPECT_NEAR(functionValue(phNeg, {0.1, 0, 0}), 0.7999999880790710, valueEps);

    const Pattern f3 = gradientX(Wave::Ramp, 3, 0.1);
    EXPECT_NEAR(functionValue(f3, {0.0123, 0, 0}), 0.1369000014901161, valueEps);
    EXPECT_NEAR(functionValue(f3, {0.3, 0, 0}), 1.0000000014901160, valueEps);
    EXPECT_NEAR(functionValue(f3, {0.6373, 0, 0}), 0.0118800014901161, valueEps);

    const Pattern fThird = gradientX(Wave::Ramp, 0.3);
    EXPECT_NEAR(functionValue(fThird, {0.7, 0, 0}), 0.2100000083446503, valueEps);

    Pattern radial6 = make(PatternKind::Radial);
    radial6.frequency = 6;
    EXPECT_NEAR(functionValue(radial6, {0.3, 0, 0.4}), 0.1144482940973996, valueEps);

    Pattern onion = make(PatternKind::Onion);
    onion.wave = Wave::Sine;
    onion.phase = 0.1;
    onion.frequency = 2;
    EXPECT_NEAR(functionValue(onion, {0.3, 0, 0.4}), 0.7938672133351254, valueEps);
}

// Probe p5: random and boundary points through 18 pattern set-ups, povray's values verbatim.
TEST(Pattern, ProbeTable)
{
    std::vector<Pattern> setups;
    setups.push_back(make(PatternKind::Checker));
    setups.push_back(make(PatternKind::Hexagon));
    setups.push_back(make(PatternKind::Brick));
    Pattern brick = make(PatternKind::Brick);
    brick.brickSize = {1.3, 0.7, 0.9};
    brick.mortar = 0.1;
    setups.push_back(brick);
    setups.push_back(gradient({1, 2, -0.5}));
    for (PatternKind k : {PatternKind::Radial, PatternKind::Onion, PatternKind::Spherical,
                          PatternKind::Cylindrical, PatternKind::Boxed, PatternKind::Planar})
    {
        setups.push_back(make(k));
    }
    setups.push_back(gradientX(Wave::Triangle, 2.7, 0.35));
    Pattern p = make(PatternKind::Radial);
    p.frequency = 5;
    p.wave = Wave::Sine;
    setups.push_back(p);
    p = make(PatternKind::Onion);
    p.phase = 0.6;
    p.wave = Wave::Scallop;
    setups.push_back(p);
    p = make(PatternKind::Boxed);
    p.frequency = -1.5;
    p.wave = Wave::Cubic;
    setups.push_back(p);
    p = make(PatternKind::Spherical);
    p.frequency = 1.7;
    p.wave = Wave::Poly;
    p.waveExponent = 3.3;
    setups.push_back(p);
    setups.push_back(gradient({0, 0, 1}));
    setups.push_back(make(PatternKind::Hexagon));

    struct Row
    {
        glm::dvec3 point;
        std::array<double, 18> values;
    };
    const std::vector<Row> rows = {
        {{5.374384, -1.262118, -5.420563},
         {1, 0, 1, 1, 0.4267703885919474, 0.1256708344019837, 0.7368888102614601, 0, 0, 0, 0,
          0.7216536237831117, 0.1390745767609914, 0.8715408263491322, 0, 0, 0.5794870000000008, 0}},
        {{-0.161173, -0.530401, 0.008923},
         {0, 0, 1, 1, 0.4647392289231705, 0.5088022887702167, 0.5544200363073111,
          0.4455799636926889, 0.8385801875295352, 0.469599, 0.469599, 0.1703342272915842,
          0.3635498916794166, 0.4662910838999429, 0.2104812763565195, 0.3998859486019481, 0.008923,
          0}},
        {{-0.496863, -0.098193, -0.311204},
         {1, 0, 0, 0, 0.7653516119365789, 0.410943158623218, 0.5944431306979667, 0.4055568693020333,
          0.4137229576514189, 0.5031369999999999, 0.901807, 0.0169397406945229, 0.6684694570728951,
          0.5735473820750455, 0.1509897334711985, 0.2931246237312099, 0.688796, 0}},
        {{-13.226685, 1.963611, 13.423491},
         {0, 0, 1, 1, 0.0121957220028239, 0.6261753047467186, 0.9470597950084851, 0, 0, 0, 0,
          0.7234002733159075, 0.866299656435636, 0.9890957749980627, 0, 0, 0.4234910000000003, 0}},
        {{0.067998, -0.44019, -0.097033},
         {0, 0, 0, 0, 0.666621764331877, 0.1527075227333954, 0.4558578366036938, 0.5441421633963062,
          0.8815131606759636, 0.5598099999999999, 0.5598099999999999, 0.9328108054361344,
          0.0018076823400159, 0.1745524561334257, 0.0688379896527019, 0.7732720857032407, 0.902967,
          0}},
        {{0.077242, 0.142812, -0.004303},
         {1, 0, 1, 1, 0.1593066974984327, 0.0088470543454686, 0.1624195484447608,
          0.8375804515552392, 0.922638237009489, 0.8571880000000001, 0.8571880000000001,
          0.8828932045545579, 0.6371868799050295, 0.678986265948864, 0.8016785963008392,
          0.0588695720325393, 0.9956970000000001, 0}},
        {{0.014319, -0.402045, -0.189533},
         {0, 0, 0, 1, 0.6966751686109585, 0.2379888253351496, 0.4447111128305655,
          0.5552888871694345, 0.8099268776233736, 0.597955, 0.597955, 0.7773225894446373,
          0.96481202079906, 0.1399716299903074, 0.0296789752073724, 0.8267879207994043, 0.810467,
          0}},
        {{-0.408409, 1.667265, -0.013973},
         {1, 0, 0, 1, 0.2801130609707321, 0.4945569149713822, 0.7166146149427366, 0,
          0.5913520390238072, 0, 0, 0.4945913491301535, 0.585145622235241, 0.8385644202080916, 0, 0,
          0.986027, 0}},
        {{0.449199, 0.136883, -0.421739},
         {1, 0, 1, 1, 0.4075587888391657, 0.1199736298232881, 0.6311738915790165,
          0.3688261084209835, 0.3838478063643691, 0.550801, 0.863117, 0.8743453690819742,
          0.2064425871164992, 0.6640502554660233, 0.0801182691183637, 0.214285584531692, 0.578261,
          0}},
        {{1.972449, -1.889805, 0.363249},
         {1, 2, 1, 1, 0.1320228481161334, 0.971014572669151, 0.7556973403527096, 0, 0, 0, 0,
          0.0488153191809664, 0.1049857807475686, 0.8989754939285862, 0, 0, 0.363249, 2}},
        {{11.858556, -6.932297, -14.495048},
         {1, 1, 0, 1, 0.2875720332429812, 0.1408595249932296, 0.9696897478065232, 0, 0, 0, 0,
          0.663837530042648, 0.0204734459527421, 0.9761357260425437, 0, 0, 0.5050920000000003, 1}},
        {{3.421712, -0.867028, -5.651864},
         {0, 0, 1, 1, 0.9698913015089849, 0.1633476163458552, 0.6635889157588339, 0, 0, 0, 0.132972,
          0.9772248282966607, 0.0433185713876267, 0.7366191419561072, 0, 0, 0.3481860000000006, 0}},
        {{2.33387, -4.058186, 8.191635},
         {1, 2, 1, 1, 0.6887879192658737, 0.7941742392101452, 0.4349725362992434, 0, 0, 0, 0,
          0.5028780199193958, 0.4089065251921556, 0.1096173998637432, 0, 0, 0.1916349999999998, 2}},
        {{-0.018755, 0.486556, 0.240506},
         {1, 0, 0, 0, 0.3640328302348044, 0.7376139375254918, 0.5430760786455245,
          0.4569239213544755, 0.7587638375761213, 0.513444, 0.513444, 0.5987229862904548,
          0.0374140592107498, 0.434475101048695, 0.1341896530498686, 0.4344765491767834, 0.240506,
          0}},
        {{0, 0, 3},
         {1, 2, 1, 1, 0.3453463292920228, 0.75, 0, 0, 0, 0, 1, 0.699999988079071, 0.000000008882644,
          0.9510564931493436, 0, 0, 0, 2}},
        {{-1.999999999, 1e-09, 0.99999999999},
         {1, 2, 1, 1, 0.9089205501315276, 0.5737918088564109, 0.2360679766008902, 0, 0, 0,
          0.999999999, 0.0999001972557911, 0.1332421440450872, 0.4925414332192951, 0, 0,
          0.99999999999, 2}},
        {{-1.00000000001, -1.999999999, -3},
         {0, 0, 1, 1, 0.4724847692165608, 0.3012081911752608, 0.7416573862420917, 0, 0, 0, 0,
          0.6999601073423607, 0.4810577273678479, 0.8787882446958116, 0, 0, 0.0000200000000001, 0}},
        {{0, -1e-11, -0.99999999999},
         {1, 2, 1, 1, 0.2182178902250815, 0.2499899999999999, 0.99999999999, 0.00000000001,
          0.00000000001, 0.00000000001, 0.99999999999, 0.699999988079071, 0.9999999644694246,
          0.9510662007471533, 1, 0, 0.00000000001, 2}},
        {{0.99999999999, 1.999999999, -3.5},
         {0, 2, 1, 0, 0.9459415173086612, 0.205697233608968, 0.1533119309750859, 0, 0, 0, 0,
          0.0999400833925019, 0.5889839710427409, 0.6997113247709768, 0, 0, 0.5000300000000002, 2}},
        {{-1.00000000001, -1.999999999, 1.000000001},
         {0, 2, 1, 1, 0.5996232080543731, 0.6250000000787816, 0.4494897423790123, 0, 0, 0, 0,
          0.6999601073423607, 0.8534867419438263, 0.1548200159268929, 0, 0, 0.0000000010000001, 2}},
    };
    for (const Row& row : rows)
    {
        for (size_t i = 0; i < setups.size(); ++i)
        {
            EXPECT_NEAR(functionValue(setups[i], row.point), row.values[i], valueEps)
                << "set-up " << i << " at " << row.point.x << " " << row.point.y << " "
                << row.point.z;
        }
    }
}

// Probe p3 `m2`: linear in all five channels; clamped to the end entries.
TEST(ColorMap, InterpolatesAllChannels)
{
    const std::vector<ColorMapEntry> map = {{0.2, rgbft(1, 0, 0, 0.2, 0.4)},
                                            {0.6, rgbft(0, 1, 0.5, 0.6, 0)}};
    expectColorNear(scene::colorMapAt(map, 0.0123), rgbft(1, 0, 0, 0.2, 0.4));
    expectColorNear(scene::colorMapAt(map, 0.2623),
                    rgbft(0.8442500233650208, 0.1557499766349792, 0.0778749883174896,
                          0.2623000144958496, 0.3377000093460083));
    expectColorNear(scene::colorMapAt(map, 0.5123),
                    rgbft(0.2192500829696655, 0.7807499170303345, 0.3903749585151672,
                          0.5123000144958496, 0.0877000391483307));
    expectColorNear(scene::colorMapAt(map, 0.8873), rgbft(0, 1, 0.5, 0.6, 0));
    expectColorNear(scene::colorMapAt(map, -5), rgbft(1, 0, 0, 0.2, 0.4));
    expectColorNear(scene::colorMapAt(map, 5), rgbft(0, 1, 0.5, 0.6, 0));
}

// Probe p3 `m3`: one entry colours everything.
TEST(ColorMap, SingleEntry)
{
    const std::vector<ColorMapEntry> map = {{0.5, rgbft(0.1, 0.2, 0.3)}};
    for (double v : {-0.1127, 0.0123, 0.5, 0.8873, 1.1373})
    {
        expectColorNear(scene::colorMapAt(map, v), rgbft(0.1, 0.2, 0.3));
    }
}

// Probe p3 `m4`: of two entries at the same value the first wins at it; above it the second
// blends on.
TEST(ColorMap, EqualValuesMakeAHardEdge)
{
    const std::vector<ColorMapEntry> map = {
        {0, rgbft(0, 0, 0)}, {0.5, rgbft(1, 0, 0)}, {0.5, rgbft(0, 1, 0)}, {1, rgbft(0, 0, 1)}};
    expectColorNear(scene::colorMapAt(map, 0.3873), rgbft(0.7746000289916992, 0, 0));
    expectColorNear(scene::colorMapAt(map, 0.5), rgbft(1, 0, 0));
    expectColorNear(scene::colorMapAt(map, 0.5123),
                    rgbft(0, 0.9753999710083008, 0.0245999991893768));
}

// Probe p3 `m5`: povray does not sort; it walks the entries as written.
TEST(ColorMap, UnsortedEntriesAreWalkedAsWritten)
{
    const std::vector<ColorMapEntry> map = {
        {0.6, rgbft(1, 0, 0)}, {0.2, rgbft(0, 1, 0)}, {0.9, rgbft(0, 0, 1)}};
    expectColorNear(scene::colorMapAt(map, 0.0123), rgbft(1, 0, 0));
    expectColorNear(scene::colorMapAt(map, 0.2), rgbft(1, 0, 0));
    expectColorNear(scene::colorMapAt(map, 0.5123), rgbft(1, 0, 0));
    expectColorNear(scene::colorMapAt(map, 0.6), rgbft(1, 0, 0));
    expectColorNear(scene::colorMapAt(map, 0.6373),
                    rgbft(0, 0.3752856850624084, 0.6247143149375916));
    expectColorNear(scene::colorMapAt(map, 0.7623),
                    rgbft(0, 0.1967142820358276, 0.8032857179641724));
    expectColorNear(scene::colorMapAt(map, 0.9), rgbft(0, 0, 1));
}

// Probe p11 `u`: anything at or above the *last* entry's value is the last colour, even when
// earlier entries lie higher.
TEST(ColorMap, LastEntryDecidesTheTop)
{
    const std::vector<ColorMapEntry> map = {
        {0.5, rgbft(1, 0, 0)}, {0.9, rgbft(0, 1, 0)}, {0.3, rgbft(0, 0, 1)}};
    expectColorNear(scene::colorMapAt(map, 0.2), rgbft(1, 0, 0));
    expectColorNear(scene::colorMapAt(map, 0.3), rgbft(1, 0, 0)); // 0.3 < float(0.3)
    expectColorNear(scene::colorMapAt(map, 0.4), rgbft(0, 0, 1));
    expectColorNear(scene::colorMapAt(map, 0.7), rgbft(0, 0, 1));
    expectColorNear(scene::colorMapAt(map, 0.95), rgbft(0, 0, 1));

    // Probe p13: reaching the last value exactly already counts, before any walk.
    const std::vector<ColorMapEntry> repeated = {
        {0.5, rgbft(1, 0, 0)}, {0.9, rgbft(0, 1, 0)}, {0.5, rgbft(0, 0, 1)}};
    expectColorNear(scene::colorMapAt(repeated, 0.5), rgbft(0, 0, 1));
    expectColorNear(scene::colorMapAt(repeated, 0.4999), rgbft(1, 0, 0));
}

// Probe p12: entry values are 32-bit floats in povray; [0.3 ...] sits at 0.300000012.
TEST(ColorMap, EntryValuesAreFloats)
{
    const std::vector<ColorMapEntry> map = {
        {0, rgbft(0, 0, 0)}, {0.3, rgbft(1, 0, 0)}, {0.3, rgbft(0, 1, 0)}, {1, rgbft(0, 0, 1)}};
    expectColorNear(scene::colorMapAt(map, 0.300000005), rgbft(1, 0, 0));
    expectColorNear(scene::colorMapAt(map, 0.30000002), rgbft(0, 1, 0.0000000115415304));
    expectColorNear(scene::colorMapAt(map, 0.29999999), rgbft(0.9999999403953552, 0, 0));
}

TEST(ColorMap, EmptyMapIsBlack)
{
    expectColorNear(scene::colorMapAt({}, 0.5), Color{}, 0.0);
}

// Probe p3 `m6`/`m12`: a gradient or onion without a map is the gray ramp.
TEST(ColorMap, DefaultIsGrayRamp)
{
    const auto& map = scene::defaultColorMap();
    ASSERT_EQ(map.size(), 2u);
    expectColorNear(scene::colorMapAt(map, 0.3873), rgbft(0.3873, 0.3873, 0.3873), 1e-7);
    const PigmentPattern g = pigment(make(PatternKind::Gradient));
    expectColorNear(g.at({-0.1127, 0, 0}), rgbft(0.8873, 0.8873, 0.8873));
    const PigmentPattern o = pigment(make(PatternKind::Onion));
    expectColorNear(o.at({0.3, 0, 0}), rgbft(0.3, 0.3, 0.3));
}

// Probes p3 `m7` and p10 `t6`: radial without a map uses its own cyan–yellow–magenta map.
TEST(ColorMap, RadialHasItsOwnDefault)
{
    const PigmentPattern r = pigment(make(PatternKind::Radial));
    expectColorNear(r.at({-0.1127, 0, 0.3}), rgbft(0.9197399020195007, 0.0802600756287575, 1));
    expectColorNear(r.at({0.2623, 0, 0.3}), rgbft(0.4061520099639893, 0.5938479900360107, 1));
    expectColorNear(r.at({0.3, 0, 0.4}), rgbft(0.4418671131134033, 0.5581328868865967, 1));
    expectColorNear(r.at({-0.3, 0, -0.4}), rgbft(1, 0.9416925907135010, 0.0583074390888214));
}

// Probes p3 `m8`–`m11`, p7: list entries the scene leaves out keep povray's defaults.
TEST(PigmentPattern, ListDefaults)
{
    const PigmentPattern checker = pigment(make(PatternKind::Checker));
    expectColorNear(checker.at({0.5, 0.5, 0.5}), rgbft(0, 0, 1), 0.0);
    expectColorNear(checker.at({1.5, 0.5, 0.5}), rgbft(0, 1, 0), 0.0);

    const PigmentPattern yellow = pigment(make(PatternKind::Checker), {}, {rgbft(1, 1, 0)});
    expectColorNear(yellow.at({0.5, 0.5, 0.5}), rgbft(1, 1, 0), 0.0);
    expectColorNear(yellow.at({1.5, 0.5, 0.5}), rgbft(0, 1, 0), 0.0);

    const PigmentPattern hex = pigment(make(PatternKind::Hexagon));
    expectColorNear(hex.at({0, 0, 0}), rgbft(0, 0, 1), 0.0);
    expectColorNear(hex.at({0, 0, 1}), rgbft(0, 1, 0), 0.0);
    expectColorNear(hex.at({1, 0, 0}), rgbft(1, 0, 0), 0.0);

    const PigmentPattern white = pigment(make(PatternKind::Hexagon), {}, {rgbft(1, 1, 1)});
    expectColorNear(white.at({0, 0, 1}), rgbft(0, 1, 0), 0.0);
    expectColorNear(white.at({1, 0, 0}), rgbft(1, 0, 0), 0.0);

    const PigmentPattern brick = pigment(make(PatternKind::Brick));
    expectColorNear(brick.at({0, 0, 0}), rgbft(0.6, 0.15, 0.15), 1e-7);
    expectColorNear(brick.at({0, -0.2, 0}), rgbft(0.5, 0.5, 0.5), 0.0); // probe p11 `bd`
}

// Probe p7: list colours are used whole, filter and transmit included.
TEST(PigmentPattern, ListColours)
{
    const PigmentPattern checker =
        pigment(make(PatternKind::Checker), {}, {rgbft(1, 0, 0, 0.5), rgbft(0, 0, 1, 0, 0.25)});
    expectColorNear(checker.at({0.5, 0.5, 0.5}), rgbft(1, 0, 0, 0.5), 0.0);
    expectColorNear(checker.at({-0.5, 0.5, 0.5}), rgbft(0, 0, 1, 0, 0.25), 0.0);

    const PigmentPattern brick =
        pigment(make(PatternKind::Brick), {}, {rgbft(1, 0, 0), rgbft(0, 0, 1)});
    expectColorNear(brick.at({0, -0.2, 0}), rgbft(1, 0, 0), 0.0);
    expectColorNear(brick.at({0, 0.2, 0}), rgbft(0, 0, 1), 0.0);

    const PigmentPattern hex =
        pigment(make(PatternKind::Hexagon), {}, {rgbft(1, 0, 0), rgbft(0, 1, 0), rgbft(0, 0, 1)});
    expectColorNear(hex.at({0, 0, 0}), rgbft(1, 0, 0), 0.0);
    expectColorNear(hex.at({0, 0, 1}), rgbft(0, 1, 0), 0.0);
    expectColorNear(hex.at({1, 0, 0}), rgbft(0, 0, 1), 0.0);
}

// Probe p7 `t1`: `gradient x color_map {...} scale 2 rotate <0,30,0> translate <1,0.5,-2>`.
TEST(PigmentPattern, TransformedGradient)
{
    PigmentPattern pp = pigment(
        make(PatternKind::Gradient),
        {{0, rgbft(1, 0, 0, 0.1, 0.2)}, {0.4, rgbft(0, 1, 0)}, {1, rgbft(0, 0, 1, 0, 0.7)}});
    pp.transform = scene::scaling({2, 2, 2});
    pp.transform.append(scene::rotation({0, 30, 0}));
    pp.transform.append(scene::translation({1, 0.5, -2}));
    expectColorNear(pp.at({1.3, 0.2, -1.1}),
                    rgbft(0, 0.1584936976432800, 0.8415063023567200, 0, 0.5890544056892395));
    expectColorNear(pp.at({-0.7, 2.2, 0.4}),
                    rgbft(0, 0.5601860284805298, 0.4398139715194702, 0, 0.3078697919845581));
    expectColorNear(pp.at({3.1, -1, -2.5}), rgbft(0.9141833186149597, 0.0858166813850403, 0,
                                                  0.0914183333516121, 0.1828366667032242));
}

// Probes p7/p9 `t2`: `checker rgb 0 rgb 1 scale <0.5,2,1> rotate <10,20,30> translate 0.3`.
TEST(PigmentPattern, TransformedChecker)
{
    PigmentPattern pp = pigment(make(PatternKind::Checker), {}, {rgbft(0, 0, 0), rgbft(1, 1, 1)});
    pp.transform = scene::scaling({0.5, 2, 1});
    pp.transform.append(scene::rotation({10, 20, 30}));
    pp.transform.append(scene::translation({0.3, 0.3, 0.3}));
    const std::vector<std::pair<glm::dvec3, double>> probes = {
        {{1.3, 0.2, -1.1}, 0},    {{-0.7, 2.2, 0.4}, 0}, {{0.61, -0.35, 0.25}, 0},
        {{1.0, 0.2, -1.1}, 1},    {{-0.2, 2.2, 0.4}, 1}, {{0.9, -0.35, 0.25}, 1},
        {{0.61, -0.35, 0.85}, 0},
    };
    for (const auto& [point, gray] : probes)
    {
        expectColorNear(pp.at(point), rgbft(gray, gray, gray), 0.0);
    }
}

// Probes p9/p10 `t4`: `brick rgb 0 rgb 1 brick_size <1.3,0.7,0.9> mortar 0.1 rotate <0,45,0>`.
TEST(PigmentPattern, TransformedBrick)
{
    Pattern p = make(PatternKind::Brick);
    p.brickSize = {1.3, 0.7, 0.9};
    p.mortar = 0.1;
    PigmentPattern pp = pigment(p, {}, {rgbft(0, 0, 0), rgbft(1, 1, 1)});
    pp.transform = scene::rotation({0, 45, 0});
    expectColorNear(pp.at({0.3, 0.2, 0.1}), rgbft(1, 1, 1), 0.0);
    expectColorNear(pp.at({0.6, 0.3, 0.2}), rgbft(1, 1, 1), 0.0);
    expectColorNear(pp.at({1.0, 0.3, 0.05}), rgbft(1, 1, 1), 0.0);
    expectColorNear(pp.at({0.3, -0.05, 0.1}), rgbft(0, 0, 0), 0.0);
    expectColorNear(pp.at({0.25, 0.3, 0.3}), rgbft(0, 0, 0), 0.0);
}

// Probe p7 `t3`: `radial frequency 3 rotate <90,0,0>` (default radial map).
TEST(PigmentPattern, TransformedRadialWithFrequency)
{
    Pattern p = make(PatternKind::Radial);
    p.frequency = 3;
    PigmentPattern pp = pigment(p);
    pp.transform = scene::rotation({90, 0, 0});
    expectColorNear(pp.at({0.3, 0.4, 0.5}), rgbft(1, 0.6705079674720764, 0.3294920325279236));
    expectColorNear(pp.at({-0.3, -0.7, 0.5}), rgbft(0.1701453775167465, 1, 0.8298546075820923));
}

// Probe p9 `t5`: `gradient <1,1,1> frequency 2 phase 0.25 triangle_wave` with a hard edge and a
// filtered end.
TEST(PigmentPattern, WaveThroughColourMap)
{
    Pattern p = gradient({1, 1, 1});
    p.frequency = 2;
    p.phase = 0.25;
    p.wave = Wave::Triangle;
    const PigmentPattern pp =
        pigment(p, {{0.1, rgbft(1, 0, 0)}, {0.1, rgbft(0, 1, 0)}, {0.9, rgbft(0, 0, 1, 1)}});
    expectColorNear(pp.at({0.1, 0.2, 0.3}),
                    rgbft(0, 0.9820508360862732, 0.0179491918534040, 0.0179491918534040));
    expectColorNear(pp.at({0.01, 0.01, 0.01}),
                    rgbft(0, 0.4133974313735962, 0.5866025686264038, 0.5866025686264038));
    expectColorNear(pp.at({-0.7, 0.2, 0.15}),
                    rgbft(0, 0.7396370172500610, 0.2603629827499390, 0.2603629827499390));
}

// Probe p10 `t7`: `boxed color_map { [0 rgb <1,0,0>] [1 rgbt <0,1,0,1>] } scale 3`.
TEST(PigmentPattern, ScaledBoxed)
{
    PigmentPattern pp =
        pigment(make(PatternKind::Boxed), {{0, rgbft(1, 0, 0)}, {1, rgbft(0, 1, 0, 0, 1)}});
    pp.transform = scene::scaling({3, 3, 3});
    expectColorNear(pp.at({0.3, -1.2, 2.1}),
                    rgbft(0.6999999880790710, 0.3000000119209290, 0, 0, 0.3000000119209290));
}

namespace
{

Pattern crackle(const glm::dvec3& form = {-1, 1, 0}, double metric = 2.0, double offset = 0.0,
                bool solid = false)
{
    Pattern p = make(PatternKind::Crackle);
    p.crackleForm = form;
    p.crackleMetric = metric;
    p.crackleOffset = offset;
    p.crackleSolid = solid;
    return p;
}

/// The probe points of the crackle tests below.
const std::array<glm::dvec3, 4> cracklePoints = {
    glm::dvec3(0.3, 0.2, 0.1), glm::dvec3(-1.5, 2.5, 7.5), glm::dvec3(100.5, -30.2, 5.1),
    glm::dvec3(-7.25, 11.125, -0.6)};

/// crackle agrees with povray to this (its values are printed with 16 decimals).
constexpr double crackleEps = 1e-9;

} // namespace

// Probe c1: povray's cells pattern returns the pattern random entry of the cell's hash
// (`#debug str(F(x, y, z), 0, 15)` with F = function { pattern { cells } }), the same entries
// crackle places its cell points with.
TEST(Crackle, CellPointsUsePovRaysRandomTable)
{
    const auto& random = scene::patternRandomTable();
    EXPECT_NEAR(random[scene::cellHash(0, 0, 0)], 0.711818915326148, 1e-14);
    EXPECT_NEAR(random[scene::cellHash(-2, 2, 7)], 0.124025915982202, 1e-14);
    EXPECT_NEAR(random[scene::cellHash(100, -31, 5)], 0.800330577651039, 1e-14);
}

// Probe c2: povray 3.7.0's values of `#declare F = function { pattern { crackle ... } }`
// (`#debug concat(str(F(x, y, z), 0, 16), "\n")`) at cracklePoints, one row per set-up, the
// modifiers as in each row's comment.
TEST(Crackle, MatchesPovray)
{
    struct Setup
    {
        Pattern pattern;
        std::array<double, 4> values;
    };
    Pattern turbulent = crackle({1, 0, 0}, 1.5); // `metric <1.5, 7, 7>`: only x counts
    turbulent.turbulence = glm::dvec3(0.4);
    Pattern original = crackle({-1, 1, 0}, 2.0, 0.0, true);
    original.noiseGenerator = 1;
    const Setup setups[] = {
        // crackle
        {crackle(),
         {0.2722952319060178, 0.1860335092876905, 0.1755276292089590, 0.2443947134243097}},
        // form <1,0,0>
        {crackle({1, 0, 0}),
         {0.5397607105176202, 0.4500437464327919, 0.5678692862302561, 0.4635513144169394}},
        // form <0,0,0.3> metric 1
        {crackle({0, 0, 0.3}, 1.0),
         {0.4375477943429723, 0.3748173687374219, 0.3738066687528045, 0.3061296083545312}},
        // metric 3 offset 0.5
        {crackle({-1, 1, 0}, 3.0, 0.5),
         {0.2159697808816226, 0.1391228536926360, 0.1552044483708074, 0.1572459004063058}},
        // solid
        {crackle({-1, 1, 0}, 2.0, 0.0, true),
         {0.4325156869469544, 0.7372702522614049, 0.2721198174618515, 0.6800729758737121}},
        // form <0.5,-0.3,0.8> offset 0.2
        {crackle({0.5, -0.3, 0.8}, 2.0, 0.2),
         {0.7888093880771745, 0.6586045432310342, 0.7593470026400668, 0.6436738840052482}},
        // solid noise_generator 1
        {original,
         {0.3305248774273101, 0.9526560288229399, 0.0030900222384855, 0.8358925362759029}},
        // form <1,0,0> metric <1.5,7,7> turbulence 0.4
        {turbulent,
         {0.8376051190855128, 0.4353693184732128, 0.6626558968455479, 0.5360120255562217}},
    };
    for (std::size_t s = 0; s < std::size(setups); ++s)
    {
        for (std::size_t i = 0; i < cracklePoints.size(); ++i)
        {
            EXPECT_NEAR(functionValue(setups[s].pattern, cracklePoints[i]), setups[s].values[i],
                        crackleEps)
                << "set-up " << s << ", point " << i;
        }
    }
}

// At a cell's point the nearest distance (form <1,0,0>) is 0, and solid gives the same value on
// both sides of it (one value per cell).
TEST(Crackle, DistanceVanishesAtACellPoint)
{
    const auto& random = scene::patternRandomTable();
    const int seed = scene::cellHash(3, -4, 5);
    const glm::dvec3 point(3 + random[seed], -4 + random[seed + 1], 5 + random[seed + 2]);
    EXPECT_NEAR(scene::patternValue(crackle({1, 0, 0}), point), 0.0, 1e-12);
    const Pattern solid = crackle({-1, 1, 0}, 2.0, 0.0, true);
    EXPECT_EQ(scene::patternValue(solid, point + glm::dvec3(0.01, 0, 0)),
              scene::patternValue(solid, point - glm::dvec3(0.01, 0, 0)));
}
