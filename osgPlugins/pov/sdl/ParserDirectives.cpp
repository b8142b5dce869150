// SPDX-License-Identifier: MIT
#include "Parser.h"

#include "Lexer.h"

#include <cmath>
#include <filesystem>

namespace osgPov::sdl
{

namespace
{

/// Keeps the directive-frame stack balanced however the directive ends.
class DirectiveFrame
{
public:
    DirectiveFrame(std::vector<std::pair<std::size_t, int>>& frames, std::size_t depth, int braces)
        : _frames(frames)
    {
        _frames.emplace_back(depth, braces);
    }
    ~DirectiveFrame() { _frames.pop_back(); }
    DirectiveFrame(const DirectiveFrame&) = delete;
    DirectiveFrame& operator=(const DirectiveFrame&) = delete;

private:
    std::vector<std::pair<std::size_t, int>>& _frames;
};

bool isWord(const Token& t, std::string_view word)
{
    return (t.kind == TokenKind::Keyword || t.kind == TokenKind::Identifier) && t.text == word;
}

} // namespace

bool Parser::directivesAllowed() const
{
    return _directiveFrames.empty() || _tokens.depth() > _directiveFrames.back().first ||
           _braceDepth > _directiveFrames.back().second;
}

/// directive := '#' NAME ...   (one function per directive, below and in ParserControl.cpp)
void Parser::runDirective()
{
    const DirectiveFrame frame(_directiveFrames, _tokens.depth(), _braceDepth);
    const Token& hash = _tokens.next();
    if (_tokens.peek().is(TokenKind::RBrace))
    {
        // A stray '#' before '}' (`look_at <0,2,0>#`): POV-Ray renders such scenes.
        warn(hash.loc, "'#' without a directive name ignored");
        return;
    }
    const Token& word = _tokens.next();
    if (word.kind != TokenKind::Keyword && word.kind != TokenKind::Identifier)
    {
        fail(hash.loc, "directive name expected after '#', found " + describeToken(word));
    }
    checkParseTime(hash.loc);
    switch (word.keyword)
    {
    case Keyword::Version:
        return parseVersionDirective();
    case Keyword::Declare:
    case Keyword::Local:
        return parseDeclareDirective(word.keyword == Keyword::Local);
    case Keyword::Undef:
        return parseUndefDirective();
    case Keyword::Include:
        return parseIncludeDirective(hash);
    case Keyword::If:
        return parseIfDirective(hash);
    case Keyword::Ifdef:
    case Keyword::Ifndef:
        return parseIfdefDirective(hash, word.keyword == Keyword::Ifdef);
    case Keyword::Elseif:
    case Keyword::Else:
        return parseElseDirective(hash, word);
    case Keyword::End:
        return parseEndDirective(hash);
    case Keyword::While:
        return parseWhileDirective(hash);
    case Keyword::For:
        return parseForDirective(hash);
    case Keyword::Switch:
        return parseSwitchDirective(hash);
    case Keyword::Case:
    case Keyword::Range:
        return parseCaseDirective(hash, word);
    case Keyword::Break:
        return parseBreakDirective(hash);
    case Keyword::Macro:
        return parseMacroDirective(hash);
    case Keyword::Debug:
    case Keyword::Warning:
    case Keyword::Error:
        return parseMessageDirective(hash, word);
    case Keyword::Default:
        return parseDefaultDirective();
    case Keyword::Fopen:
        return parseFopenDirective(hash);
    case Keyword::Fclose:
        return parseFcloseDirective();
    case Keyword::Read:
        return parseReadDirective(hash);
    case Keyword::Write:
        return parseWriteDirective();
    default:
        fail(hash.loc, "directive '#" + std::string(word.text) + "' is not supported yet");
    }
}

void Parser::checkParseTime(const scene::SourceLoc& loc)
{
    if (++_directiveCount % 4096 != 0)
    {
        return;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - _startTime).count();
    if (seconds > _options.limits.seconds)
    {
        fail(loc, "parse time limit of " + std::to_string(_options.limits.seconds) +
                      " s reached (raise limit parse_seconds)");
    }
}

/// #version F [;]   sets the language version (POV-Ray keeps it ×100: 3.7 → 370)
void Parser::parseVersionDirective()
{
    const scene::SourceLoc loc = peek().loc;
    const double v = parseFloat();
    if (!(v >= 1.0 && v < 100.0))
    {
        fail(loc, "#version expects a POV-Ray version such as 3.7");
    }
    _version.value = static_cast<int>(std::lround(v * 100.0));
    _version.set = true;
    accept(TokenKind::Semicolon);
}

/// #declare NAME [ '[' I ']' ... ] = ( EXPRESSION | array[...] {...} | ITEM ) [;]
/// #local   ...   (the same, in the innermost include or macro scope)
void Parser::parseDeclareDirective(bool local)
{
    Token name = _tokens.next();
    // #declare deprecated [once] ["MESSAGE"] NAME = ...: a later use warns (not yet: #3).
    if (name.text == "deprecated")
    {
        name = _tokens.next();
        if (name.text == "once")
        {
            name = _tokens.next();
        }
        if (name.is(TokenKind::String))
        {
            name = _tokens.next();
        }
    }
    if (name.kind == TokenKind::Keyword)
    {
        fail(name.loc, "cannot declare '" + std::string(name.text) + "': it is a reserved word");
    }
    if (!name.is(TokenKind::Identifier))
    {
        fail(name.loc, "identifier expected after #declare, found " + describeToken(name));
    }
    const std::string key(name.text);

    // An element of an existing array: #declare A[i][j] = value;
    if (_tokens.peek().is(TokenKind::LBracket))
    {
        const Value* existing = _symbols.find(key);
        const ArrayRef* array = existing ? std::get_if<ArrayRef>(existing) : nullptr;
        if (!array || !*array)
        {
            fail(name.loc, "'" + key + "' is not an array");
        }
        // Held by value: the index and the value may call macros that change the scopes.
        const ArrayRef target = *array;
        const std::size_t index = parseArrayIndex(*target);
        expect(TokenKind::Equal, "'='");
        target->elements[index] = parseDeclarableValue();
        accept(TokenKind::Semicolon);
        return;
    }

    expect(TokenKind::Equal, "'='");
    // The scope is the one #local was written in: a macro that gives the value may still be
    // open when the value ends (`#local R = F(1)` where F ends in `#if (1) Q #end`).
    const std::size_t scope = _symbols.depth();
    Value value;
    if (isWord(peek(), "array"))
    {
        value = parseArrayLiteral();
    }
    else
    {
        value = parseDeclarableValue();
        // Assigning an array copies it, as in POV-Ray.
        if (ArrayRef* array = std::get_if<ArrayRef>(&value); array && *array)
        {
            value = std::make_shared<ArrayValue>(**array);
        }
    }
    // Assigned before the optional ';' is looked for: looking may run the `#end` of the macro
    // this is written in, and a macro's `#declare Param = ...` changes the caller's variable
    // (the argument passed by reference) only while the macro is open.
    if (local)
    {
        _symbols.localIn(scope, key, std::move(value));
    }
    else
    {
        _symbols.declare(key, std::move(value));
    }
    accept(TokenKind::Semicolon);
}

Value Parser::parseDeclarableValue()
{
    // Before the value's first token nothing is looked past, so directives may run here:
    // `#declare Shape = #ifdef (Simple) box {...} #else union {...} #end`.
    while (_tokens.peek().is(TokenKind::Hash))
    {
        runDirective();
    }
    while (_tokens.peek().is(TokenKind::Identifier) && isMacroCall())
    {
        invokeMacro(); // its body decides what kind of value this is
    }
    const Token& t = peek();
    if (t.is(TokenKind::Identifier) || startsExpression(t))
    {
        return parseExpression();
    }
    if (startsColor(t)) // `color red 1`, `colour Gray50 filter 0.5`
    {
        const scene::Color c = parseColor();
        Vector v;
        v.c = {c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit};
        v.size = 5;
        v.isColor = true;
        return v;
    }
    return parseItemForDeclare();
}

/// #undef NAME
void Parser::parseUndefDirective()
{
    const Token name = _tokens.next();
    if (!name.is(TokenKind::Identifier))
    {
        fail(name.loc, "identifier expected after #undef, found " + describeToken(name));
    }
    const std::string key(name.text);
    if (!_symbols.undef(key) && _macros.erase(key) == 0)
    {
        warn(name.loc, "#undef of '" + key + "', which is not declared");
    }
}

std::string Parser::findIncludeFile(const std::string& name, std::uint32_t fromFile) const
{
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::path(name).is_absolute())
    {
        return fs::is_regular_file(name, ec) ? name : std::string();
    }
    std::vector<fs::path> folders;
    folders.push_back(fs::path(_sources.name(fromFile)).parent_path());
    if (!_options.sceneFolder.empty())
    {
        folders.emplace_back(_options.sceneFolder);
    }
    for (const std::string& dir : _options.libraryPaths)
    {
        folders.emplace_back(dir);
    }
    if (!_options.systemIncludeFolder.empty())
    {
        folders.emplace_back(_options.systemIncludeFolder);
    }
    for (const fs::path& folder : folders)
    {
        const fs::path candidate = folder / name;
        if (fs::is_regular_file(candidate, ec))
        {
            return candidate.lexically_normal().string();
        }
    }
    return {};
}

/// #include "FILE"   (searched in the including file's folder, the scene's folder, the
/// library paths, then POV-Ray's include folder)
void Parser::parseIncludeDirective(const Token& hash)
{
    const scene::SourceLoc loc = peek().loc;
    const Value nameValue = parseExpression();
    const std::string* name = std::get_if<std::string>(&nameValue);
    if (!name)
    {
        fail(loc, "#include expects a file name string");
    }
    if (_includeDepth >= _options.limits.includeDepth)
    {
        fail(hash.loc, "#include nested more than " + std::to_string(_options.limits.includeDepth) +
                           " deep (raise limit include_depth)");
    }
    const std::string path = findIncludeFile(*name, hash.loc.fileId);
    if (path.empty())
    {
        fail(loc, "cannot find include file \"" + *name + "\"");
    }
    std::shared_ptr<const std::vector<Token>>& tokens = _fileTokens[path];
    if (!tokens)
    {
        const std::optional<std::uint32_t> fileId = _sources.loadFile(path);
        if (!fileId)
        {
            fail(loc, "cannot read include file \"" + path + "\"");
        }
        Lexer lexer(_sources, *fileId, _diagnostics);
        tokens = std::make_shared<const std::vector<Token>>(lexer.tokenize());
    }
    ++_includeDepth;
    _symbols.pushFrame();
    _tokens.pushFile(tokens, TokenStream::FrameKind::Include, hash.loc);
}

void Parser::onFramePopped(TokenStream::FrameKind kind)
{
    if (!_controls.empty() && _controls.back().frameDepth > _tokens.depth())
    {
        const scene::SourceLoc loc = _controls.back().loc;
        _controls.clear(); // one report; the parse stops here
        fail(loc, "this directive has no matching #end in its file or macro");
    }
    if (kind == TokenStream::FrameKind::Include)
    {
        --_includeDepth;
        _symbols.popFrame();
    }
    else if (kind == TokenStream::FrameKind::Macro)
    {
        --_macroDepth;
        // Copy-out of the by-reference arguments: `Grow(NewRoot, ...)` that reassigns its
        // parameter leaves the caller's NewRoot changed (language/tracevines.pov relies on it).
        std::vector<std::pair<std::string, Value>> results;
        if (!_macroReferences.empty())
        {
            for (const auto& [parameter, identifier] : _macroReferences.back())
            {
                if (const Value* v = _symbols.findInnermost(parameter))
                {
                    results.emplace_back(identifier, *v);
                }
            }
            _macroReferences.pop_back();
        }
        _symbols.popFrame();
        for (auto& [identifier, value] : results)
        {
            _symbols.assignVisible(identifier, std::move(value));
        }
    }
}

/// #debug STRING | #warning STRING | #error STRING
void Parser::parseMessageDirective(const Token& hash, const Token& word)
{
    const scene::SourceLoc loc = peek().loc;
    const Value v = parseExpression();
    const std::string* text = std::get_if<std::string>(&v);
    if (!text)
    {
        fail(loc, "#" + std::string(word.text) + " expects a string");
    }
    if (word.text == "error")
    {
        fail(hash.loc, "#error: " + *text);
    }
    std::string message = *text;
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r'))
    {
        message.pop_back();
    }
    const scene::Severity severity =
        word.text == "warning" ? scene::Severity::Warning : scene::Severity::Note;
    _diagnostics.report(scene::Diagnostic{
        severity, hash.loc, (word.text == "debug" ? "#debug: " : "") + message, _tokens.trail()});
}

/// #default { texture {...} | pigment {...} | finish {...} }
void Parser::parseDefaultDirective()
{
    const Token open = expect(TokenKind::LBrace, "'{' after #default");
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            return;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close '#default {'");
        }
        if (t.is(Keyword::Texture))
        {
            _defaultTexture = parseTexture();
        }
        else if (t.is(Keyword::Pigment))
        {
            _defaultTexture.pigment = parsePigment(_defaultTexture.pigment);
        }
        else if (t.is(Keyword::Finish))
        {
            _defaultTexture.finish = parseFinish(_defaultTexture.finish);
        }
        else if (t.is(Keyword::Normal))
        {
            _defaultTexture.normal = parseNormal(_defaultTexture.normal);
        }
        else
        {
            parseItemForDeclare();
            warn(t.loc, "#default of " + describeToken(t) + " is not applied yet");
        }
    }
}

} // namespace osgPov::sdl
