// SPDX-License-Identifier: MIT
// Calls of declared user functions from SDL expressions: compiled once from the text the
// generic parser kept (ParserGeneric.cpp), evaluated at each call.
#include "Parser.h"

#include "BuiltinFunctions.h"
#include "Lexer.h"

#include <glm/matrix.hpp>

#include <algorithm>

namespace osgPov::sdl
{

std::optional<double> Parser::cachedFloat()
{
    const Token& first = _tokens.peek(); // closes finished frames: the top frame is current
    if (first.is(TokenKind::Hash) || first.is(TokenKind::End) || _tokens.depth() == 0)
    {
        return std::nullopt;
    }
    const auto lookup = [this](std::string_view name) -> std::optional<double>
    {
        const Value* v = _symbols.find(name);
        const double* d = v ? std::get_if<double>(v) : nullptr;
        return d ? std::optional<double>(*d) : std::nullopt;
    };
    const auto isMacro = [this](std::string_view name)
    { return _macros.find(name) != _macros.end(); };
    const auto builtin = [this](Keyword k, const double* args,
                                std::size_t count) -> std::optional<double>
    {
        try
        {
            BuiltinContext context{_options, _randomStreams, {}, {}};
            const Value r = callBuiltin(k, std::vector<Value>(args, args + count), context);
            const double* d = std::get_if<double>(&r);
            if (!d || !context.warnings.empty())
            {
                return std::nullopt; // the parser gives the warning where it belongs
            }
            return *d;
        }
        catch (const std::exception&)
        {
            return std::nullopt;
        }
    };
    const auto result = _floatCache.evaluate(_tokens.topTokensShared(), _tokens.position(),
                                             _tokens.topEnd(), lookup, isMacro, builtin);
    if (!result)
    {
        return std::nullopt;
    }
    _tokens.seek(result->second);
    return result->first;
}

std::shared_ptr<const scene::FunctionCode> Parser::compiledFunction(const ItemRef& item,
                                                                    std::string& why)
{
    const auto it = _functions.find(item.get());
    if (it != _functions.end() && it->second.noiseGenerator == _globals.noiseGenerator)
    {
        return it->second.code;
    }
    // Compiled again where global_settings has changed the noise generator since; what does
    // not compile here keeps its first code.
    auto code = compileFunction(*item, why);
    if (code)
    {
        _functions[item.get()] = {item, code, _globals.noiseGenerator};
    }
    else if (it != _functions.end())
    {
        why.clear();
        return it->second.code;
    }
    return code;
}

std::shared_ptr<const scene::FunctionCode> Parser::compileFunction(const scene::GenericItem& item,
                                                                   std::string& why)
{
    if (!item.entries.empty())
    {
        const scene::GenericEntry& entry = item.entries.front();
        if (entry.keyword == "transform" && entry.values.size() == 16)
        {
            glm::dmat4 m(1.0);
            for (int k = 0; k < 16; ++k)
            {
                m[k / 4][k % 4] = std::get<double>(entry.values[std::size_t(k)]);
            }
            return std::make_shared<const scene::FunctionCode>(
                scene::Transform{m, glm::inverse(m)});
        }
        const auto* pigment =
            entry.values.empty()
                ? nullptr
                : std::get_if<std::shared_ptr<const scene::Pigment>>(&entry.values.front());
        if (entry.keyword == "size" || !pigment)
        {
            why = "image functions (function W, H { ... }) cannot be called";
            return nullptr;
        }
        if ((*pigment)->unrendered)
        {
            const auto& entries = (*pigment)->unrendered->entries;
            why = "its " + entry.keyword + " has no typed form yet" +
                  (entries.empty() ? std::string() : " (" + entries.front().keyword + ")");
            return nullptr;
        }
        return std::make_shared<const scene::FunctionCode>(
            **pigment, entry.keyword == "pigment",
            static_cast<scene::NoiseGenerator>(_globals.noiseGenerator));
    }
    if (std::find(_compiling.begin(), _compiling.end(), &item) != _compiling.end())
    {
        why = "the function calls itself (POV-Ray's functions cannot recurse)";
        return nullptr;
    }
    if (_compiling.size() >= static_cast<std::size_t>(scene::FunctionCode::maxCallDepth))
    {
        why = "functions call each other more than " +
              std::to_string(scene::FunctionCode::maxCallDepth) + " deep";
        return nullptr;
    }
    if (item.text.empty())
    {
        why = "the function is empty";
        return nullptr;
    }
    const std::string name =
        "function at " + _sources.name(item.loc.fileId) + ":" + std::to_string(item.loc.line);
    const std::uint32_t fileId = _sources.addVirtualFile(name, item.text);
    Lexer lexer(_sources, fileId, _diagnostics);
    const std::vector<Token> tokens = lexer.tokenize();
    // A callee is whatever function its name holds now, compiled into this one's code.
    const UserFunction::Resolve resolve =
        [this](const std::string& other,
               const scene::SourceLoc& where) -> std::shared_ptr<const scene::FunctionCode>
    {
        const Value* v = _symbols.find(other);
        const ItemRef* callee = v ? std::get_if<ItemRef>(v) : nullptr;
        if (!callee || !*callee || (*callee)->keyword != "function")
        {
            return nullptr;
        }
        std::string calleeWhy;
        auto code = compiledFunction(*callee, calleeWhy);
        if (!code)
        {
            throw UserFunctionError(where, "'" + other + "': " + calleeWhy);
        }
        return code;
    };
    _compiling.push_back(&item);
    try
    {
        auto code = UserFunction(tokens, item.parameters).compile(resolve, _globals.noiseGenerator);
        _compiling.pop_back();
        return code;
    }
    catch (const UserFunctionError& e)
    {
        _compiling.pop_back();
        why = e.what();
        return nullptr;
    }
}

Value Parser::parseUserFunctionCall(const Token& name, const ItemRef& item)
{
    std::string why;
    const std::shared_ptr<const scene::FunctionCode> f = compiledFunction(item, why);
    if (!f)
    {
        fail(name.loc, "function '" + std::string(name.text) + "' cannot be evaluated: " + why);
    }
    expect(TokenKind::LParen, "'('");
    std::vector<double> args;
    if (!peek().is(TokenKind::RParen))
    {
        do
        {
            args.push_back(parseFloat());
        } while (accept(TokenKind::Comma));
    }
    expect(TokenKind::RParen, "')' to close the function's arguments");
    if (args.size() != static_cast<std::size_t>(f->parameterCount()))
    {
        fail(name.loc, "function '" + std::string(name.text) + "' takes " +
                           std::to_string(f->parameterCount()) + " arguments, not " +
                           std::to_string(args.size()));
    }
    if (f->isVector())
    {
        const glm::dvec3 p = f->vector(args.data());
        Vector v;
        v.c = {p.x, p.y, p.z, 0.0, 0.0};
        v.size = 3;
        return v;
    }
    if (f->isColor())
    {
        // A pigment function gives a colour, whose .red, .gray ... SDL reads as any colour's.
        const scene::Color c = f->color(args.data());
        Vector v;
        v.c = {c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit};
        v.size = 5;
        v.isColor = true;
        return v;
    }
    return f->evaluate(args.data());
}

} // namespace osgPov::sdl
