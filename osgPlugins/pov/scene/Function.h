// SPDX-License-Identifier: MIT
#pragma once

// A user function of the scene (`function { ... }`) as code for a small stack machine: the
// front end compiles it once, and whatever needs its values (an isosurface's mesh and ray
// tests, SDL calls) runs it as often as it likes. Pure and const: any thread may run it.

#include "Texture.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace osgPov::scene
{

/// The float functions a function body may call (POV-Ray 3.7's function VM).
enum class MathFunction : std::uint8_t
{
    Abs,
    Acos,
    Acosh,
    Asin,
    Asinh,
    Atan,
    Atan2,
    Atanh,
    Ceil,
    Cos,
    Cosh,
    Degrees,
    Exp,
    Floor,
    Int,
    Ln,
    Log,
    Max, ///< any number of arguments, as Min
    Min,
    Mod,
    Pow,
    Radians,
    Select, ///< select(A, B, C): A < 0 ? B : C; select(A, B, C, D): A < 0 ? B : A = 0 ? C : D
    Sin,
    Sinh,
    Sqrt,
    Tan,
    Tanh,
};

class FunctionCode
{
public:
    enum class Op : std::uint8_t
    {
        Number,    ///< push `number`
        Parameter, ///< push argument `index`
        Negate,
        Not,
        Add,
        Subtract,
        Multiply,
        Divide, ///< a zero divisor gives inf or nan, as in POV-Ray's VM
        Less,
        LessEqual,
        Greater,
        GreaterEqual,
        Equal,
        NotEqual,
        And,
        Or,
        Math,     ///< MathFunction `index` of the top `count` values
        Call,     ///< callee `index` on the top `count` values; of a colour, channel `number`
        Internal, ///< POV-Ray's internal function `index` (scene/InternalFunctions.h)
    };
    struct Instruction
    {
        Op op = Op::Number;
        std::uint16_t count = 0;
        std::uint32_t index = 0;
        double number = 0.0;
    };

    /// The channels `.red` ... `.gray` of a colour function, for Op::Call's `number`.
    enum Channel
    {
        Red,
        Green,
        Blue,
        Filter,
        Transmit,
        Gray, ///< POV-Ray's grey: 0.297 red + 0.589 green + 0.114 blue
    };

    FunctionCode() = default;
    /// `function { pattern { P } }`: the value P gives its colour map (a list pattern: the
    /// entry's index), or, `colour`, `function { pigment { P } }`: P's colour (a vector).
    FunctionCode(const Pigment& pigment, bool colour, NoiseGenerator generator);
    /// `function { transform { T } }`: the point (x, y, z) moved by T, a vector.
    explicit FunctionCode(const Transform& transform);

    /// Appends an instruction; the code must leave exactly one value (checked by finish()).
    void push(const Instruction& instruction) { _code.push_back(instruction); }
    /// Registers a function this one calls; returns its index for Op::Call.
    std::uint32_t addCallee(std::shared_ptr<const FunctionCode> callee);
    /// Checks the stack discipline and records the stack depth; false (and `why`) when the
    /// code does not leave exactly one value or needs more than maxStack values.
    bool finish(int parameterCount, std::string& why);

    int parameterCount() const { return _parameterCount; }
    /// Whether it is a pigment's function, whose value is a colour.
    bool isColor() const { return _pigment && _colour; }
    /// Whether it is a transform's function, whose value is a point.
    bool isVector() const { return _transform.has_value(); }
    /// A transform function's point for x, y, z = args[0 .. 3).
    glm::dvec3 vector(const double* args) const;
    /// A transform function's transform (null for others).
    const Transform* transform() const { return _transform ? &*_transform : nullptr; }
    /// The value at `args` (parameterCount() of them); a colour function's red.
    double evaluate(const double* args) const;
    /// A colour function's value at x, y, z = args[0 .. 3).
    Color color(const double* args) const;
    /// The value at a point, for functions of x, y, z (more parameters are 0).
    double at(const glm::dvec3& p) const;
    /// The gradient by central differences of step `h`, for functions of x, y, z.
    glm::dvec3 gradient(const glm::dvec3& p, double h) const;

    /// What a translator (the GLSL of function patterns) reads: the instructions, the callees
    /// of Op::Call, and a pattern or pigment function's pigment (null for code).
    const std::vector<Instruction>& code() const { return _code; }
    const std::vector<std::shared_ptr<const FunctionCode>>& callees() const { return _callees; }
    const Pigment* pigment() const { return _pigment ? &*_pigment : nullptr; }

    static constexpr int maxStack = 64;
    /// How deep calls may nest (each level evaluates on the machine's stack).
    static constexpr int maxCallDepth = 100;

private:
    std::vector<Instruction> _code;
    std::vector<std::shared_ptr<const FunctionCode>> _callees;
    int _parameterCount = 0;
    int _callDepth = 1; ///< this function and the deepest chain of calls below it
    /// A pattern or pigment function's pigment (no code then).
    std::optional<Pigment> _pigment;
    bool _colour = false;
    /// A transform function's transform (no code then).
    std::optional<Transform> _transform;
    NoiseGenerator _generator = NoiseGenerator::RangeCorrected;
};

/// The value of `f` on `args[0 .. count)` (Max and Min take any count, Select 3 or 4).
double applyMath(MathFunction f, const double* args, int count);

} // namespace osgPov::scene
