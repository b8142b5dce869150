// SPDX-License-Identifier: MIT
#pragma once

#include "Color.h"
#include "Math.h"
#include "Noise.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace osgPov::scene
{

class FunctionCode;
struct ImageMap;
struct Pigment;

/// POV-Ray 3.7's pigment patterns, as it evaluates them (the noise ones through scene/Noise.h).
enum class PatternKind
{
    Checker,        ///< list pattern, 2 entries
    Hexagon,        ///< list pattern, 3 entries
    Brick,          ///< list pattern, 2 entries (mortar, brick)
    Gradient,       ///< map pattern along `gradient`'s vector
    Radial,         ///< map pattern: the angle around y
    Onion,          ///< map pattern: distance from the origin
    Spherical,      ///< map pattern: 1 − distance, 0 beyond 1
    Cylindrical,    ///< map pattern: 1 − distance from the y axis, 0 beyond 1
    Boxed,          ///< map pattern: 1 − the largest |coordinate|, 0 beyond 1
    Planar,         ///< map pattern: 1 − |y|, 0 beyond 1
    Bozo,           ///< noise (bozo's own default map)
    Spotted,        ///< noise (the grey ramp)
    Bumps,          ///< noise, as a pigment
    Dents,          ///< noise cubed, as a pigment
    Granite,        ///< six octaves of |1 − 2·noise| at 4× the point
    Leopard,        ///< ((sin x + sin y + sin z) / 3)²
    Marble,         ///< x plus turbulence (triangle wave by default)
    Wood,           ///< distance from the z axis, rings disturbed by turbulence (triangle wave)
    Agate,          ///< a sine of z and turbulence, to the power 0.77
    Wrinkles,       ///< ten octaves of noise
    Ripples,        ///< sines of the distances to POV-Ray's wave sources, averaged
    Waves,          ///< the same, each source's wave at its own frequency and amplitude
    Crackle,        ///< cellular: a blend of the distances to the 3 nearest cell points
    Average,        ///< its pigment map's entries, each weighted by its value
    Function,       ///< `function { ... }`: the user function's value (above 1: its fraction)
    ImageMap,       ///< `image_map { ... }`: a picture's colours (no colour map)
    Spiral1,        ///< z + distance from the z axis + arms · the angle around it (in turns)
    Spiral2,        ///< the same through a triangle wave, plus a triangle wave of the distance
    Quilted,        ///< each unit cell's centre offset shaped by a cubic (control0, control1)
    Mandel,         ///< the Mandelbrot set in x, y (or a magnet one): escape time or orbit value
    Julia,          ///< a Julia set in x, y (or a magnet one) for `fractal.juliaPoint`
    Slope,          ///< the surface's slope against a direction, and its altitude (`slope`)
    PigmentPattern, ///< `pigment_pattern { P }`: the grey of pigment P (0.297 r + 0.589 g + 0.114
                    ///< b)
};

/// Whether `kind` reads noise (and so needs the noise tables).
bool usesNoise(PatternKind kind);

/// How a map pattern's value is shaped before the colour map reads it.
enum class Wave
{
    Ramp,
    Triangle,
    Sine,
    Scallop,
    Cubic,
    Poly,
};

/// mandel, julia and magnet: the iteration z → z^exponent + c (magnet: POV-Ray's magnet
/// formulas of type 1 or 2) in the pattern's x, y plane, and what the value reads where the
/// orbit escapes (exterior) or stays (interior). POV-Ray's defaults: exponent 2, interior type
/// 0 and exterior type 1, both factors 1 (checked with povray).
struct FractalParams
{
    int iterations = 1;
    int exponent = 2;           ///< 2 to 33 (mandel and julia only)
    int magnet = 0;             ///< 0: z^exponent + c; 1 or 2: magnet type
    glm::dvec2 juliaPoint{0.0}; ///< julia's c
    int interiorType = 0;       ///< 0 to 6
    double interiorFactor = 1.0;
    int exteriorType = 1; ///< 0 to 8
    double exteriorFactor = 1.0;

    bool operator==(const FractalParams& o) const
    {
        return iterations == o.iterations && exponent == o.exponent && magnet == o.magnet &&
               juliaPoint == o.juliaPoint && interiorType == o.interiorType &&
               interiorFactor == o.interiorFactor && exteriorType == o.exteriorType &&
               exteriorFactor == o.exteriorFactor;
    }
};

/// `slope V` and `slope { [point_at] V [, LOW [, HIGH]] [altitude A [, LOW [, HIGH]]] }` as
/// POV-Ray 3.7 stores them: the unit slope vector (or the point), each part's low value and
/// range (0: none), and the two parts' weights from the vectors' written lengths.
struct SlopeParams
{
    glm::dvec3 vector{0.0, 1.0, 0.0}; ///< unit; with pointAt, the point
    double low = 0.0;
    double range = 0.0;
    glm::dvec3 altitude{0.0}; ///< unit, or zero for none
    double altitudeLow = 0.0;
    double altitudeRange = 0.0;
    double slopeWeight = 1.0;
    double altitudeWeight = 0.0;
    bool pointAt = false;

    bool operator==(const SlopeParams& o) const
    {
        return vector == o.vector && low == o.low && range == o.range && altitude == o.altitude &&
               altitudeLow == o.altitudeLow && altitudeRange == o.altitudeRange &&
               slopeWeight == o.slopeWeight && altitudeWeight == o.altitudeWeight &&
               pointAt == o.pointAt;
    }
};

/// The slope pattern's raw value at a surface point (pattern space, for the altitude; world
/// space `worldPoint`, for point_at) whose world normal, facing the ray, is `normal`: POV-Ray
/// 3.7's asin of the slope, shaped by the ranges and weights, wrapped into [0, 1).
double slopePatternValue(const SlopeParams& slope, const glm::dvec3& point,
                         const glm::dvec3& worldPoint, const glm::dvec3& normal);

/// One pattern with its modifiers (the pattern's own transform lives in PigmentPattern).
struct Pattern
{
    PatternKind kind = PatternKind::Checker;
    glm::dvec3 gradient{1.0, 0.0, 0.0}; ///< `gradient V`, as written
    glm::dvec3 brickSize{8.0, 3.0, 4.5};
    double mortar = 0.5;
    Wave wave = Wave::Ramp;
    double waveExponent = 1.0; ///< poly_wave's exponent
    double frequency = 1.0;
    double phase = 0.0;
    /// `turbulence V`: the classic turbulence warp, which moves the point by dturbulence ⊙ V
    /// after every transform (marble and wood use it inside the pattern instead).
    glm::dvec3 turbulence{0.0, 0.0, 0.0};
    TurbulenceParams turbulenceParams;
    double agateTurb = 1.0; ///< agate's own turbulence weight
    /// `noise_generator N` of the pattern; 0: the scene's (global_settings).
    int noiseGenerator = 0;
    /// crackle's `form` (weights of the 1st, 2nd and 3rd nearest distance), `metric` (the
    /// exponent of its distance), `offset` (added to each distance) and `solid` (each cell one
    /// noise value instead).
    glm::dvec3 crackleForm{-1.0, 1.0, 0.0};
    double crackleMetric = 2.0;
    double crackleOffset = 0.0;
    bool crackleSolid = false;
    /// `function { ... }`: its code, null when it could not be compiled (`functionProblem`
    /// says why; the pattern is 0 then).
    std::shared_ptr<const FunctionCode> function;
    std::string functionProblem;
    /// `image_map { ... }`: the picture and how it lies.
    std::shared_ptr<const ImageMap> imageMap;
    /// `spiral1 N`, `spiral2 N`: the number of arms (POV-Ray truncates it to an integer).
    int arms = 0;
    /// `quilted`'s `control0` and `control1`: the inner points of its cubic (POV-Ray's
    /// defaults, checked with povray: both 1).
    double control0 = 1.0;
    double control1 = 1.0;
    /// mandel and julia (magnet included).
    FractalParams fractal;
    /// slope: it reads the surface, so a point alone gives 0 (as povray's pattern functions).
    SlopeParams slope;
    /// pigment_pattern: the pigment whose grey is the value, evaluated at the point this
    /// pattern reads (after its transforms and warps) through its own transforms.
    std::shared_ptr<const Pigment> pigment;

    bool operator==(const Pattern& o) const
    {
        return kind == o.kind && gradient == o.gradient && brickSize == o.brickSize &&
               mortar == o.mortar && wave == o.wave && waveExponent == o.waveExponent &&
               frequency == o.frequency && phase == o.phase && turbulence == o.turbulence &&
               turbulenceParams == o.turbulenceParams && agateTurb == o.agateTurb &&
               noiseGenerator == o.noiseGenerator && crackleForm == o.crackleForm &&
               crackleMetric == o.crackleMetric && crackleOffset == o.crackleOffset &&
               crackleSolid == o.crackleSolid && function == o.function &&
               functionProblem == o.functionProblem && imageMap == o.imageMap && arms == o.arms &&
               control0 == o.control0 && control1 == o.control1 && fractal == o.fractal &&
               slope == o.slope && pigment == o.pigment;
    }
    /// Whether the point is moved by the turbulence warp before the pattern reads it.
    bool displacedByTurbulence() const;
    /// `p` moved by the classic turbulence warp where the pattern takes it (else `p`).
    glm::dvec3 turbulenceWarped(const glm::dvec3& p) const;
    /// Whether anything of the pattern reads noise.
    bool needsNoise() const;
    /// The generator the pattern uses in a scene whose global one is `sceneGenerator`.
    NoiseGenerator generator(NoiseGenerator sceneGenerator) const;
};

/// How many entries a list pattern takes (checker 2, hexagon 3, brick 2); 0 for map patterns.
int listSize(PatternKind kind);

/// The colour of list entry `index` when the scene leaves it out (checked with povray):
/// checker blue, green; hexagon blue, green, red; brick grey mortar, red-brown brick.
Color defaultListColor(PatternKind kind, int index);

/// The pattern at `p` (pattern space), after the turbulence warp. List patterns: the index of
/// the entry (0, 1 or 2). Map patterns: the raw value, before frequency, phase and wave (not
/// always in [0, 1]: gradient goes negative, radial reaches 1.25; mapInput brings them into
/// range). `sceneGenerator`: global_settings' noise_generator.
double patternValue(const Pattern& pattern, const glm::dvec3& p,
                    NoiseGenerator sceneGenerator = NoiseGenerator::RangeCorrected);

/// The raw value of a noise pattern at the (already warped) point `p`.
double noisePatternValue(const Pattern& pattern, const glm::dvec3& p, NoiseGenerator generator);

/// crackle's raw value at the (already warped) point `p`, in [0, 1] (scene/CracklePattern.cpp).
double cracklePatternValue(const Pattern& pattern, const glm::dvec3& p, NoiseGenerator generator);

/// mandel's or julia's raw value at x, y of the (already warped) point (scene/FractalPattern.cpp):
/// not bounded to [0, 1] (the interior and exterior types scale by their factors).
double fractalPatternValue(const FractalParams& fractal, bool julia, double x, double y);

/// Frequency, phase and the wave applied to a map pattern's raw value: what the colour map
/// reads.
double mapInput(const Pattern& pattern, double raw);

/// What the colour map reads at a point already through the classic turbulence warp (a list
/// pattern: the entry's index): the values a normal's slope is taken from.
double mapValueAtWarped(const Pattern& pattern, const glm::dvec3& warped,
                        NoiseGenerator sceneGenerator);

/// quilted's shaped offset from the centre of the point's cell: its normal's tilt.
glm::dvec3 quiltedTilt(const Pattern& pattern, const glm::dvec3& warped);

/// `[value color C]` of a colour map.
struct ColorMapEntry
{
    double value = 0.0;
    Color color;

    bool operator==(const ColorMapEntry& o) const { return value == o.value && color == o.color; }
};

/// The colour a colour map gives at `input`, blended as POV-Ray blends (all five channels).
Color colorMapAt(const std::vector<ColorMapEntry>& map, double input);

/// Which entries of a colour or pigment map an input blends: `previous` weighted
/// `weightPrevious`, `next` the rest (one entry: both the same, weight 0).
struct MapBlend
{
    std::size_t previous = 0;
    std::size_t next = 0;
    double weightPrevious = 0.0;
};

/// POV-Ray's walk of a map of `count` (> 0) entries whose values `valueAt(i)` gives: never
/// sorted, the first entry whose value is not below the input, blended with the one before.
/// POV-Ray stores the values as 32-bit floats, which `valueAt` must give (asStoredFloat).
template <class ValueAt> MapBlend mapBlendAt(std::size_t count, ValueAt valueAt, double input)
{
    if (input >= valueAt(count - 1))
    {
        return {count - 1, count - 1, 0.0};
    }
    std::size_t next = 0;
    while (input > valueAt(next))
    {
        ++next;
    }
    if (next == 0 || input == valueAt(next))
    {
        return {next, next, 0.0};
    }
    return {next - 1, next, (valueAt(next) - input) / (valueAt(next) - valueAt(next - 1))};
}

/// One entry of a `pigment_map`: the pigment that lies at `value` of the map's pattern. Its
/// pattern's transform is, like the map's own, pattern space → the object's own space.
struct PigmentMapEntry
{
    double value = 0.0;
    std::shared_ptr<const Pigment> pigment;

    bool operator==(const PigmentMapEntry& o) const;
};

/// The map POV-Ray uses for a map pattern that has none: the grey ramp [0 rgb 0] [1 rgb 1].
const std::vector<ColorMapEntry>& defaultColorMap();
/// The same for `kind`: radial, bozo, marble, wood and agate have their own, the rest the ramp.
const std::vector<ColorMapEntry>& defaultColorMap(PatternKind kind);

/// `warp { ... }`: moves the point before the pattern reads it, in its place among the
/// pattern's transforms (POV-Ray undoes the last written first).
struct Warp
{
    enum class Kind
    {
        Turbulence, ///< `turbulence V octaves N omega F lambda F`: the point moves by DTurbulence·V
        Repeat, ///< `repeat V offset V flip V`: slabs of V's width along its axis, the same copy
        Planar, ///< `planar [V [, F]]`: the xy plane at z = F, turned by the orientation V
        Cylindrical, ///< `cylindrical`: (angle around y / 2π, y, distance from y)
        Spherical,   ///< `spherical`: (longitude / 2π, latitude, distance from the origin)
        Toroidal,    ///< `toroidal`: (the angles around y and around the ring, distance from it)
        Cubic,     ///< `cubic`: the six faces of a cube around the origin laid out on the xy plane
        BlackHole, ///< `black_hole C, R falloff F strength S repeat V inverse`
    };
    Kind kind = Kind::Turbulence;
    /// The pattern's transforms written before this warp (since the previous one).
    Transform before;
    glm::dvec3 turbulence{0.0};
    TurbulenceParams turbulenceParams;
    int axis = 0; ///< repeat: the axis of V and its width
    double width = 1.0;
    glm::dvec3 offset{0.0}; ///< added once per slab
    glm::dvec3 flip{1.0};   ///< −1 on the axes flipped in odd slabs
    /// The mapping warps: `orientation` (POV-Ray turns the result unless it is z), `dist_exp`
    /// (scales the angles by the distance to this power; 0 leaves them), toroidal's
    /// `major_radius`, planar's distance.
    glm::dvec3 orientation{0.0, 0.0, 1.0};
    double distExp = 0.0;
    double majorRadius = 1.0;
    double planarDistance = 0.0;
    /// black_hole: its centre and radius, `falloff`, `strength`, `inverse` (its `repeat` and
    /// `turbulence` have no typed form).
    glm::dvec3 center{0.0};
    double radius = 1.0;
    double falloff = 2.0;
    double strength = 1.0;
    bool inverted = false;

    /// The point the pattern reads in place of `p` (pattern space after this warp).
    glm::dvec3 apply(const glm::dvec3& p) const;
    bool operator==(const Warp& o) const
    {
        return kind == o.kind && before.matrix == o.before.matrix && turbulence == o.turbulence &&
               turbulenceParams == o.turbulenceParams && axis == o.axis && width == o.width &&
               offset == o.offset && flip == o.flip && orientation == o.orientation &&
               distExp == o.distExp && majorRadius == o.majorRadius &&
               planarDistance == o.planarDistance && center == o.center && radius == o.radius &&
               falloff == o.falloff && strength == o.strength && inverted == o.inverted;
    }
};

/// A patterned pigment: the pattern, its colours, and where it lies on the object.
struct PigmentPattern
{
    Pattern pattern;
    std::vector<ColorMapEntry> colorMap; ///< map patterns (empty: defaultColorMap())
    /// `pigment_map`: map patterns whose entries are pigments (then `colorMap` is unused).
    /// Its entries lie in this pattern's space: POV-Ray evaluates them at the point the pattern
    /// reads, after every transform and warp of this pattern (classic turbulence included), and
    /// its transforms are not copied into them (povray 3.7 checked).
    std::vector<PigmentMapEntry> pigmentMap;
    std::vector<Color> list; ///< list patterns: one colour per entry
    /// Pattern space → the object's own space: the pigment's and texture's transforms, then the
    /// inverse of the object transforms written before the texture (pov-model.md §7: later
    /// object transforms move the texture with the object, earlier ones do not). With warps,
    /// only those written after the last warp; the rest lie in the warps.
    Transform transform;
    /// The warps in the order written, each with the transforms written before it.
    std::vector<Warp> warps;
    /// `uv_mapping`: the pattern reads the surface's <u, v, 0>, not its point. `transform` then
    /// maps pattern space to uv space: the pattern's and texture's own transforms, which the
    /// object's never move (the uv coordinates stay on the surface).
    bool uvMapping = false;
    /// A point of the object's own space taken through the transforms and warps into the
    /// space the pattern reads (before its classic turbulence).
    glm::dvec3 toPatternSpace(const glm::dvec3& objectPoint) const;
    /// The same with the classic turbulence warp: where a pigment map's entries are evaluated.
    glm::dvec3 warpedPoint(const glm::dvec3& objectPoint) const;

    /// What the colour map reads at a point of the object's own space (a list pattern: the
    /// entry's index): the value of `function { pattern { ... } }`.
    double valueAt(const glm::dvec3& objectPoint,
                   NoiseGenerator sceneGenerator = NoiseGenerator::RangeCorrected) const;
    /// The pigment at a point of the object's own space.
    Color at(const glm::dvec3& objectPoint,
             NoiseGenerator sceneGenerator = NoiseGenerator::RangeCorrected) const;

    bool operator==(const PigmentPattern& o) const
    {
        return pattern == o.pattern && colorMap == o.colorMap && pigmentMap == o.pigmentMap &&
               list == o.list && transform.matrix == o.transform.matrix && warps == o.warps &&
               uvMapping == o.uvMapping;
    }
};

} // namespace osgPov::scene
