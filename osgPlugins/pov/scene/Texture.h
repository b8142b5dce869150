// SPDX-License-Identifier: MIT
#pragma once

#include "Color.h"
#include "GenericItem.h"
#include "ImageMap.h"
#include "Pattern.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace osgPov::scene
{

/// Whether two shared, immutable values are the same: one object, or two equal ones (a copy
/// that a transform made compares equal to what it was copied from when nothing moved).
template <class T>
bool sameValue(const std::shared_ptr<const T>& a, const std::shared_ptr<const T>& b)
{
    return a == b || (a && b && *a == *b);
}

/// The same for two lists of them, element by element.
template <class T>
bool sameValues(const std::vector<std::shared_ptr<const T>>& a,
                const std::vector<std::shared_ptr<const T>>& b)
{
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const std::shared_ptr<const T>& x, const std::shared_ptr<const T>& y)
                      { return sameValue(x, y); });
}

/// `pigment { ... }`: a solid colour, or a pattern with its colours. The default pigment is
/// black (pov-model.md §2.1).
struct Pigment
{
    /// The solid colour; with a pattern, what stands for it where one colour is needed.
    Color color;
    /// The pattern, null for a solid colour; immutable and shared between copies.
    std::shared_ptr<const PigmentPattern> pattern;
    /// What the typed form does not hold yet (noise patterns, turbulence, warps, pigment maps),
    /// in order. With an untyped pattern, from the pattern word on, the rest of the block. Null
    /// when there is none.
    GenericItemRef unrendered;

    bool operator==(const Pigment& o) const
    {
        return color == o.color && sameValue(pattern, o.pattern) && unrendered == o.unrendered;
    }
};

/// `finish { ... }`, stored as POV-Ray stores it after parsing (pov-model.md §1.1, defaults §2.1).
struct Finish
{
    glm::dvec3 ambient{0.1};
    glm::dvec3 emission{0.0};
    double diffuse = 0.6;
    double backDiffuse = 0.0;
    double brilliance = 1.0;
    double phong = 0.0;
    double phongSize = 40.0;
    double specular = 0.0;
    /// 1/roughness: POV-Ray stores the exponent, default roughness 0.05.
    double roughnessExponent = 20.0;
    double metallic = 0.0;
    /// `crand`: each light's diffuse intensity less a uniform random share of this (§1.4).
    double crand = 0.0;
    /// `reflection` (pov-model.md §1.10): the reflectivity goes from `reflectionMin` facing the
    /// ray to `reflectionMax` at grazing angles as (1 − cos)^falloff; the reflected colour is
    /// raised to `reflectionPower` (1 / exponent), tinted by the pigment with `metallic`.
    glm::dvec3 reflectionMin{0.0};
    glm::dvec3 reflectionMax{0.0};
    double reflectionFalloff = 1.0;
    double reflectionPower = 1.0;
    double reflectionMetallic = 0.0;
    bool reflectionFresnel = false;
    /// `conserve_energy`: what shows through the surface is dimmed by what it reflects
    /// (pov-model.md §1.10; nothing changes on an opaque surface).
    bool conserveEnergy = false;
    /// `irid { amount thickness T turbulence U }` (pov-model.md §1.9): each light's diffuse and
    /// highlights, and the reflection, tinted by a thin film's interference.
    double irid = 0.0;
    double iridThickness = 0.0;
    double iridTurbulence = 0.0;
    /// Finish terms without a typed form yet.
    GenericItemRef unrendered;

    bool reflects() const
    {
        return reflectionMin != glm::dvec3(0.0) || reflectionMax != glm::dvec3(0.0);
    }

    bool operator==(const Finish& o) const
    {
        return unrendered == o.unrendered && ambient == o.ambient && emission == o.emission &&
               diffuse == o.diffuse && backDiffuse == o.backDiffuse && brilliance == o.brilliance &&
               phong == o.phong && phongSize == o.phongSize && specular == o.specular &&
               roughnessExponent == o.roughnessExponent && metallic == o.metallic &&
               crand == o.crand && reflectionMin == o.reflectionMin &&
               reflectionMax == o.reflectionMax && reflectionFalloff == o.reflectionFalloff &&
               reflectionPower == o.reflectionPower && reflectionMetallic == o.reflectionMetallic &&
               reflectionFresnel == o.reflectionFresnel && conserveEnergy == o.conserveEnergy &&
               irid == o.irid && iridThickness == o.iridThickness &&
               iridTurbulence == o.iridTurbulence;
    }
};

/// One `[VALUE <HEIGHT, SLOPE>]` of a slope_map: the surface's height where the pattern has
/// that value, and its slope there. POV-Ray joins two entries by the Hermite cubic through their
/// heights and slopes (the slope per unit of the way between them, not per unit of value).
struct SlopeMapEntry
{
    double value = 0.0;
    double height = 0.0;
    double slope = 0.0;

    bool operator==(const SlopeMapEntry& o) const
    {
        return value == o.value && height == o.height && slope == o.slope;
    }
};

struct NormalPattern;

/// One entry of a normal map: the normal that the pattern's value `value` picks (a list
/// pattern's: its index; average's: its weight).
struct NormalMapEntry
{
    double value = 0.0;
    std::shared_ptr<const NormalPattern> normal;

    bool operator==(const NormalMapEntry& o) const;
};

/// `normal { PATTERN [AMOUNT] ... }`: a pattern that tilts the shading normal (docs/
/// noise-patterns.md §4). Bumps, dents, wrinkles, ripples and waves tilt it by their own vector
/// formulas; any other pattern by the slope of its value, sampled `accuracy` apart.
struct NormalPattern
{
    /// The pattern, its modifiers and where it lies (its colours are unused).
    PigmentPattern pattern;
    double amount = 0.5;
    double accuracy = 0.02;
    /// `slope_map { [VALUE <HEIGHT, SLOPE>] ... }`: what the sampled values become before
    /// their slope is taken (empty: the values themselves).
    std::vector<SlopeMapEntry> slopeMap;
    /// `normal_map { [VALUE NORMAL] ... }`, a list pattern's normals (`checker normal {A}
    /// normal {B}`) or average's: POV-Ray tilts the normal by each of the entries around the
    /// pattern's value (by every entry, for average) and blends the tilted normals by the
    /// weights a colour map's colours would have; this normal's own amount is unused. The
    /// entries lie in this pattern's space, evaluated at the point it reads, as a pigment
    /// map's do (pov-model of POV-Ray's Perturb_Normal).
    std::vector<NormalMapEntry> normalMap;

    bool operator==(const NormalPattern& o) const
    {
        return pattern == o.pattern && amount == o.amount && accuracy == o.accuracy &&
               slopeMap == o.slopeMap && normalMap == o.normalMap;
    }
};

inline bool NormalMapEntry::operator==(const NormalMapEntry& o) const
{
    return value == o.value && sameValue(normal, o.normal);
}

/// `normal { ... }`: none by default.
struct Normal
{
    std::shared_ptr<const NormalPattern> pattern; ///< null: the surface's own normal
    /// Without a pattern, the amount that a pattern started from this normal takes: POV-Ray
    /// keeps `#default { normal { bump_size F } }` for every normal written after it.
    double unpatternedAmount = 0.5;
    /// What the typed form does not hold (declared normals, ...); with an untyped pattern, the
    /// whole block.
    GenericItemRef unrendered;

    bool operator==(const Normal& o) const
    {
        return sameValue(pattern, o.pattern) && unpatternedAmount == o.unpatternedAmount &&
               unrendered == o.unrendered;
    }
};

struct Texture;
using TextureRef = std::shared_ptr<const Texture>;

/// `texture { checker texture {A} texture {B} }`: a pattern whose cells wear whole textures;
/// `texture { PATTERN texture_map { [V T]... } }`: a pattern whose value picks the textures and
/// blends the shaded colours of the two around it, as a colour map blends colours.
struct TextureList
{
    /// checker: pattern space → the object's own space (as PigmentPattern::transform).
    Transform transform;
    std::vector<TextureRef> entries; ///< two for checker
    /// texture_map: the pattern (its own transform and warps) and each entry's value; for
    /// `average`, the entries' weights. Null for checker.
    std::shared_ptr<const PigmentPattern> pattern;
    std::vector<double> values;
    /// material_map: the picture laid on the map's space (`transform` maps it as checker's),
    /// and for each pixel (row · width + column) the entry it picks (materialEntryOf). Off a
    /// `once` picture the first entry. Null otherwise.
    std::shared_ptr<const ImageMap> materialMap;
    std::shared_ptr<const std::vector<std::uint16_t>> materialEntries;

    /// Equal contents: a declared texture map put in two entries of another is copied by each
    /// entry's transform, and still one texture.
    bool operator==(const TextureList& o) const;
};

/// A texture: one plain layer (pigment, normal and finish) and the layers written after it,
/// which lie on top of it (`texture {A} texture {B}`: B is on top; pov-model.md §1.11).
struct Texture
{
    Pigment pigment;
    Normal normal;
    Finish finish;
    /// The layers above this one, from the lowest to the top.
    std::vector<TextureRef> layers;
    /// A checker of textures, which then stand for this layer's pigment, normal and finish.
    std::shared_ptr<const TextureList> list;
    /// Texture parts without a typed form yet (maps, ...).
    GenericItemRef unrendered;

    bool operator==(const Texture& o) const
    {
        return pigment == o.pigment && normal == o.normal && finish == o.finish &&
               unrendered == o.unrendered && sameValue(list, o.list) &&
               sameValues(layers, o.layers);
    }
    /// Whether a pattern lies on it or on a layer above (and so moves with transforms).
    bool patterned() const
    {
        return pigment.pattern || normal.pattern || list ||
               std::any_of(layers.begin(), layers.end(),
                           [](const TextureRef& l) { return l->patterned(); });
    }
};

/// `material { texture {...} interior {...} }`: a texture and an interior given together.
struct Material
{
    /// Laid on the object as a `texture {}` written in its place would be; absent when the
    /// material has none (the object keeps its own).
    std::optional<Texture> texture;
    /// The rest (its interior, interior_texture), kept as a "material" block, which
    /// scene::interiorOf reads.
    GenericItemRef rest;
};

inline bool TextureList::operator==(const TextureList& o) const
{
    return transform.matrix == o.transform.matrix && values == o.values &&
           sameValue(pattern, o.pattern) && sameValues(entries, o.entries) &&
           sameValue(materialMap, o.materialMap) && materialEntries == o.materialEntries;
}

/// The entry of a material_map of `count` textures that a pixel's number picks (its palette
/// index, or its stored red × 255): POV-Ray 3.7 takes a number past the count modulo it, and
/// one equal to it as the last (checked with povray renders: of three, 3 picks the third and
/// 4 the second).
inline int materialEntryOf(int number, int count)
{
    if (count <= 0)
    {
        return 0;
    }
    if (number > count)
    {
        number %= count;
    }
    return std::clamp(number, 0, count - 1);
}

/// How a move reaches a texture's patterns.
enum class TextureMove
{
    All,         ///< a transform in the texture: every pattern, uv-mapped ones among them
    OntoSurface, ///< into the object's own space: uv-mapped patterns stay (uv is on the surface)
};

/// Moves a pattern by `transform`, after its own transforms. A pigment map's entries move with
/// it: they lie in its pattern space (PigmentPattern::at).
inline void transformPattern(PigmentPattern& pattern, const Transform& transform)
{
    pattern.transform.append(transform);
}

inline bool movesPattern(const PigmentPattern& pattern, TextureMove move)
{
    return move == TextureMove::All || !pattern.uvMapping;
}

/// Moves a pigment's pattern by `transform`, applied after its own transforms (a solid colour
/// does not move). The shared pattern is copied, not changed.
inline void transformPigment(Pigment& pigment, const Transform& transform,
                             TextureMove move = TextureMove::All)
{
    if (pigment.pattern && !transform.isIdentity() && movesPattern(*pigment.pattern, move))
    {
        auto moved = std::make_shared<PigmentPattern>(*pigment.pattern);
        transformPattern(*moved, transform);
        pigment.pattern = moved;
    }
}

/// The same for a normal's pattern.
inline void transformNormal(Normal& normal, const Transform& transform,
                            TextureMove move = TextureMove::All)
{
    if (normal.pattern && !transform.isIdentity() && movesPattern(normal.pattern->pattern, move))
    {
        auto moved = std::make_shared<NormalPattern>(*normal.pattern);
        moved->pattern.transform.append(transform);
        normal.pattern = moved;
    }
}

/// Moves every pattern of a texture (pigment and normal), its layers' too.
inline void transformTexture(Texture& texture, const Transform& transform,
                             TextureMove move = TextureMove::All)
{
    transformPigment(texture.pigment, transform, move);
    transformNormal(texture.normal, transform, move);
    if (texture.list && !transform.isIdentity())
    {
        auto moved = std::make_shared<TextureList>(*texture.list);
        if (!moved->pattern || movesPattern(*moved->pattern, move))
        {
            moved->transform.append(transform);
            if (moved->pattern)
            {
                auto pattern = std::make_shared<PigmentPattern>(*moved->pattern);
                transformPattern(*pattern, transform);
                moved->pattern = pattern;
            }
        }
        for (TextureRef& entry : moved->entries)
        {
            auto entryMoved = std::make_shared<Texture>(*entry);
            transformTexture(*entryMoved, transform, move);
            entry = entryMoved;
        }
        texture.list = moved;
    }
    for (TextureRef& layer : texture.layers)
    {
        if (layer->patterned() && !transform.isIdentity())
        {
            auto moved = std::make_shared<Texture>(*layer);
            transformTexture(*moved, transform, move);
            layer = moved;
        }
    }
}

/// `uv_mapping`: a pigment's pattern reads the surface's uv coordinates (the shared pattern is
/// copied, not changed; a solid colour has none to read).
inline void uvMapPigment(Pigment& pigment)
{
    if (pigment.pattern && !pigment.pattern->uvMapping)
    {
        auto mapped = std::make_shared<PigmentPattern>(*pigment.pattern);
        mapped->uvMapping = true;
        pigment.pattern = mapped;
    }
}

/// The same for a normal's pattern.
inline void uvMapNormal(Normal& normal)
{
    if (normal.pattern && !normal.pattern->pattern.uvMapping)
    {
        auto mapped = std::make_shared<NormalPattern>(*normal.pattern);
        mapped->pattern.uvMapping = true;
        normal.pattern = mapped;
    }
}

/// `uv_mapping` at the head of a texture (or on the object that wears it): every pattern in it
/// reads the surface's uv coordinates, its layers' and its map entries' too.
inline void uvMapTexture(Texture& texture)
{
    uvMapPigment(texture.pigment);
    uvMapNormal(texture.normal);
    if (texture.list)
    {
        auto list = std::make_shared<TextureList>(*texture.list);
        if (list->pattern)
        {
            auto pattern = std::make_shared<PigmentPattern>(*list->pattern);
            pattern->uvMapping = true;
            list->pattern = pattern;
        }
        for (TextureRef& entry : list->entries)
        {
            auto mapped = std::make_shared<Texture>(*entry);
            uvMapTexture(*mapped);
            entry = mapped;
        }
        texture.list = list;
    }
    for (TextureRef& layer : texture.layers)
    {
        auto mapped = std::make_shared<Texture>(*layer);
        uvMapTexture(*mapped);
        layer = mapped;
    }
}

} // namespace osgPov::scene
