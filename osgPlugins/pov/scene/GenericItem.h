// SPDX-License-Identifier: MIT
#pragma once

#include "SourceManager.h"

#include <glm/vec3.hpp>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace osgPov::scene
{

struct Finish;
struct GenericItem;
struct LightSource;
struct Normal;
struct Object;
struct Pigment;
struct Texture;

/// Items are immutable once parsed and shared: copying a declared union copies a pointer.
using GenericItemRef = std::shared_ptr<const GenericItem>;

/// 2 to 5 numbers: a vector, or a colour (r, g, b, filter, transmit) when `isColor`.
struct GenericVector
{
    std::array<double, 5> c{0, 0, 0, 0, 0};
    int size = 3;
    bool isColor = false;

    double operator[](int i) const { return c[static_cast<std::size_t>(i)]; }
};

/// One evaluated value inside a generic item: a number, vector or colour, a string, a nested
/// block, or a declared typed value (`object { S }`, `texture { T }`), shared rather than copied.
using GenericValue =
    std::variant<double, GenericVector, std::string, GenericItemRef, std::shared_ptr<const Object>,
                 std::shared_ptr<const Pigment>, std::shared_ptr<const Finish>,
                 std::shared_ptr<const Texture>, std::shared_ptr<const Normal>>;

/// One entry of a block, in the order written. Three shapes:
///  - a keyword and the values that follow it: `scale 2`, `hollow`, `ttf "a.ttf"`,
///    `area_light <1,0,0>, <0,0,1>, 2, 2` (the first value, then more only after commas);
///  - values without a keyword (`keyword` empty): `<0,0,0>, 1`, a declared `T_Stone`;
///  - a nested block: `keyword` is the block's, the one value is its GenericItemRef.
/// `matrix <...>` keeps its 12 numbers as 12 float values; `color ...` is one colour value.
struct GenericEntry
{
    std::string keyword;
    std::vector<GenericValue> values;
    SourceLoc loc;

    /// The nested block of a block entry; nullptr for the other shapes.
    const GenericItem* block() const;
    /// The first number among the values; none when there is none.
    std::optional<double> firstNumber() const;
    /// The first colour's or vector's first three components (a number: grey) among the
    /// values; none when there is none.
    std::optional<glm::dvec3> firstColour() const;
};

/// A statement or block the scene model has no typed form for yet (union, mesh2, fog, a
/// patterned pigment, ...), with every expression already evaluated, so later stages never
/// need the SDL interpreter. A map entry `[0.5 color Red]` is an item with keyword "[".
struct GenericItem
{
    std::string keyword;
    std::vector<GenericEntry> entries;
    /// `function { ... }`: the body as written, with #declared floats replaced by their values
    /// (function bodies are not SDL expressions); `parameters` from `function(x, y) { ... }`.
    std::string text;
    std::vector<std::string> parameters;
    /// Only the parts of a typed statement that have no typed form (`sphere { ... normal {...} }`,
    /// `global_settings { radiosity {...} }`): the typed part is the object, or Scene's lights,
    /// camera or globals. Otherwise the whole statement is here.
    bool supplementsTyped = false;
    /// A declared `light_source`: the light itself, typed; `entries` hold its untyped parts
    /// and a `looks_like` entry with the object already placed.
    std::shared_ptr<const LightSource> light;
    SourceLoc loc;

    /// The first entry with `keyword`; nullptr when there is none.
    const GenericEntry* find(std::string_view keyword) const;
};

} // namespace osgPov::scene
