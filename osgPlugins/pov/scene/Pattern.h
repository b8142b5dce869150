// SPDX-License-Identifier: MIT
#pragma once

#include "Color.h"
#include "Math.h"

#include <glm/vec3.hpp>

#include <vector>

namespace osgPov::scene
{

/// The pigment patterns that need no noise function, as POV-Ray 3.7 evaluates them.
enum class PatternKind
{
    Checker,     ///< list pattern, 2 entries
    Hexagon,     ///< list pattern, 3 entries
    Brick,       ///< list pattern, 2 entries (mortar, brick)
    Gradient,    ///< map pattern along `gradient`'s vector
    Radial,      ///< map pattern: the angle around y
    Onion,       ///< map pattern: distance from the origin
    Spherical,   ///< map pattern: 1 − distance, 0 beyond 1
    Cylindrical, ///< map pattern: 1 − distance from the y axis, 0 beyond 1
    Boxed,       ///< map pattern: 1 − the largest |coordinate|, 0 beyond 1
    Planar,      ///< map pattern: 1 − |y|, 0 beyond 1
};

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

    bool operator==(const Pattern& o) const
    {
        return kind == o.kind && gradient == o.gradient && brickSize == o.brickSize &&
               mortar == o.mortar && wave == o.wave && waveExponent == o.waveExponent &&
               frequency == o.frequency && phase == o.phase;
    }
};

/// How many entries a list pattern takes (checker 2, hexagon 3, brick 2); 0 for map patterns.
int listSize(PatternKind kind);

/// The colour of list entry `index` when the scene leaves it out (checked with povray):
/// checker blue, green; hexagon blue, green, red; brick grey mortar, red-brown brick.
Color defaultListColor(PatternKind kind, int index);

/// The pattern at `p` (pattern space). List patterns: the index of the entry (0, 1 or 2).
/// Map patterns: the raw value, before frequency, phase and wave (not always in [0, 1]:
/// gradient goes negative, radial reaches 1.25; mapInput brings them into range).
double patternValue(const Pattern& pattern, const glm::dvec3& p);

/// Frequency, phase and the wave applied to a map pattern's raw value: what the colour map
/// reads.
double mapInput(const Pattern& pattern, double raw);

/// `[value color C]` of a colour map.
struct ColorMapEntry
{
    double value = 0.0;
    Color color;

    bool operator==(const ColorMapEntry& o) const { return value == o.value && color == o.color; }
};

/// The colour a colour map gives at `input`, blended as POV-Ray blends (all five channels).
Color colorMapAt(const std::vector<ColorMapEntry>& map, double input);

/// The map POV-Ray uses for a map pattern that has none: the grey ramp [0 rgb 0] [1 rgb 1].
const std::vector<ColorMapEntry>& defaultColorMap();
/// The same for `kind`: radial has its own (cyan, yellow, magenta, cyan), the rest the ramp.
const std::vector<ColorMapEntry>& defaultColorMap(PatternKind kind);

/// A patterned pigment: the pattern, its colours, and where it lies on the object.
struct PigmentPattern
{
    Pattern pattern;
    std::vector<ColorMapEntry> colorMap; ///< map patterns (empty: defaultColorMap())
    std::vector<Color> list;             ///< list patterns: one colour per entry
    /// Pattern space → the object's own space: the pigment's and texture's transforms, then the
    /// inverse of the object transforms written before the texture (pov-model.md §7: later
    /// object transforms move the texture with the object, earlier ones do not).
    Transform transform;

    /// The pigment at a point of the object's own space.
    Color at(const glm::dvec3& objectPoint) const;

    bool operator==(const PigmentPattern& o) const
    {
        return pattern == o.pattern && colorMap == o.colorMap && list == o.list &&
               transform.matrix == o.transform.matrix;
    }
};

} // namespace osgPov::scene
