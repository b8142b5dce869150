// SPDX-License-Identifier: MIT
// Calls of declared user functions from SDL expressions: compiled once from the text the
// generic parser kept (ParserGeneric.cpp), evaluated at each call.
#include "Parser.h"

#include "BuiltinFunctions.h"
#include "Lexer.h"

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

std::shared_ptr<const UserFunction> Parser::compiledFunction(const scene::GenericItem& item,
                                                             std::string& why)
{
    if (const auto it = _functions.find(&item); it != _functions.end())
    {
        return it->second;
    }
    if (!item.entries.empty())
    {
        why = "image functions (function W, H { ... }) cannot be called";
        return nullptr;
    }
    const std::string name =
        "function at " + _sources.name(item.loc.fileId) + ":" + std::to_string(item.loc.line);
    const std::uint32_t fileId = _sources.addVirtualFile(name, item.text);
    Lexer lexer(_sources, fileId, _diagnostics);
    const std::vector<Token> tokens = lexer.tokenize();
    try
    {
        auto f = std::make_shared<const UserFunction>(tokens, item.parameters);
        _functions[&item] = f;
        return f;
    }
    catch (const UserFunctionError& e)
    {
        why = e.what();
        return nullptr;
    }
}

Value Parser::parseUserFunctionCall(const Token& name, const scene::GenericItem& item)
{
    std::string why;
    const std::shared_ptr<const UserFunction> f = compiledFunction(item, why);
    if (!f)
    {
        fail(name.loc, "function '" + std::string(name.text) + "' cannot be evaluated yet: " + why);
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
    if (args.size() != f->parameterCount())
    {
        fail(name.loc, "function '" + std::string(name.text) + "' takes " +
                           std::to_string(f->parameterCount()) + " arguments, not " +
                           std::to_string(args.size()));
    }
    UserFunction::Environment env;
    env.builtin = [this](Keyword k, const std::vector<double>& values)
    {
        BuiltinContext context{_options, _randomStreams, {}, {}};
        const Value r = callBuiltin(k, std::vector<Value>(values.begin(), values.end()), context);
        const double* d = std::get_if<double>(&r);
        if (!d)
        {
            throw std::runtime_error("does not return a float");
        }
        return *d;
    };
    env.function = [this](const std::string& other) -> std::shared_ptr<const UserFunction>
    {
        const Value* v = _symbols.find(other);
        const ItemRef* item = v ? std::get_if<ItemRef>(v) : nullptr;
        if (!item || !*item || (*item)->keyword != "function")
        {
            return nullptr;
        }
        std::string unused;
        return compiledFunction(**item, unused);
    };
    try
    {
        return f->evaluate(args, env);
    }
    catch (const UserFunctionError& e)
    {
        fail(name.loc, "in function '" + std::string(name.text) + "': " + e.what());
    }
    catch (const BuiltinError& e)
    {
        fail(name.loc, "in function '" + std::string(name.text) + "': " + e.what());
    }
}

} // namespace osgPov::sdl
