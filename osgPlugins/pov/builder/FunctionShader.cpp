// SPDX-License-Identifier: MIT
#include "FunctionShader.h"

#include "scene/InternalFunctions.h"
#include "scene/Texture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace osgPov::builder
{

namespace
{

using Op = scene::FunctionCode::Op;
using scene::MathFunction;

/// What C's math gives and GLSL's leaves undefined (pow of negative bases and of 0, atan of
/// 0, 0, fmod), and what GLSL 1.20 lacks (the hyperbolic functions, log10, trunc).
const char* const helpers = R"(
float povFnBool(bool b)
{
    return b ? 1.0 : 0.0;
}
float povFnInt(float a)
{
    return a < 0.0 ? -floor(-a) : floor(a);
}
float povFnMod(float a, float b)
{
    return a - b * povFnInt(a / b);
}
float povFnPow(float a, float b)
{
    if (b == 0.0)
        return 1.0;
    if (a == 0.0)
        return b > 0.0 ? 0.0 : 3.4e38;
    if (a > 0.0)
        return pow(a, b);
    if (floor(b) != b)
        return 0.0; // C's pow gives NaN
    float r = pow(-a, b);
    return povFnMod(b, 2.0) == 0.0 ? r : -r;
}
float povFnAtan2(float y, float x)
{
    return x == 0.0 && y == 0.0 ? 0.0 : atan(y, x);
}
float povFnSinh(float a)
{
    return 0.5 * (exp(a) - exp(-a));
}
float povFnCosh(float a)
{
    return 0.5 * (exp(a) + exp(-a));
}
float povFnTanh(float a)
{
    float e = exp(-2.0 * abs(a));
    return sign(a) * (1.0 - e) / (1.0 + e);
}
float povFnAsinh(float a)
{
    return sign(a) * log(abs(a) + sqrt(a * a + 1.0));
}
float povFnAcosh(float a)
{
    return log(a + sqrt(a * a - 1.0));
}
float povFnAtanh(float a)
{
    return 0.5 * log((1.0 + a) / (1.0 - a));
}
)";

/// A float constant GLSL reads back as the nearest float (finite: floats end at 3.4e38).
std::string literal(double v)
{
    if (std::isnan(v))
    {
        return "0.0";
    }
    v = std::fmax(std::fmin(v, 3.4e38), -3.4e38);
    char text[40];
    std::snprintf(text, sizeof text, "%.9g", v);
    std::string s = text;
    if (s.find_first_of(".eE") == std::string::npos)
    {
        s += ".0";
    }
    return v < 0.0 ? "(" + s + ")" : s;
}

const char* mathName(MathFunction f)
{
    switch (f)
    {
    case MathFunction::Abs:
        return "abs";
    case MathFunction::Acos:
        return "acos";
    case MathFunction::Acosh:
        return "povFnAcosh";
    case MathFunction::Asin:
        return "asin";
    case MathFunction::Asinh:
        return "povFnAsinh";
    case MathFunction::Atan:
        return "atan";
    case MathFunction::Atan2:
        return "povFnAtan2";
    case MathFunction::Atanh:
        return "povFnAtanh";
    case MathFunction::Ceil:
        return "ceil";
    case MathFunction::Cos:
        return "cos";
    case MathFunction::Cosh:
        return "povFnCosh";
    case MathFunction::Degrees:
        return "degrees";
    case MathFunction::Exp:
        return "exp";
    case MathFunction::Floor:
        return "floor";
    case MathFunction::Int:
        return "povFnInt";
    case MathFunction::Ln:
        return "log";
    case MathFunction::Mod:
        return "povFnMod";
    case MathFunction::Pow:
        return "povFnPow";
    case MathFunction::Radians:
        return "radians";
    case MathFunction::Sin:
        return "sin";
    case MathFunction::Sinh:
        return "povFnSinh";
    case MathFunction::Sqrt:
        return "sqrt";
    case MathFunction::Tan:
        return "tan";
    case MathFunction::Tanh:
        return "povFnTanh";
    default: // Log, Max, Min and Select are written out by mathCall
        return "";
    }
}

std::string mathCall(MathFunction f, const std::vector<std::string>& a)
{
    switch (f)
    {
    case MathFunction::Log:
        return "(log(" + a[0] + ") * 0.434294482)";
    case MathFunction::Max:
    case MathFunction::Min:
    {
        std::string e = a[0];
        for (std::size_t i = 1; i < a.size(); ++i)
        {
            e = std::string(f == MathFunction::Max ? "max(" : "min(") + e + ", " + a[i] + ")";
        }
        return e;
    }
    case MathFunction::Select:
        // select(A, B, C): A < 0 ? B : C; select(A, B, C, D): A < 0 ? B : A = 0 ? C : D.
        if (a.size() == 4)
        {
            return "(" + a[0] + " < 0.0 ? " + a[1] + " : (" + a[0] + " > 0.0 ? " + a[3] + " : " +
                   a[2] + "))";
        }
        return "(" + a[0] + " < 0.0 ? " + a[1] + " : " + a[2] + ")";
    default:
    {
        std::string e = std::string(mathName(f)) + "(";
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            e += (i ? ", " : "") + a[i];
        }
        return e + ")";
    }
    }
}

/// functions.inc's noise functions as GLSL, on the pattern code's noise by generator
/// (povNoiseBy): f_noise3d, f_noise_generator, f_ridge and f_ridged_mf, as
/// scene/InternalFunctions.cpp computes them (the octave loops stop at 64). Their last
/// argument picks the generator: 0 or 1 the original, 2 the corrected, 3 Perlin's.
const char* const noiseHelpers = R"(
float povNoiseBy(vec3 p, float generator);
float povFnGenerator(float g)
{
    float k = mod(povFnInt(g), 4.0);
    return max(k, 1.0);
}
float povFnRidge(float x, float y, float z, float lambda, float octaves, float omega,
                 float offset, float ridge, float g)
{
    vec3 p = vec3(x, y, z);
    float generator = povFnGenerator(g);
    float rscale = 1.0 / max(ridge, 1.0 - ridge);
    float scale = 1.0 / max(offset, 1.0 - offset);
    float whole = povFnInt(octaves);
    float value = abs(povNoiseBy(p, generator) - ridge) * rscale - offset;
    float total = 1.0;
    float l = lambda;
    float o = omega;
    for (int i = 2; i <= 64; ++i)
    {
        if (float(i) > whole)
            break;
        value += o * (abs(povNoiseBy(p * l, generator) - ridge) * rscale - offset);
        total += o;
        l *= lambda;
        o *= omega;
    }
    float resid = octaves - whole;
    if (resid != 0.0)
    {
        value += o * (abs(povNoiseBy(p * l, generator) - ridge) * rscale - offset) * resid;
        total += o * resid;
    }
    return value * scale / total;
}
float povFnRidgedMf(float x, float y, float z, float h, float lacunarity, float octaves,
                    float offset, float gain, float g)
{
    vec3 v = vec3(x, y, z);
    float generator = povFnGenerator(g);
    float s = offset - abs(2.0 * povNoiseBy(v, generator) - 1.0);
    float signal = s * s;
    float result = signal;
    float freq = 1.0;
    for (int i = 1; i < 64; ++i)
    {
        if (float(i) >= octaves)
            break;
        freq *= lacunarity;
        v *= lacunarity;
        float weight = clamp(signal * gain, 0.0, 1.0);
        s = offset - abs(2.0 * povNoiseBy(v, generator) - 1.0);
        signal = s * s * weight;
        result += signal * povFnPow(freq, -h);
    }
    return result;
}
)";

class Translator
{
public:
    FunctionShader run(const scene::FunctionCode& top)
    {
        std::vector<std::string> args{"p.x", "p.y", "p.z"};
        const std::string value = call(top, args, 0);
        if (!_out.unsupported.empty())
        {
            return _out;
        }
        std::string code = "#version 120\n";
        for (std::size_t i = 0; i < _out.patterns.size(); ++i)
        {
            const std::string c = "povC" + std::to_string(i);
            code += "uniform mat4 " + c + "PatternMatrix;\nvoid " + c +
                    "PatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);\nfloat " + c +
                    "PatternFunctionValue(vec3 p);\n";
        }
        code += helpers;
        if (_out.readsNoise)
        {
            code += noiseHelpers;
        }
        code += _definitions;
        code += "float povFunctionPattern(vec3 p)\n{\n    float v = " + value +
                ";\n    return v > 1.0 ? povFnMod(v, 1.0) : v;\n}\n";
        _out.source = code;
        return _out;
    }

private:
    /// The expression of `f` at `args`; a colour function's channel `channel`.
    std::string call(const scene::FunctionCode& f, std::vector<std::string> args, int channel)
    {
        args.resize(static_cast<std::size_t>(f.parameterCount()), "0.0");
        if (const scene::Transform* transform = f.transform())
        {
            // A transform function's component: a row of its matrix against (x, y, z, 1).
            const int row = std::clamp(channel, 0, 2);
            const glm::dmat4& m = transform->matrix;
            return "(" + literal(m[0][row]) + " * " + args[0] + " + " + literal(m[1][row]) + " * " +
                   args[1] + " + " + literal(m[2][row]) + " * " + args[2] + " + " +
                   literal(m[3][row]) + ")";
        }
        if (const scene::Pigment* pigment = f.pigment())
        {
            return pigmentCall(f, *pigment, args, channel);
        }
        std::string e = name(f) + "(";
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            e += (i ? ", " : "") + args[i];
        }
        return e + ")";
    }

    std::string pigmentCall(const scene::FunctionCode& f, const scene::Pigment& pigment,
                            const std::vector<std::string>& args, int channel)
    {
        if (!pigment.pattern)
        {
            // A solid pigment: its colour, or 0 as a pattern.
            if (!f.isColor())
            {
                return "0.0";
            }
            const scene::Color& c = pigment.color;
            const double channels[6] = {c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit, c.grey()};
            return literal(channels[channel]);
        }
        auto [at, added] = _patterns.try_emplace(&f, static_cast<int>(_out.patterns.size()));
        const std::string i = std::to_string(at->second);
        if (added)
        {
            _out.patterns.push_back(pigment.pattern.get());
            const std::string c = "povC" + i;
            const std::string point = "(" + c + "PatternMatrix * vec4(p, 1.0)).xyz";
            if (f.isColor())
            {
                _definitions += "float povFnPigment" + i +
                                "(vec3 p, int channel)\n{\n    vec3 rgb;\n    vec2 ft;\n    " + c +
                                "PatternPigmentAt(" + point +
                                ", rgb, ft);\n    if (channel < 3)\n        return channel == 0 ? "
                                "rgb.r : channel == 1 ? rgb.g : rgb.b;\n    if (channel < 5)\n"
                                "        return channel == 3 ? ft.x : ft.y;\n    return "
                                "dot(rgb, vec3(0.297, 0.589, 0.114));\n}\n";
            }
            else
            {
                _definitions += "float povFnPattern" + i + "(vec3 p)\n{\n    return " + c +
                                "PatternFunctionValue(" + point + ");\n}\n";
            }
        }
        const std::string point = "vec3(" + args[0] + ", " + args[1] + ", " + args[2] + ")";
        return f.isColor() ? "povFnPigment" + i + "(" + point + ", " + std::to_string(channel) + ")"
                           : "povFnPattern" + i + "(" + point + ")";
    }

    /// An internal function's call: the noise functions have GLSL; any other leaves the
    /// function unsupported.
    std::string internalCall(int index, std::vector<std::string> args)
    {
        const std::string name(scene::internalFunctionName(index));
        const auto arguments = [&](std::size_t count)
        {
            args.resize(count, "0.0");
            std::string list;
            for (std::size_t k = 0; k < count; ++k)
            {
                list += (k ? ", " : "") + args[k];
            }
            return list;
        };
        if (name == "f_noise3d")
        {
            _out.readsNoise = true;
            return "povNoiseBy(vec3(" + arguments(3) + "), 2.0)";
        }
        if (name == "f_noise_generator")
        {
            _out.readsNoise = true;
            args.resize(4, "0.0");
            const std::string generator = args[3];
            return "povNoiseBy(vec3(" + arguments(3) + "), povFnGenerator(" + generator + "))";
        }
        if (name == "f_ridge" || name == "f_ridged_mf")
        {
            _out.readsNoise = true;
            return (name == "f_ridge" ? "povFnRidge(" : "povFnRidgedMf(") + arguments(9) + ")";
        }
        _out.unsupported = "internal function " + name;
        return "0.0";
    }

    /// The GLSL function of code `f`, defined (after its callees) the first time it is met.
    std::string name(const scene::FunctionCode& f)
    {
        if (const auto it = _names.find(&f); it != _names.end())
        {
            return it->second;
        }
        const std::string body = expression(f);
        const std::string n = "povFnUser" + std::to_string(_names.size());
        _names.emplace(&f, n);
        std::string params;
        for (int i = 0; i < f.parameterCount(); ++i)
        {
            params += (i ? ", float a" : "float a") + std::to_string(i);
        }
        _definitions += "float " + n + "(" + params + ")\n{\n    return " + body + ";\n}\n";
        return n;
    }

    std::string expression(const scene::FunctionCode& f)
    {
        std::vector<std::string> stack;
        const auto pop = [&stack]
        {
            std::string top = std::move(stack.back());
            stack.pop_back();
            return top;
        };
        const auto popArgs = [&](int count)
        {
            std::vector<std::string> a(stack.end() - count, stack.end());
            stack.resize(stack.size() - static_cast<std::size_t>(count));
            return a;
        };
        for (const scene::FunctionCode::Instruction& i : f.code())
        {
            switch (i.op)
            {
            case Op::Number:
                stack.push_back(literal(i.number));
                break;
            case Op::Parameter:
                stack.push_back("a" + std::to_string(i.index));
                break;
            case Op::Negate:
                stack.back() = "(-" + stack.back() + ")";
                break;
            case Op::Not:
                stack.back() = "povFnBool(" + stack.back() + " == 0.0)";
                break;
            case Op::Math:
                stack.push_back(mathCall(static_cast<MathFunction>(i.index), popArgs(i.count)));
                break;
            case Op::Call:
            {
                const scene::FunctionCode& callee = *f.callees()[i.index];
                stack.push_back(call(callee, popArgs(i.count), static_cast<int>(i.number)));
                break;
            }
            case Op::Internal:
                stack.push_back(internalCall(int(i.index), popArgs(i.count)));
                break;
            default:
            {
                const std::string b = pop();
                const std::string a = pop();
                static const std::map<Op, const char*> arithmetic = {{Op::Add, " + "},
                                                                     {Op::Subtract, " - "},
                                                                     {Op::Multiply, " * "},
                                                                     {Op::Divide, " / "}};
                static const std::map<Op, const char*> comparison = {
                    {Op::Less, " < "},          {Op::LessEqual, " <= "}, {Op::Greater, " > "},
                    {Op::GreaterEqual, " >= "}, {Op::Equal, " == "},     {Op::NotEqual, " != "}};
                if (const auto op = arithmetic.find(i.op); op != arithmetic.end())
                {
                    stack.push_back("(" + a + op->second + b + ")");
                }
                else if (const auto cmp = comparison.find(i.op); cmp != comparison.end())
                {
                    stack.push_back("povFnBool(" + a + cmp->second + b + ")");
                }
                else
                {
                    const char* logic = i.op == Op::And ? " && " : " || ";
                    stack.push_back("povFnBool(" + a + " != 0.0" + logic + b + " != 0.0)");
                }
                break;
            }
            }
        }
        return stack.empty() ? "0.0" : stack.back();
    }

    FunctionShader _out;
    std::string _definitions;
    std::map<const scene::FunctionCode*, std::string> _names;
    std::map<const scene::FunctionCode*, int> _patterns;
};

} // namespace

FunctionShader functionShader(const scene::FunctionCode& function)
{
    return Translator().run(function);
}

FunctionShader pigmentPatternShader(const scene::Pigment& pigment)
{
    FunctionShader out;
    std::string value = literal(pigment.color.grey());
    out.source = "#version 120\n";
    if (pigment.pattern)
    {
        out.patterns.push_back(pigment.pattern.get());
        out.source += "uniform mat4 povC0PatternMatrix;\n"
                      "void povC0PatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);\n";
        value = "dot(rgb, vec3(0.297, 0.589, 0.114))";
    }
    out.source += "float povFunctionPattern(vec3 p)\n{\n";
    if (pigment.pattern)
    {
        out.source +=
            "    vec3 rgb;\n    vec2 ft;\n"
            "    povC0PatternPigmentAt((povC0PatternMatrix * vec4(p, 1.0)).xyz, rgb, ft);\n";
    }
    out.source += "    return " + value + ";\n}\n";
    return out;
}

} // namespace osgPov::builder
