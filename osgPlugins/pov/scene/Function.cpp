// SPDX-License-Identifier: MIT
#include "Function.h"

#include "InternalFunctions.h"

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

double applyMath(MathFunction f, const double* a, int count)
{
    switch (f)
    {
    case MathFunction::Abs:
        return std::abs(a[0]);
    case MathFunction::Acos:
        return std::acos(a[0]);
    case MathFunction::Acosh:
        return std::acosh(a[0]);
    case MathFunction::Asin:
        return std::asin(a[0]);
    case MathFunction::Asinh:
        return std::asinh(a[0]);
    case MathFunction::Atan:
        return std::atan(a[0]);
    case MathFunction::Atan2:
        return std::atan2(a[0], a[1]);
    case MathFunction::Atanh:
        return std::atanh(a[0]);
    case MathFunction::Ceil:
        return std::ceil(a[0]);
    case MathFunction::Cos:
        return std::cos(a[0]);
    case MathFunction::Cosh:
        return std::cosh(a[0]);
    case MathFunction::Degrees:
        return a[0] * (180.0 / M_PI);
    case MathFunction::Exp:
        return std::exp(a[0]);
    case MathFunction::Floor:
        return std::floor(a[0]);
    case MathFunction::Int:
        return std::trunc(a[0]);
    case MathFunction::Ln:
        return std::log(a[0]);
    case MathFunction::Log:
        return std::log10(a[0]);
    case MathFunction::Max:
        return *std::max_element(a, a + count);
    case MathFunction::Min:
        return *std::min_element(a, a + count);
    case MathFunction::Mod:
        return std::fmod(a[0], a[1]);
    case MathFunction::Pow:
        return std::pow(a[0], a[1]);
    case MathFunction::Radians:
        return a[0] * (M_PI / 180.0);
    case MathFunction::Select:
        if (a[0] < 0.0)
        {
            return a[1];
        }
        return count == 4 && a[0] > 0.0 ? a[3] : a[2];
    case MathFunction::Sin:
        return std::sin(a[0]);
    case MathFunction::Sinh:
        return std::sinh(a[0]);
    case MathFunction::Sqrt:
        return std::sqrt(a[0]);
    case MathFunction::Tan:
        return std::tan(a[0]);
    case MathFunction::Tanh:
        return std::tanh(a[0]);
    }
    return 0.0;
}

FunctionCode::FunctionCode(const Pigment& pigment, bool colour, NoiseGenerator generator)
    : _parameterCount(3), _pigment(pigment), _colour(colour), _generator(generator)
{
}

FunctionCode::FunctionCode(const Transform& transform) : _parameterCount(3), _transform(transform)
{
}

glm::dvec3 FunctionCode::vector(const double* args) const
{
    return _transform->point(glm::dvec3(args[0], args[1], args[2]));
}

Color FunctionCode::color(const double* args) const
{
    const glm::dvec3 p(args[0], args[1], args[2]);
    return _pigment->pattern ? _pigment->pattern->at(p, _generator) : _pigment->color;
}

std::uint32_t FunctionCode::addCallee(std::shared_ptr<const FunctionCode> callee)
{
    _callDepth = std::max(_callDepth, callee->_callDepth + 1);
    _callees.push_back(std::move(callee));
    return static_cast<std::uint32_t>(_callees.size() - 1);
}

bool FunctionCode::finish(int parameterCount, std::string& why)
{
    _parameterCount = parameterCount;
    if (parameterCount > maxStack)
    {
        why = "a function takes at most " + std::to_string(maxStack) + " parameters";
        return false;
    }
    if (_callDepth > maxCallDepth)
    {
        why = "functions call each other more than " + std::to_string(maxCallDepth) + " deep";
        return false;
    }
    int depth = 0;
    for (const Instruction& i : _code)
    {
        switch (i.op)
        {
        case Op::Number:
        case Op::Parameter:
            ++depth;
            break;
        case Op::Negate:
        case Op::Not:
            break;
        case Op::Math:
        case Op::Call:
        case Op::Internal:
            depth -= static_cast<int>(i.count) - 1;
            break;
        default: // the binary operators
            --depth;
            break;
        }
        if (depth < 1 || depth > maxStack)
        {
            why = depth < 1 ? "the function's code takes more values than it has"
                            : "the function is nested too deeply (more than " +
                                  std::to_string(maxStack) + " pending values)";
            return false;
        }
    }
    if (depth != 1)
    {
        why = "the function's code leaves no single value";
        return false;
    }
    return true;
}

double FunctionCode::evaluate(const double* args) const
{
    if (_transform)
    {
        return vector(args).x;
    }
    if (_pigment)
    {
        if (_colour)
        {
            return color(args).rgb.r;
        }
        // A solid pigment's pattern function is 0 everywhere.
        const glm::dvec3 p(args[0], args[1], args[2]);
        return _pigment->pattern ? _pigment->pattern->valueAt(p, _generator) : 0.0;
    }
    double stack[maxStack];
    int top = -1; // index of the top value
    for (const Instruction& i : _code)
    {
        switch (i.op)
        {
        case Op::Number:
            stack[++top] = i.number;
            break;
        case Op::Parameter:
            stack[++top] = args[i.index];
            break;
        case Op::Negate:
            stack[top] = -stack[top];
            break;
        case Op::Not:
            stack[top] = stack[top] == 0.0 ? 1.0 : 0.0;
            break;
        case Op::Math:
        case Op::Call:
        case Op::Internal:
        {
            top -= i.count - 1;
            double* a = stack + top;
            if (i.op == Op::Call && _callees[i.index]->isColor())
            {
                const Color c = _callees[i.index]->color(a);
                const double channels[6] = {c.rgb.r,  c.rgb.g,    c.rgb.b,
                                            c.filter, c.transmit, c.grey()};
                *a = channels[std::clamp(static_cast<int>(i.number), 0, 5)];
                break;
            }
            if (i.op == Op::Call && _callees[i.index]->isVector())
            {
                *a = _callees[i.index]->vector(a)[std::clamp(static_cast<int>(i.number), 0, 2)];
                break;
            }
            *a = i.op == Op::Math   ? applyMath(static_cast<MathFunction>(i.index), a, i.count)
                 : i.op == Op::Call ? _callees[i.index]->evaluate(a)
                                    : internalFunction(static_cast<int>(i.index), a);
            break;
        }
        default:
        {
            const double b = stack[top--];
            double& a = stack[top];
            switch (i.op)
            {
            case Op::Add:
                a += b;
                break;
            case Op::Subtract:
                a -= b;
                break;
            case Op::Multiply:
                a *= b;
                break;
            case Op::Divide:
                a /= b;
                break;
            case Op::Less:
                a = a < b;
                break;
            case Op::LessEqual:
                a = a <= b;
                break;
            case Op::Greater:
                a = a > b;
                break;
            case Op::GreaterEqual:
                a = a >= b;
                break;
            case Op::Equal:
                a = a == b;
                break;
            case Op::NotEqual:
                a = a != b;
                break;
            case Op::And:
                a = a != 0.0 && b != 0.0;
                break;
            default:
                a = a != 0.0 || b != 0.0;
                break;
            }
            break;
        }
        }
    }
    return stack[0];
}

double FunctionCode::at(const glm::dvec3& p) const
{
    double args[maxStack] = {p.x, p.y, p.z};
    return evaluate(args);
}

glm::dvec3 FunctionCode::gradient(const glm::dvec3& p, double h) const
{
    glm::dvec3 g;
    for (int a = 0; a < 3; ++a)
    {
        glm::dvec3 q0 = p;
        glm::dvec3 q1 = p;
        q0[a] -= h;
        q1[a] += h;
        g[a] = (at(q1) - at(q0)) / (2.0 * h);
    }
    return g;
}

} // namespace osgPov::scene
