// SPDX-License-Identifier: MIT
// POV-Ray 3.7's noise-free pigment patterns, as povray itself evaluates them. Every rule here was
// checked against povray 3.7.0 with `function { pattern {...} }` / `function { pigment {...} }`
// probes; the noise patterns are in NoisePattern.cpp (docs/noise-patterns.md).
#include "Pattern.h"
#include "Function.h"
#include "ImageMap.h"
#include "Noise.h"
#include "Texture.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace osgPov::scene
{

namespace
{

/// POV-Ray's EPSILON: checker and brick nudge points by it so that a face lying exactly on a
/// cell boundary (a plane at y = 0) falls wholly into one cell instead of flickering.
constexpr double kEpsilon = 1e-10;

/// POV-Ray wraps frequency·raw + phase with this modulus, not 1, so that a value of exactly 1
/// (the top of a gradient) still reads the last colour-map entry.
constexpr double kWaveModulus = 1.00001;

constexpr double kPi = 3.14159265358979323846;

/// The density-style clip of spherical, cylindrical, boxed and planar: 1 at the centre falling to
/// 0 at distance 1, and 0 (not 1) from distance 1 outwards.
double clipDensity(double r)
{
    if (r < 0.0)
    {
        return 1.0;
    }
    if (r > 1.0)
    {
        return 0.0;
    }
    return 1.0 - r;
}

/// Fractional part in [0, 1) as brick computes it: truncate, then lift negatives by one.
double wrapUnit(double a)
{
    double f = a - std::trunc(a);
    if (f < 0.0)
    {
        f += 1.0;
    }
    return f;
}

int checkerIndex(const glm::dvec3& p)
{
    const double sum =
        std::floor(p.x + kEpsilon) + std::floor(p.y + kEpsilon) + std::floor(p.z + kEpsilon);
    return (static_cast<long long>(sum) & 1) ? 1 : 0;
}

/// Hexagon's grid: the xz plane cut into blocks half a hexagon side wide and √3/2 high, 6 × 6
/// blocks repeating. POV-Ray rounds √3/2 to 0.866025404 and the 6-block height to 5.196152424;
/// using the same numbers keeps the cell edges where povray draws them.
constexpr double kHexBlockWidth = 0.5;
constexpr double kHexBlockHeight = 0.866025404;
constexpr double kHexGridHeight = 5.196152424;

/// Entries of the blocks that lie wholly in one hexagon, indexed by the block's row.
constexpr std::array<int, 6> kHexOuterColumns = {0, 1, 1, 2, 2, 0}; // columns 0 and 5
constexpr std::array<int, 6> kHexInnerColumns = {2, 2, 0, 0, 1, 1}; // columns 2 and 3
/// Columns 1 and 4 are cut by a hexagon edge along the block's diagonal.
constexpr std::array<int, 6> kHexBelowDiagonal = {0, 2, 1, 0, 2, 1};
constexpr std::array<int, 6> kHexAboveDiagonal = {2, 1, 0, 2, 1, 0};

int hexagonIndex(const glm::dvec3& p)
{
    const double x = std::abs(p.x);
    // Negative z is shifted by one grid height instead of mirrored, so the tiling continues.
    const double z = p.z < 0.0 ? kHexGridHeight - std::abs(p.z) : p.z;

    double xs = x / kHexBlockWidth;
    double zs = z / kHexBlockHeight;
    xs -= std::floor(xs / 6.0) * 6.0;
    zs -= std::floor(zs / 6.0) * 6.0;
    // The wrap can round up to exactly 6; the modulo keeps the block in the grid.
    const int column = static_cast<int>(std::floor(xs)) % 6;
    const int row = static_cast<int>(std::floor(zs)) % 6;

    if (column == 0 || column == 5)
    {
        return kHexOuterColumns[row];
    }
    if (column == 2 || column == 3)
    {
        return kHexInnerColumns[row];
    }
    double u = xs - column;
    const double v = zs - row;
    if ((column + row) % 2 == 1)
    {
        u = 1.0 - u; // this block's edge slopes the other way
    }
    if (u == 0.0)
    {
        u = 0.0001; // POV-Ray's guard against dividing by zero
    }
    return (v / u) < 1.0 ? kHexBelowDiagonal[row] : kHexAboveDiagonal[row];
}

/// Brick: 0 in the mortar, 1 in a brick. Courses are brickSize.y high; odd and even courses are
/// offset by half a brick in x (end joints) and in z (facing joints).
int brickIndex(const glm::dvec3& point, const glm::dvec3& size, double mortar)
{
    // Shifting by the mortar (plus POV's epsilon) puts the origin at a brick's lower corner.
    const glm::dvec3 p = point + glm::dvec3(mortar + kEpsilon);
    const glm::dvec3 joint = glm::dvec3(mortar) / size;

    if (wrapUnit(p.y / size.y) <= joint.y)
    {
        return 0; // bed joint between courses
    }
    const bool evenCourse = wrapUnit(p.y / size.y * 0.5) <= 0.5;
    const double endOffset = evenCourse ? 0.0 : 0.5;
    const double faceOffset = evenCourse ? 0.5 : 0.0;
    if (wrapUnit(p.x / size.x + endOffset) <= joint.x)
    {
        return 0; // end joint
    }
    if (wrapUnit(p.z / size.z + faceOffset) <= joint.z)
    {
        return 0; // joint seen on the x–y faces
    }
    return 1;
}

double gradientValue(const glm::dvec3& p, const glm::dvec3& direction)
{
    const double length = glm::length(direction);
    if (length == 0.0)
    {
        return 0.0;
    }
    // POV-Ray normalises `gradient V`: only its direction matters.
    const double g = glm::dot(p, direction / length);
    // Only the positive side is wrapped here; mapInput wraps the negative side.
    return g > 1.0 ? std::fmod(g, 1.0) : g;
}

double radialValue(const glm::dvec3& p)
{
    // On (a small square around) the y axis the angle is undefined; POV-Ray picks 0.25.
    if (std::abs(p.x) < 0.001 && std::abs(p.z) < 0.001)
    {
        return 0.25;
    }
    return 0.25 + (std::atan2(p.x, p.z) + kPi) / (2.0 * kPi);
}

double triangleWave(double v)
{
    const double t = v - std::floor(v);
    return t >= 0.5 ? 2.0 * (1.0 - t) : 2.0 * t;
}

Color lerp(const Color& a, const Color& b, double wa)
{
    const double wb = 1.0 - wa;
    Color c;
    c.rgb = a.rgb * wa + b.rgb * wb;
    c.filter = a.filter * wa + b.filter * wb;
    c.transmit = a.transmit * wa + b.transmit * wb;
    return c;
}

Color rgb(double r, double g, double b)
{
    Color c;
    c.rgb = {r, g, b};
    return c;
}

/// Radial's own default map (cyan, yellow, magenta, cyan), not the gray ramp.
const std::vector<ColorMapEntry>& radialDefaultColorMap()
{
    static const std::vector<ColorMapEntry> map = {
        {0.0, rgb(0, 1, 1)}, {0.333, rgb(1, 1, 0)}, {0.666, rgb(1, 0, 1)}, {1.0, rgb(0, 1, 1)}};
    return map;
}

/// The noise patterns' own default maps (the rest use the grey ramp).
const std::vector<ColorMapEntry>& noiseDefaultColorMap(PatternKind kind)
{
    static const std::vector<ColorMapEntry> bozo = {{0.4, rgb(1, 1, 1)}, {0.4, rgb(0, 1, 0)},
                                                    {0.6, rgb(0, 1, 0)}, {0.6, rgb(0, 0, 1)},
                                                    {0.8, rgb(0, 0, 1)}, {0.8, rgb(1, 0, 0)}};
    static const std::vector<ColorMapEntry> marble = {
        {0.0, rgb(0.9, 0.8, 0.8)}, {0.9, rgb(0.9, 0.08, 0.08)}, {0.9, rgb(0, 0, 0)}};
    static const std::vector<ColorMapEntry> wood = {{0.6, rgb(0.666, 0.312, 0.2)},
                                                    {0.6, rgb(0.4, 0.1333, 0.066)}};
    static const std::vector<ColorMapEntry> agate = {
        {0.0, rgb(1, 1, 1)},       {0.5, rgb(0.95, 0.75, 0.5)}, {0.5, rgb(0.9, 0.7, 0.5)},
        {0.6, rgb(0.9, 0.7, 0.4)}, {0.6, rgb(1, 0.7, 0.4)},     {1.0, rgb(0.6, 0.3, 0.0)}};
    switch (kind)
    {
    case PatternKind::Bozo:
        return bozo;
    case PatternKind::Marble:
        return marble;
    case PatternKind::Wood:
        return wood;
    default:
        return agate;
    }
}

} // namespace

Color defaultListColor(PatternKind kind, int index)
{
    switch (kind)
    {
    case PatternKind::Brick:
        return index == 0 ? rgb(0.5, 0.5, 0.5) : rgb(0.6, 0.15, 0.15);
    case PatternKind::Hexagon:
    {
        static const std::array<Color, 3> colors = {rgb(0, 0, 1), rgb(0, 1, 0), rgb(1, 0, 0)};
        return colors[static_cast<size_t>(index)];
    }
    default: // checker
        return index == 0 ? rgb(0, 0, 1) : rgb(0, 1, 0);
    }
}

int listSize(PatternKind kind)
{
    switch (kind)
    {
    case PatternKind::Checker:
    case PatternKind::Brick:
        return 2;
    case PatternKind::Hexagon:
        return 3;
    default:
        return 0;
    }
}

bool usesNoise(PatternKind kind)
{
    return kind >= PatternKind::Bozo && kind <= PatternKind::Wrinkles &&
           kind != PatternKind::Leopard;
}

bool Pattern::displacedByTurbulence() const
{
    return kind != PatternKind::Marble && kind != PatternKind::Wood &&
           turbulence != glm::dvec3(0.0);
}

bool Pattern::needsNoise() const
{
    return usesNoise(kind) || turbulence != glm::dvec3(0.0) ||
           (kind == PatternKind::Crackle && crackleSolid);
}

NoiseGenerator Pattern::generator(NoiseGenerator sceneGenerator) const
{
    return noiseGenerator >= 1 && noiseGenerator <= 3 ? static_cast<NoiseGenerator>(noiseGenerator)
                                                      : sceneGenerator;
}

glm::dvec3 Pattern::turbulenceWarped(const glm::dvec3& p) const
{
    if (!displacedByTurbulence())
    {
        return p;
    }
    return p + dturbulence(p, storedTurbulence(turbulenceParams)) * turbulence;
}

namespace
{

/// spiral1 and spiral2: around the z axis, `arms` turns of the value per turn of the angle
/// (measured from −y, as POV-Ray's asin form gives it). Unlike marble they take the classic
/// turbulence twice: the point has moved by it, and its x amount times the turbulence there
/// is added (checked with povray).
double spiralValue(const Pattern& pattern, const glm::dvec3& p, NoiseGenerator generator)
{
    const double radius = std::sqrt(p.x * p.x + p.y * p.y);
    double angle = 0.0;
    if (radius != 0.0)
    {
        const double a = std::asin(std::clamp(p.y / radius, -1.0, 1.0));
        angle = p.x < 0.0 ? 1.5 * kPi - a : 0.5 * kPi + a;
    }
    const double turb =
        pattern.turbulence.x == 0.0
            ? 0.0
            : pattern.turbulence.x *
                  turbulence(p, storedTurbulence(pattern.turbulenceParams), generator);
    const double value = p.z + radius + pattern.arms * angle / (2.0 * kPi) + turb;
    return pattern.kind == PatternKind::Spiral1 ? value
                                                : triangleWave(value) + triangleWave(radius);
}

/// quilted's offset from the centre of the point's unit cell, scaled by the cubic through 0,
/// control0, control1 and 1 of its length (POV-Ray's, with its 1 / sqrt(3/4)): the value as a
/// pigment (the mean of its absolute coordinates), the tilt as a normal (the vector itself).
glm::dvec3 quiltedOffset(const Pattern& pattern, const glm::dvec3& p)
{
    const glm::dvec3 v = p - glm::floor(p) - glm::dvec3(0.5);
    const double t = glm::length(v);
    const double u = 1.0 - t;
    const double cubic =
        (t * t * t + 3.0 * t * u * u * pattern.control0 + 3.0 * t * t * u * pattern.control1) *
        1.154700538;
    return v * cubic;
}

/// ripples and waves: the mean over POV-Ray's wave sources of sin(2π·(d·f + phase)), d the
/// distance to the source (1 at the source itself) and f the frequency; waves multiplies f by
/// the source's own frequency and divides the sine by it. ripples maps the mean onto
/// (1 + mean) / 2, waves onto (2.5 + mean) / 5. The frequency and phase act here and again in
/// mapInput, as in povray (checked: `ripples frequency 3 phase 0.2` at five points). povray's
/// parse-time functions read ten sources whatever `number_of_waves` says, and so does this.
double wavesValue(const Pattern& pattern, const glm::dvec3& p)
{
    static const std::vector<WaveSource> sources = waveSources(10);
    const bool waves = pattern.kind == PatternKind::Waves;
    double sum = 0.0;
    for (const WaveSource& s : sources)
    {
        double d = glm::length(p - s.center);
        if (d == 0.0)
        {
            d = 1.0;
        }
        const double f = waves ? pattern.frequency * s.frequency : pattern.frequency;
        const double wave = std::sin(2.0 * kPi * (d * f + pattern.phase));
        sum += waves ? wave / s.frequency : wave;
    }
    const double mean = sum / static_cast<double>(sources.size());
    return waves ? 0.2 * (2.5 + mean) : 0.5 * (1.0 + mean);
}

/// The raw value at a point already through the classic turbulence warp.
double warpedPatternValue(const Pattern& pattern, const glm::dvec3& p,
                          NoiseGenerator sceneGenerator)
{
    if (usesNoise(pattern.kind) || pattern.kind == PatternKind::Leopard)
    {
        return noisePatternValue(pattern, p, pattern.generator(sceneGenerator));
    }
    switch (pattern.kind)
    {
    case PatternKind::Checker:
        return checkerIndex(p);
    case PatternKind::Hexagon:
        return hexagonIndex(p);
    case PatternKind::Brick:
        return brickIndex(p, pattern.brickSize, asStoredFloat(pattern.mortar));
    case PatternKind::Gradient:
        return gradientValue(p, pattern.gradient);
    case PatternKind::Radial:
        return radialValue(p);
    case PatternKind::Onion:
        return std::fmod(glm::length(p), 1.0);
    case PatternKind::Spherical:
        return clipDensity(glm::length(p));
    case PatternKind::Cylindrical:
        return clipDensity(std::sqrt(p.x * p.x + p.z * p.z));
    case PatternKind::Boxed:
        return clipDensity(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
    case PatternKind::Planar:
        return clipDensity(std::abs(p.y));
    case PatternKind::Crackle:
        return cracklePatternValue(pattern, p, pattern.generator(sceneGenerator));
    case PatternKind::Spiral1:
    case PatternKind::Spiral2:
        return spiralValue(pattern, p, pattern.generator(sceneGenerator));
    case PatternKind::Quilted:
    {
        const glm::dvec3 q = glm::abs(quiltedOffset(pattern, p));
        return (q.x + q.y + q.z) / 3.0;
    }
    case PatternKind::Ripples:
    case PatternKind::Waves:
        return wavesValue(pattern, p);
    case PatternKind::Mandel:
    case PatternKind::Julia:
        return fractalPatternValue(pattern.fractal, pattern.kind == PatternKind::Julia, p.x, p.y);
    case PatternKind::Slope:
        return 0.0; // no surface at a point alone: povray's pattern functions give 0 too
    case PatternKind::PigmentPattern:
    {
        const Pigment* pigment = pattern.pigment.get();
        if (!pigment)
        {
            return 0.0;
        }
        return (pigment->pattern ? pigment->pattern->at(p, sceneGenerator) : pigment->color).grey();
    }
    case PatternKind::Function:
    {
        // POV-Ray keeps the fraction of values above 1 (povray 3.7: 1 → 1, 1.25 → 0.25, 2 → 0);
        // mapInput wraps the negative ones.
        const double v = pattern.function ? pattern.function->at(p) : 0.0;
        return v > 1.0 ? std::fmod(v, 1.0) : v;
    }
    default:
        return 0.0;
    }
}

/// What the colour map reads at a point already through the classic turbulence warp (a list
/// pattern: the entry's index).
double warpedMapValue(const Pattern& pattern, const glm::dvec3& p, NoiseGenerator sceneGenerator)
{
    const double value = warpedPatternValue(pattern, p, sceneGenerator);
    return listSize(pattern.kind) > 0 ? value : mapInput(pattern, value);
}

} // namespace

double patternValue(const Pattern& pattern, const glm::dvec3& point, NoiseGenerator sceneGenerator)
{
    return warpedPatternValue(pattern, pattern.turbulenceWarped(point), sceneGenerator);
}

double mapValueAtWarped(const Pattern& pattern, const glm::dvec3& warped,
                        NoiseGenerator sceneGenerator)
{
    return warpedMapValue(pattern, warped, sceneGenerator);
}

glm::dvec3 quiltedTilt(const Pattern& pattern, const glm::dvec3& warped)
{
    return quiltedOffset(pattern, warped);
}

double mapInput(const Pattern& pattern, double raw)
{
    double v = raw;
    const double frequency = asStoredFloat(pattern.frequency);
    // POV-Ray skips this step, phase included, when the frequency is 0.
    if (frequency != 0.0)
    {
        v = std::fmod(v * frequency + asStoredFloat(pattern.phase), kWaveModulus);
    }
    if (v < 0.0)
    {
        v -= std::floor(v); // negative values (gradient's far side, negative frequency) wrap
    }

    switch (pattern.wave)
    {
    case Wave::Ramp:
        return v;
    case Wave::Triangle:
        return triangleWave(v);
    case Wave::Sine:
        return (1.0 + std::sin(2.0 * kPi * v)) * 0.5;
    case Wave::Scallop:
        return std::abs(std::sin(kPi * v));
    case Wave::Cubic:
        return v * v * (3.0 - 2.0 * v);
    case Wave::Poly:
        return std::pow(v, asStoredFloat(pattern.waveExponent));
    }
    return v;
}

Color colorMapAt(const std::vector<ColorMapEntry>& map, double input)
{
    if (map.empty())
    {
        return Color{};
    }
    // POV-Ray stores the entries' values as 32-bit floats: [0.3 ...] sits at 0.300000012, so an
    // input of 0.300000005 is still below it. Comparing against the same numbers puts hard edges
    // where povray puts them.
    const MapBlend blend = mapBlendAt(
        map.size(), [&map](size_t i) { return asStoredFloat(map[i].value); }, input);
    if (blend.previous == blend.next)
    {
        return map[blend.next].color;
    }
    return lerp(map[blend.previous].color, map[blend.next].color, blend.weightPrevious);
}

bool PigmentMapEntry::operator==(const PigmentMapEntry& o) const
{
    return value == o.value &&
           (pigment == o.pigment || (pigment && o.pigment && *pigment == *o.pigment));
}

const std::vector<ColorMapEntry>& defaultColorMap()
{
    static const std::vector<ColorMapEntry> map = {{0.0, rgb(0, 0, 0)}, {1.0, rgb(1, 1, 1)}};
    return map;
}

const std::vector<ColorMapEntry>& defaultColorMap(PatternKind kind)
{
    switch (kind)
    {
    case PatternKind::Radial:
        return radialDefaultColorMap();
    case PatternKind::Bozo:
    case PatternKind::Marble:
    case PatternKind::Wood:
    case PatternKind::Agate:
        return noiseDefaultColorMap(kind);
    default:
        return defaultColorMap();
    }
}

namespace
{

/// POV-Ray's turn of a mapping warp's result by its orientation (none for z).
glm::dvec3 oriented(const glm::dvec3& p, const glm::dvec3& o)
{
    if (o == glm::dvec3(0.0, 0.0, 1.0))
    {
        return p;
    }
    return {o.x * p.z + o.y * p.x + o.z * p.x, o.x * p.y - o.y * p.z + o.z * p.y,
            -o.x * p.x + o.y * p.y + o.z * p.z};
}

/// dist_exp: the distance to that power (1 for 0).
double distanceScale(double distance, double exponent)
{
    return exponent == 0.0 ? 1.0 : exponent == 1.0 ? distance : std::pow(distance, exponent);
}

/// The cubic warp: each face of the cube around the origin to its place on the xy plane.
glm::dvec3 cubicWarp(const glm::dvec3& p)
{
    const glm::dvec3 a = glm::abs(p);
    const double third = 1.0 / 3.0;
    if (p.x >= 0 && p.x >= a.y && p.x >= a.z)
    {
        return {0.75 - 0.125 * (p.z / p.x + 1.0), third + third * 0.5 * (p.y / p.x + 1.0), p.x};
    }
    if (p.y >= 0 && p.y >= a.x && p.y >= a.z)
    {
        return {0.25 + 0.125 * (p.x / p.y + 1.0), 1.0 - third * 0.5 * (p.z / p.y + 1.0), p.y};
    }
    if (p.z >= 0 && p.z >= a.x && p.z >= a.y)
    {
        return {0.25 + 0.125 * (p.x / p.z + 1.0), third + third * 0.5 * (p.y / p.z + 1.0), p.z};
    }
    if (p.x < 0 && p.x <= -a.y && p.x <= -a.z)
    {
        return {0.125 * (p.z / -p.x + 1.0), third + third * 0.5 * (p.y / -p.x + 1.0), -p.x};
    }
    if (p.y < 0 && p.y <= -a.x && p.y <= -a.z)
    {
        return {0.25 + 0.125 * (p.x / -p.y + 1.0), third * 0.5 * (p.z / -p.y + 1.0), -p.y};
    }
    return {1.0 - 0.125 * (p.x / -p.z + 1.0), third + third * 0.5 * (p.y / -p.z + 1.0), -p.z};
}

/// POV-Ray's repeat warp (povray 3.7 checked): the slab's copy of the first, flipped in odd
/// slabs (a flipped axis stays within the slab), moved by the offset once per slab.
glm::dvec3 repeated(const Warp& w, glm::dvec3 p)
{
    const double slab = std::floor(p[w.axis] / w.width);
    p[w.axis] -= slab * w.width;
    if (static_cast<long long>(slab) & 1)
    {
        p *= w.flip;
        if (w.flip[w.axis] < 0.0)
        {
            p[w.axis] += w.width;
        }
    }
    return p + slab * w.offset;
}

} // namespace

glm::dvec3 Warp::apply(const glm::dvec3& p) const
{
    switch (kind)
    {
    case Kind::Turbulence:
        return p + dturbulence(p, storedTurbulence(turbulenceParams)) * turbulence;
    case Kind::Repeat:
        return repeated(*this, p);
    case Kind::Planar:
        return oriented({p.x, p.y, planarDistance}, orientation);
    case Kind::Cylindrical:
    {
        const double across = std::sqrt(p.x * p.x + p.z * p.z);
        if (across == 0.0)
        {
            return p; // POV-Ray leaves the axis as it is
        }
        return oriented({turnAroundY(p.x, p.z) * distanceScale(across, distExp), p.y, across},
                        orientation);
    }
    case Kind::Spherical:
    {
        const double distance = glm::length(p);
        if (distance == 0.0)
        {
            return p;
        }
        const glm::dvec3 n = p / distance;
        const double latitude = 0.5 + std::asin(std::clamp(n.y, -1.0, 1.0)) / M_PI;
        const double longitude = n.x == 0.0 && n.z == 0.0 ? 0.0 : turnAroundY(n.x, n.z);
        const double s = distanceScale(distance, distExp);
        return oriented({longitude * s, latitude * s, distance}, orientation);
    }
    case Kind::Toroidal:
    {
        const double across = std::sqrt(p.x * p.x + p.z * p.z);
        if (across == 0.0)
        {
            return p;
        }
        const double ring = across - majorRadius;
        const double distance = std::sqrt(ring * ring + p.y * p.y);
        double phi = std::acos(std::clamp(-ring / distance, -1.0, 1.0));
        if (p.y > 0.0)
        {
            phi = 2.0 * M_PI - phi;
        }
        const double s = distanceScale(distance, distExp);
        return oriented({turnAroundY(p.x, p.z) * s, phi / (2.0 * M_PI) * s, distance}, orientation);
    }
    case Kind::Cubic:
        return cubicWarp(p);
    case Kind::BlackHole:
    {
        const glm::dvec3 delta = p - center;
        const double length = glm::length(delta);
        if (length >= radius)
        {
            return p;
        }
        const double pull = std::min(std::pow((radius - length) / radius, falloff) * strength, 1.0);
        return p + delta * (inverted ? -pull : pull);
    }
    }
    return p;
}

glm::dvec3 PigmentPattern::toPatternSpace(const glm::dvec3& objectPoint) const
{
    glm::dvec3 p = glm::dvec3(transform.inverse * glm::dvec4(objectPoint, 1.0));
    for (std::size_t k = warps.size(); k-- > 0;)
    {
        p = warps[k].apply(p);
        p = glm::dvec3(warps[k].before.inverse * glm::dvec4(p, 1.0));
    }
    return p;
}

glm::dvec3 PigmentPattern::warpedPoint(const glm::dvec3& objectPoint) const
{
    return pattern.turbulenceWarped(toPatternSpace(objectPoint));
}

double PigmentPattern::valueAt(const glm::dvec3& objectPoint, NoiseGenerator sceneGenerator) const
{
    return warpedMapValue(pattern, warpedPoint(objectPoint), sceneGenerator);
}

Color PigmentPattern::at(const glm::dvec3& objectPoint, NoiseGenerator sceneGenerator) const
{
    if (pattern.kind == PatternKind::ImageMap)
    {
        // POV-Ray's image map: the picture at the warped point, no colour map.
        return pattern.imageMap ? pattern.imageMap->colorAt(warpedPoint(objectPoint)) : Color{};
    }
    // The pattern and its map's entries read the same point.
    const glm::dvec3 entryPoint = warpedPoint(objectPoint);
    const double value = warpedMapValue(pattern, entryPoint, sceneGenerator);
    const auto entryAt = [&](size_t i)
    {
        const Pigment& p = *pigmentMap[i].pigment;
        return p.pattern ? p.pattern->at(entryPoint, sceneGenerator) : p.color;
    };
    if (listSize(pattern.kind) > 0)
    {
        const int index = static_cast<int>(value);
        if (static_cast<size_t>(index) < pigmentMap.size())
        {
            return entryAt(static_cast<size_t>(index));
        }
        // Entries the scene leaves out keep POV-Ray's defaults (`checker rgb 1` is white/green).
        if (static_cast<size_t>(index) < list.size())
        {
            return list[static_cast<size_t>(index)];
        }
        return defaultListColor(pattern.kind, index);
    }

    if (!pigmentMap.empty())
    {
        if (pattern.kind == PatternKind::Average)
        {
            // Each entry weighted by its value (POV-Ray's average).
            Color sum{};
            double total = 0.0;
            for (size_t i = 0; i < pigmentMap.size(); ++i)
            {
                const double weight = asStoredFloat(pigmentMap[i].value);
                const Color c = entryAt(i);
                sum.rgb += c.rgb * weight;
                sum.filter += c.filter * weight;
                sum.transmit += c.transmit * weight;
                total += weight;
            }
            if (total != 0.0)
            {
                sum.rgb /= total;
                sum.filter /= total;
                sum.transmit /= total;
            }
            return sum;
        }
        const MapBlend blend = mapBlendAt(
            pigmentMap.size(), [this](size_t i) { return asStoredFloat(pigmentMap[i].value); },
            value);
        if (blend.previous == blend.next)
        {
            return entryAt(blend.next);
        }
        return lerp(entryAt(blend.previous), entryAt(blend.next), blend.weightPrevious);
    }
    const auto& map = colorMap.empty() ? defaultColorMap(pattern.kind) : colorMap;
    return colorMapAt(map, value);
}

} // namespace osgPov::scene
