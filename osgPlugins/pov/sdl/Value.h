// SPDX-License-Identifier: MIT
#pragma once

#include "scene/Camera.h"
#include "scene/GenericItem.h"
#include "scene/Object.h"
#include "scene/Scene.h"
#include "scene/Texture.h"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace osgPov::sdl
{

/// A vector of 2 to 5 components; colours are 5-component vectors (r, g, b, filter, transmit)
/// marked `isColor`, as POV-Ray's expressions treat them.
struct Vector
{
    std::array<double, 5> c{0, 0, 0, 0, 0};
    int size = 3;
    bool isColor = false;

    double operator[](int i) const { return c[static_cast<std::size_t>(i)]; }
    double& operator[](int i) { return c[static_cast<std::size_t>(i)]; }
};

/// A large immutable value kept behind a shared pointer, so that sdl::Value stays small (every
/// float of every expression is a Value) and copying a declared object copies a pointer.
template <class T> struct Boxed
{
    std::shared_ptr<const T> pointer;

    Boxed(T value) : pointer(std::make_shared<const T>(std::move(value))) {}
    explicit Boxed(std::shared_ptr<const T> p) : pointer(std::move(p)) {}
    const T& get() const { return *pointer; }
};

struct ArrayValue;
/// Arrays are shared while read and copied when assigned (#declare B = A copies, as POV-Ray).
using ArrayRef = std::shared_ptr<ArrayValue>;
/// A statement kept generically (see scene::GenericItem).
using ItemRef = std::shared_ptr<const scene::GenericItem>;

/// Everything an SDL identifier or expression can hold.
using Value = std::variant<double, Vector, std::string, Boxed<scene::Pigment>, Boxed<scene::Finish>,
                           Boxed<scene::Texture>, ArrayRef, ItemRef, Boxed<scene::Object>,
                           Boxed<scene::Camera>, Boxed<scene::SkySphere>, Boxed<scene::Material>,
                           Boxed<scene::Normal>>;

/// `array[N][M]...`: dimensions and the elements in row-major order; an element that was never
/// assigned is empty (`defined(A[i])` is false).
struct ArrayValue
{
    std::vector<std::size_t> dimensions;
    std::vector<std::optional<Value>> elements;
};

/// "float", "vector", "colour", "string", "pigment", ... for messages.
const char* valueKindName(const Value& value);

} // namespace osgPov::sdl
