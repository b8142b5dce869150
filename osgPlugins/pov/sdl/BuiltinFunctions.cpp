// SPDX-License-Identifier: MIT
// POV-Ray 3.7's built-in functions as plain functions of values. The behaviour at the edges
// (domain errors, clamping, int conversion, str() formatting, the random generator) follows
// POV-Ray 3.7.0 and was checked against povray 3.7.0.10 (tests/sdl/BuiltinFunctionsTest.cpp).
#include "BuiltinFunctions.h"

#include "scene/Utf8.h"

#include "scene/Math.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <climits>
#include <cmath>
#include <ctime>

namespace osgPov::sdl
{

namespace
{

struct Arity
{
    Keyword keyword;
    int least;
    int most; ///< -1: unbounded
};

constexpr std::array<Arity, 53> functionTable = {{
    {Keyword::Abs, 1, 1},         {Keyword::Acos, 1, 1},        {Keyword::Acosh, 1, 1},
    {Keyword::Asc, 1, 1},         {Keyword::Asin, 1, 1},        {Keyword::Asinh, 1, 1},
    {Keyword::Atan, 1, 1},        {Keyword::Atan2, 2, 2},       {Keyword::Atanh, 1, 1},
    {Keyword::BitwiseAnd, 1, -1}, {Keyword::BitwiseOr, 1, -1},  {Keyword::BitwiseXor, 1, -1},
    {Keyword::Ceil, 1, 1},        {Keyword::Chr, 1, 1},         {Keyword::Concat, 1, -1},
    {Keyword::Cos, 1, 1},         {Keyword::Cosh, 1, 1},        {Keyword::Datetime, 1, 2},
    {Keyword::Degrees, 1, 1},     {Keyword::Div, 2, 2},         {Keyword::Exp, 1, 1},
    {Keyword::FileExists, 1, 1},  {Keyword::Floor, 1, 1},       {Keyword::Int, 1, 1},
    {Keyword::Ln, 1, 1},          {Keyword::Log, 1, 1},         {Keyword::Max, 1, -1},
    {Keyword::Min, 1, -1},        {Keyword::Mod, 2, 2},         {Keyword::Pow, 2, 2},
    {Keyword::Radians, 1, 1},     {Keyword::Rand, 1, 1},        {Keyword::Seed, 1, 1},
    {Keyword::Select, 3, 4},      {Keyword::Sin, 1, 1},         {Keyword::Sinh, 1, 1},
    {Keyword::Sqrt, 1, 1},        {Keyword::Str, 3, 3},         {Keyword::Strcmp, 2, 2},
    {Keyword::Strlen, 1, 1},      {Keyword::Strlwr, 1, 1},      {Keyword::Strupr, 1, 1},
    {Keyword::Substr, 3, 3},      {Keyword::Tan, 1, 1},         {Keyword::Tanh, 1, 1},
    {Keyword::Val, 1, 1},         {Keyword::VAxisRotate, 3, 3}, {Keyword::VCross, 2, 2},
    {Keyword::VDot, 2, 2},        {Keyword::VLength, 1, 1},     {Keyword::VNormalize, 1, 1},
    {Keyword::VRotate, 2, 2},     {Keyword::VStr, 5, 5},
}};

const Arity* findFunction(Keyword keyword)
{
    for (const Arity& a : functionTable)
    {
        if (a.keyword == keyword)
        {
            return &a;
        }
    }
    return nullptr;
}

std::string nameOf(Keyword keyword)
{
    return std::string(keywordSpelling(keyword));
}

/// The shortest text that reads back as `v`, for messages.
std::string shortest(double v)
{
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
    return std::string(buffer.data(), result.ptr);
}

Vector makeVector(const glm::dvec3& v)
{
    Vector out;
    out.c = {v.x, v.y, v.z, 0, 0};
    out.size = 3;
    return out;
}

/// Reads the arguments of one call, failing with the argument's index.
class Arguments
{
public:
    Arguments(Keyword keyword, const std::vector<Value>& args) : _keyword(keyword), _args(args) {}

    std::size_t size() const { return _args.size(); }

    double number(std::size_t i) const
    {
        if (const double* f = std::get_if<double>(&_args[i]))
        {
            return *f;
        }
        fail(i, "a float");
    }

    int integer(std::size_t i) const { return truncateToInt(number(i)); }

    /// A vector argument as POV-Ray's Parse_Vector reads it: a float fills all three components,
    /// a 2-vector gets z = 0.
    glm::dvec3 vector3(std::size_t i) const
    {
        if (const double* f = std::get_if<double>(&_args[i]))
        {
            return glm::dvec3(*f);
        }
        if (const Vector* v = std::get_if<Vector>(&_args[i]))
        {
            return {(*v)[0], (*v)[1], v->size > 2 || v->isColor ? (*v)[2] : 0.0};
        }
        fail(i, "a vector");
    }

    /// Up to five components, unset ones 0 (vstr reads a float as its first component only).
    std::array<double, 5> components(std::size_t i) const
    {
        if (const double* f = std::get_if<double>(&_args[i]))
        {
            return {*f, 0, 0, 0, 0};
        }
        if (const Vector* v = std::get_if<Vector>(&_args[i]))
        {
            std::array<double, 5> out{};
            const int n = v->isColor ? 5 : v->size;
            for (int c = 0; c < n; ++c)
            {
                out[static_cast<std::size_t>(c)] = (*v)[c];
            }
            return out;
        }
        fail(i, "a vector");
    }

    const std::string& string(std::size_t i) const
    {
        if (const std::string* s = std::get_if<std::string>(&_args[i]))
        {
            return *s;
        }
        fail(i, "a string");
    }

    [[noreturn]] void fail(std::size_t i, const char* expected) const
    {
        throw BuiltinError(static_cast<int>(i),
                           nameOf(_keyword) + " argument " + std::to_string(i + 1) + ": " +
                               expected + " expected, found a " + valueKindName(_args[i]));
    }

private:
    Keyword _keyword;
    const std::vector<Value>& _args;
};

using scene::decodeUtf8;

std::string encodeUtf8(std::uint32_t cp)
{
    std::string out;
    if (cp < 0x80)
    {
        out += static_cast<char>(cp);
    }
    else if (cp < 0x800)
    {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
    else
    {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
    return out;
}

std::string encodeUtf8(const std::vector<std::uint32_t>& cps)
{
    std::string out;
    for (std::uint32_t cp : cps)
    {
        out += encodeUtf8(cp);
    }
    return out;
}

/// val(): C's atof() without the locale: leading blanks, then the longest number prefix
/// (decimal or 0x hexadecimal); 0 when there is none.
double readLeadingNumber(const std::string& text)
{
    std::size_t i = text.find_first_not_of(" \t\n\v\f\r");
    if (i == std::string::npos)
    {
        return 0.0;
    }
    bool negative = false;
    if (text[i] == '+' || text[i] == '-')
    {
        negative = text[i] == '-';
        ++i;
    }
    const char* first = text.data() + i;
    const char* last = text.data() + text.size();
    double value = 0.0;
    auto format = std::chars_format::general;
    if (last - first > 2 && first[0] == '0' && (first[1] == 'x' || first[1] == 'X'))
    {
        first += 2;
        format = std::chars_format::hex;
    }
    if (first < last && (*first == '+' || *first == '-'))
    {
        return 0.0; // a second sign: not a number
    }
    const auto result = std::from_chars(first, last, value, format);
    if (result.ec == std::errc::invalid_argument)
    {
        return 0.0;
    }
    return negative ? -value : value;
}

std::string datetime(double days, const std::string& format)
{
    if (format.empty())
    {
        throw BuiltinError(1, "datetime: empty format string");
    }
    if (format.size() > 200)
    {
        throw BuiltinError(1, "datetime: format string longer than 200 characters");
    }
    // POV-Ray counts days from 2000-01-01 00:00 UTC (10957 days after the Unix epoch).
    const double seconds = std::floor((days + (365.0 * 30 + 7)) * 24 * 60 * 60 + 0.5);
    if (!(std::abs(seconds) < 1e15))
    {
        throw BuiltinError(0, "datetime: time out of range");
    }
    const std::time_t stamp = static_cast<std::time_t>(seconds);
    std::tm t{};
    if (!gmtime_r(&stamp, &t))
    {
        throw BuiltinError(0, "datetime: time out of range");
    }
    std::array<char, 201> buffer{};
    const std::size_t n = std::strftime(buffer.data(), 200, format.c_str(), &t);
    if (n == 0)
    {
        throw BuiltinError(1, "datetime: invalid format, or the result is too long");
    }
    return std::string(buffer.data(), n);
}

double floatFunction(Keyword k, const Arguments& a, BuiltinContext& context)
{
    auto warn = [&](const std::string& message) { context.warnings.emplace_back(0, message); };
    switch (k)
    {
    case Keyword::Abs:
        return std::fabs(a.number(0));
    case Keyword::Acos:
    case Keyword::Asin:
    {
        // POV-Ray clamps the argument into [-1, 1] with a warning.
        double x = a.number(0);
        if (x > 1.0 || x < -1.0)
        {
            warn("domain error in " + nameOf(k) + "(" + shortest(x) + "), clamped");
            x = std::clamp(x, -1.0, 1.0);
        }
        return k == Keyword::Acos ? std::acos(x) : std::asin(x);
    }
    case Keyword::Acosh:
        return std::acosh(a.number(0));
    case Keyword::Asinh:
        return std::asinh(a.number(0));
    case Keyword::Atan:
        return std::atan(a.number(0));
    case Keyword::Atan2:
    {
        const double y = a.number(0);
        const double x = a.number(1);
        if (y == 0.0 && x == 0.0)
        {
            throw BuiltinError(-1, "domain error in atan2(0, 0)");
        }
        return std::atan2(y, x);
    }
    case Keyword::Atanh:
        return std::atanh(a.number(0));
    case Keyword::Ceil:
        return std::ceil(a.number(0));
    case Keyword::Cos:
        return std::cos(a.number(0));
    case Keyword::Cosh:
        return std::cosh(a.number(0));
    case Keyword::Degrees:
        return a.number(0) * 180.0 / M_PI;
    case Keyword::Radians:
        return a.number(0) * M_PI / 180.0;
    case Keyword::Div:
    {
        const double d = a.number(1);
        if (d == 0.0)
        {
            context.warnings.emplace_back(1, "div by zero (POV-Ray gives -2147483648)");
        }
        return truncateToInt(a.number(0) / d);
    }
    case Keyword::Exp:
        return std::exp(a.number(0));
    case Keyword::Floor:
        return std::floor(a.number(0));
    case Keyword::Int:
        return a.integer(0);
    case Keyword::Ln:
    case Keyword::Log:
    {
        const double x = a.number(0);
        if (x <= 0.0)
        {
            throw BuiltinError(0, nameOf(k) + " of a number that is not positive (" + shortest(x) +
                                      ")");
        }
        return k == Keyword::Ln ? std::log(x) : std::log10(x);
    }
    case Keyword::Max:
    case Keyword::Min:
    {
        double r = a.number(0);
        for (std::size_t i = 1; i < a.size(); ++i)
        {
            r = k == Keyword::Min ? std::min(r, a.number(i)) : std::max(r, a.number(i));
        }
        return r;
    }
    case Keyword::Mod:
    {
        const double d = a.number(1);
        if (d == 0.0)
        {
            context.warnings.emplace_back(1, "mod by zero gives nan");
        }
        return std::fmod(a.number(0), d);
    }
    case Keyword::Pow:
    {
        const double x = a.number(0);
        const double y = a.number(1);
        if (x == 0.0 && y == 0.0)
        {
            throw BuiltinError(-1, "domain error in pow(0, 0)");
        }
        return std::pow(x, y);
    }
    case Keyword::Select:
    {
        const double x = a.number(0);
        if (x < 0.0)
        {
            return a.number(1);
        }
        if (a.size() == 3 || x == 0.0)
        {
            return a.number(2);
        }
        return a.number(3);
    }
    case Keyword::Sin:
        return std::sin(a.number(0));
    case Keyword::Sinh:
        return std::sinh(a.number(0));
    case Keyword::Sqrt:
    {
        const double x = a.number(0);
        if (x < 0.0)
        {
            throw BuiltinError(0, "sqrt of a negative number (" + shortest(x) + ")");
        }
        return std::sqrt(x);
    }
    case Keyword::Tan:
        return std::tan(a.number(0));
    case Keyword::Tanh:
        return std::tanh(a.number(0));
    case Keyword::BitwiseAnd:
    case Keyword::BitwiseOr:
    case Keyword::BitwiseXor:
    {
        int r = a.integer(0);
        for (std::size_t i = 1; i < a.size(); ++i)
        {
            const int b = a.integer(i);
            r = k == Keyword::BitwiseAnd ? (r & b) : k == Keyword::BitwiseOr ? (r | b) : (r ^ b);
        }
        return r;
    }
    case Keyword::VDot:
        return glm::dot(a.vector3(0), a.vector3(1));
    case Keyword::VLength:
        return glm::length(a.vector3(0));
    case Keyword::Asc:
    {
        const std::vector<std::uint32_t> cps = decodeUtf8(a.string(0));
        return cps.empty() ? 0.0 : static_cast<double>(cps.front());
    }
    case Keyword::Strlen:
        return static_cast<double>(decodeUtf8(a.string(0)).size());
    case Keyword::Strcmp:
    {
        // POV-Ray returns the difference of the first differing characters, as C's strcmp.
        const std::vector<std::uint32_t> s = decodeUtf8(a.string(0));
        const std::vector<std::uint32_t> t = decodeUtf8(a.string(1));
        for (std::size_t i = 0;; ++i)
        {
            const double cs = i < s.size() ? s[i] : 0.0;
            const double ct = i < t.size() ? t[i] : 0.0;
            if (cs != ct || cs == 0.0)
            {
                return cs - ct;
            }
        }
    }
    case Keyword::Val:
        return readLeadingNumber(a.string(0));
    case Keyword::FileExists:
        return context.fileExists && context.fileExists(a.string(0)) ? 1.0 : 0.0;
    case Keyword::Seed:
        // A new stream whose state is the seed as a C int; its handle is its index.
        context.randomStreams.push_back(static_cast<std::uint32_t>(a.integer(0)));
        return static_cast<double>(context.randomStreams.size() - 1);
    case Keyword::Rand:
    {
        const int stream = a.integer(0);
        if (stream < 0 || static_cast<std::size_t>(stream) >= context.randomStreams.size())
        {
            throw BuiltinError(0, "rand(" + shortest(a.number(0)) +
                                      "): not a random stream; make one with seed()");
        }
        // POV-Ray's generator: a 32-bit linear congruential step, scaled to [0, 1].
        std::uint32_t& state = context.randomStreams[static_cast<std::size_t>(stream)];
        state = state * 1812433253u + 12345u;
        return static_cast<double>(state) / 4294967295.0;
    }
    default:
        throw BuiltinError(-1, nameOf(k) + " is not a float function");
    }
}

Vector vectorFunction(Keyword k, const Arguments& a, BuiltinContext& context)
{
    switch (k)
    {
    case Keyword::VCross:
        return makeVector(glm::cross(a.vector3(0), a.vector3(1)));
    case Keyword::VNormalize:
    {
        const glm::dvec3 v = a.vector3(0);
        if (v == glm::dvec3(0.0))
        {
            context.warnings.emplace_back(0, "vnormalize of a zero-length vector gives <0,0,0>");
            return makeVector(v);
        }
        return makeVector(glm::normalize(v));
    }
    case Keyword::VRotate:
        return makeVector(scene::rotation(a.vector3(1)).point(a.vector3(0)));
    case Keyword::VAxisRotate:
    {
        const glm::dvec3 axis = a.vector3(1);
        if (axis == glm::dvec3(0.0))
        {
            throw BuiltinError(1, "vaxis_rotate about a zero-length axis");
        }
        const glm::dmat4 m =
            glm::rotate(glm::dmat4(1.0), glm::radians(a.number(2)), glm::normalize(axis));
        return makeVector(glm::dvec3(m * glm::dvec4(a.vector3(0), 1.0)));
    }
    default:
        throw BuiltinError(-1, nameOf(k) + " is not a vector function");
    }
}

std::string stringFunction(Keyword k, const Arguments& a)
{
    switch (k)
    {
    case Keyword::Concat:
    {
        std::string out;
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            out += a.string(i);
        }
        return out;
    }
    case Keyword::Str:
        return formatStr(a.number(0), a.integer(1), a.integer(2));
    case Keyword::VStr:
    {
        const int n = std::clamp(a.integer(0), 2, 5);
        const std::array<double, 5> c = a.components(1);
        const std::string& separator = a.string(2);
        const int width = a.integer(3);
        const int precision = a.integer(4);
        std::string out;
        for (int i = 0; i < n; ++i)
        {
            out += (i > 0 ? separator : std::string()) +
                   formatStr(c[static_cast<std::size_t>(i)], width, precision);
        }
        return out;
    }
    case Keyword::Chr:
    {
        const int code = a.integer(0);
        if (code < 0 || code > 65535)
        {
            throw BuiltinError(0,
                               "chr(" + std::to_string(code) + "): not a character code 0..65535");
        }
        return encodeUtf8(static_cast<std::uint32_t>(code));
    }
    case Keyword::Substr:
    {
        const std::vector<std::uint32_t> s = decodeUtf8(a.string(0));
        const int start = a.integer(1);
        const int length = a.integer(2);
        if (start < 1 || length < 0 ||
            static_cast<long long>(start) + length - 1 > static_cast<long long>(s.size()))
        {
            throw BuiltinError(-1, "substr: characters " + std::to_string(start) + " to " +
                                       std::to_string(static_cast<long long>(start) + length - 1) +
                                       " are not in a string of " + std::to_string(s.size()));
        }
        const auto first = s.begin() + (start - 1);
        return encodeUtf8(std::vector<std::uint32_t>(first, first + length));
    }
    case Keyword::Strupr:
    case Keyword::Strlwr:
    {
        std::string out = a.string(0);
        for (char& c : out)
        {
            if (k == Keyword::Strupr && c >= 'a' && c <= 'z')
            {
                c = static_cast<char>(c - 'a' + 'A');
            }
            else if (k == Keyword::Strlwr && c >= 'A' && c <= 'Z')
            {
                c = static_cast<char>(c - 'A' + 'a');
            }
        }
        return out;
    }
    case Keyword::Datetime:
        return datetime(a.number(0), a.size() > 1 ? a.string(1) : "%Y-%m-%d %H:%M:%SZ");
    default:
        throw BuiltinError(-1, nameOf(k) + " is not a string function");
    }
}

bool returnsVector(Keyword k)
{
    return k == Keyword::VCross || k == Keyword::VNormalize || k == Keyword::VRotate ||
           k == Keyword::VAxisRotate;
}

bool returnsString(Keyword k)
{
    return k == Keyword::Concat || k == Keyword::Str || k == Keyword::VStr || k == Keyword::Chr ||
           k == Keyword::Substr || k == Keyword::Strupr || k == Keyword::Strlwr ||
           k == Keyword::Datetime;
}

/// Days since 2000-01-01 00:00 UTC, POV-Ray's `now`.
double daysSince2000()
{
    using namespace std::chrono;
    const double unixSeconds = duration<double>(system_clock::now().time_since_epoch()).count();
    return (unixSeconds - 946684800.0) / 86400.0;
}

} // namespace

bool isBuiltinFunction(Keyword keyword)
{
    return findFunction(keyword) != nullptr;
}

std::pair<int, int> builtinArity(Keyword keyword)
{
    const Arity* a = findFunction(keyword);
    return a ? std::pair<int, int>{a->least, a->most} : std::pair<int, int>{0, 0};
}

Value callBuiltin(Keyword keyword, const std::vector<Value>& args, BuiltinContext& context)
{
    const Arguments a(keyword, args);
    if (returnsString(keyword))
    {
        return stringFunction(keyword, a);
    }
    if (returnsVector(keyword))
    {
        return vectorFunction(keyword, a, context);
    }
    return floatFunction(keyword, a, context);
}

bool isBuiltinConstant(Keyword keyword)
{
    switch (keyword)
    {
    case Keyword::Pi:
    case Keyword::True:
    case Keyword::Yes:
    case Keyword::On:
    case Keyword::False:
    case Keyword::No:
    case Keyword::Off:
    case Keyword::Clock:
    case Keyword::ClockOn:
    case Keyword::Now:
    case Keyword::ImageWidth:
    case Keyword::ImageHeight:
        return true;
    default:
        return false;
    }
}

Value builtinConstant(Keyword keyword, const ParseOptions& options)
{
    switch (keyword)
    {
    case Keyword::Pi:
        return M_PI;
    case Keyword::True:
    case Keyword::Yes:
    case Keyword::On:
        return 1.0;
    case Keyword::Clock:
        return options.clock;
    case Keyword::ClockOn:
        return options.clockOn ? 1.0 : 0.0;
    case Keyword::Now:
        return daysSince2000();
    case Keyword::ImageWidth:
        return static_cast<double>(options.imageWidth);
    case Keyword::ImageHeight:
        return static_cast<double>(options.imageHeight);
    default:
        return 0.0; // false, no, off
    }
}

std::string formatStr(double value, int width, int precision)
{
    std::array<char, 400> buffer{};
    const int digits = precision >= 0 ? std::min(precision, 300) : 6;
    auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                std::chars_format::fixed, digits);
    std::string text;
    if (result.ec == std::errc() &&
        std::max<long>(result.ptr - buffer.data(), std::abs(width)) < 255)
    {
        text.assign(buffer.data(), result.ptr);
    }
    else
    {
        // POV-Ray switches to %g when the fixed form would overflow its 255-character buffer.
        result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                               std::chars_format::general, digits);
        text = result.ec == std::errc() ? std::string(buffer.data(), result.ptr) : "<invalid>";
    }
    const std::size_t fieldWidth = static_cast<std::size_t>(std::min(std::abs(width), 254));
    if (text.size() >= fieldWidth)
    {
        return text;
    }
    const std::size_t padding = fieldWidth - text.size();
    if (width < 0 && std::isfinite(value))
    {
        const std::size_t afterSign = (text[0] == '-') ? 1 : 0;
        return text.insert(afterSign, padding, '0');
    }
    return std::string(padding, ' ') + text;
}

int truncateToInt(double value)
{
    if (!(value > -2147483649.0 && value < 2147483648.0))
    {
        return INT_MIN;
    }
    return static_cast<int>(value);
}

} // namespace osgPov::sdl
