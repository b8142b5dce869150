// SPDX-License-Identifier: MIT
// #fopen, #read, #write, #fclose. Reading is allowed only inside the scene's folder and the
// library paths; writing never touches the disk: written files live in memory for the rest of
// the parse, so a scene that writes a file and reads it back (as some samples do) works.
#include "Parser.h"

#include "Lexer.h"

#include <cstdio>
#include <filesystem>

namespace osgPov::sdl
{

namespace
{

const char* const fileHandleValue = "<file handle>";

bool isInside(const std::filesystem::path& file, const std::filesystem::path& folder)
{
    std::error_code ec;
    const std::filesystem::path f = std::filesystem::weakly_canonical(file, ec);
    const std::filesystem::path d = std::filesystem::weakly_canonical(folder, ec);
    const auto [end, _] = std::mismatch(d.begin(), d.end(), f.begin(), f.end());
    return end == d.end();
}

std::string formatNumber(double v)
{
    char text[64];
    std::snprintf(text, sizeof(text), "%.10g", v);
    return text;
}

} // namespace

bool Parser::readableFile(const std::string& name, std::uint32_t fromFile, std::string& text) const
{
    namespace fs = std::filesystem;
    if (const auto written = _writtenFiles.find(name); written != _writtenFiles.end())
    {
        text = written->second;
        return true;
    }
    std::vector<fs::path> folders{fs::path(_sources.name(fromFile)).parent_path()};
    if (!_options.sceneFolder.empty())
    {
        folders.emplace_back(_options.sceneFolder);
    }
    for (const std::string& dir : _options.libraryPaths)
    {
        folders.emplace_back(dir);
    }
    std::error_code ec;
    for (const fs::path& folder : folders)
    {
        const fs::path candidate = fs::path(name).is_absolute() ? fs::path(name) : folder / name;
        if (fs::is_regular_file(candidate, ec) &&
            isInside(candidate, folder.empty() ? "." : folder))
        {
            std::FILE* f = std::fopen(candidate.string().c_str(), "rb");
            if (!f)
            {
                continue;
            }
            text.clear();
            char buffer[65536];
            std::size_t n = 0;
            while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0)
            {
                text.append(buffer, n);
            }
            std::fclose(f);
            return true;
        }
    }
    return false;
}

/// #fopen HANDLE "NAME" (read | write | append)
void Parser::parseFopenDirective(const Token& hash)
{
    const Token handle = _tokens.next();
    if (!handle.is(TokenKind::Identifier))
    {
        fail(handle.loc, "file handle name expected after #fopen, found " + describeToken(handle));
    }
    const scene::SourceLoc nameLoc = peek().loc;
    const Value nameValue = parseExpression();
    const std::string* name = std::get_if<std::string>(&nameValue);
    if (!name)
    {
        fail(nameLoc, "#fopen expects a file name string");
    }
    const Token mode = _tokens.next();
    OpenFile file;
    file.path = *name;
    if (mode.text == "read")
    {
        std::string text;
        if (!readableFile(*name, hash.loc.fileId, text))
        {
            fail(nameLoc, "cannot open \"" + *name +
                              "\" for reading (only files in the scene's folder and the library "
                              "paths, and files this scene wrote, can be read)");
        }
        const std::uint32_t fileId = _sources.addVirtualFile(*name, std::move(text));
        Lexer lexer(_sources, fileId, _diagnostics);
        file.tokens = std::make_shared<const std::vector<Token>>(lexer.tokenize());
        file.reading = true;
    }
    else if (mode.text == "write")
    {
        _writtenFiles[*name].clear();
    }
    else if (mode.text == "append")
    {
        std::string text;
        if (_writtenFiles.count(*name) == 0 && readableFile(*name, hash.loc.fileId, text))
        {
            _writtenFiles[*name] = text; // appending to a file of the scene's folder, in memory
        }
        _writtenFiles[*name];
    }
    else
    {
        fail(mode.loc, "read, write or append expected after the #fopen file name, found " +
                           describeToken(mode));
    }
    const std::string key(handle.text);
    _openFiles[key] = std::move(file);
    _symbols.declare(key, std::string(fileHandleValue));
}

Parser::OpenFile& Parser::openFile(const Token& handle)
{
    const auto it = _openFiles.find(std::string(handle.text));
    if (it == _openFiles.end())
    {
        fail(handle.loc, "'" + std::string(handle.text) + "' is not an open file");
    }
    return it->second;
}

/// #fclose HANDLE
void Parser::parseFcloseDirective()
{
    const Token handle = _tokens.next();
    const std::string key(handle.text);
    if (_openFiles.erase(key) > 0)
    {
        _symbols.undef(key);
    }
}

Value Parser::readFileValue(OpenFile& file, const scene::SourceLoc& loc)
{
    const std::vector<Token>& tokens = *file.tokens;
    auto at = [&]() -> const Token& { return tokens[file.index]; };
    auto number = [&]()
    {
        double sign = 1.0;
        while (at().is(TokenKind::Minus) || at().is(TokenKind::Plus))
        {
            sign = at().is(TokenKind::Minus) ? -sign : sign;
            ++file.index;
        }
        if (!at().is(TokenKind::Number))
        {
            fail(loc, "#read: number expected in \"" + file.path + "\" at line " +
                          std::to_string(at().loc.line) + ", found " + describeToken(at()));
        }
        return sign * tokens[file.index++].number;
    };
    if (at().is(TokenKind::String))
    {
        return std::string(tokens[file.index++].string);
    }
    if (at().is(TokenKind::Less))
    {
        ++file.index;
        Vector v;
        v.size = 0;
        while (!at().is(TokenKind::Greater))
        {
            if (v.size == 5)
            {
                fail(loc, "#read: a vector has at most 5 components");
            }
            v[v.size++] = number();
            if (at().is(TokenKind::Comma))
            {
                ++file.index;
            }
        }
        ++file.index;
        return v;
    }
    return number();
}

/// #read (HANDLE, NAME {, NAME})   declares each NAME from the next value in the file; at the
/// end of the file the handle becomes undefined (so `#while (defined(F))` loops stop).
void Parser::parseReadDirective(const Token& hash)
{
    expect(TokenKind::LParen, "'(' after #read");
    const Token handle = _tokens.next();
    OpenFile& file = openFile(handle);
    if (!file.reading)
    {
        fail(handle.loc, "'" + std::string(handle.text) + "' was not opened for reading");
    }
    for (accept(TokenKind::Comma); !peek().is(TokenKind::RParen); accept(TokenKind::Comma))
    {
        const Token name = _tokens.next();
        if (!name.is(TokenKind::Identifier))
        {
            fail(name.loc, "identifier expected in #read, found " + describeToken(name));
        }
        while ((*file.tokens)[file.index].is(TokenKind::Comma))
        {
            ++file.index;
        }
        if ((*file.tokens)[file.index].is(TokenKind::End))
        {
            _openFiles.erase(std::string(handle.text));
            _symbols.undef(std::string(handle.text));
            while (!peek().is(TokenKind::RParen) && !peek().is(TokenKind::End))
            {
                _tokens.next();
            }
            break;
        }
        _symbols.declare(std::string(name.text), readFileValue(file, hash.loc));
    }
    expect(TokenKind::RParen, "')' to close #read");
}

/// #write (HANDLE, VALUE {, VALUE})   strings as they are, numbers and vectors as SDL text
void Parser::parseWriteDirective()
{
    expect(TokenKind::LParen, "'(' after #write");
    const Token handle = _tokens.next();
    OpenFile& file = openFile(handle);
    if (file.reading)
    {
        fail(handle.loc, "'" + std::string(handle.text) + "' was opened for reading");
    }
    std::string& out = _writtenFiles[file.path];
    accept(TokenKind::Comma); // POV-Ray reads `#write (F "text")` without it too
    while (!peek().is(TokenKind::RParen))
    {
        const scene::SourceLoc loc = peek().loc;
        const Value v = parseExpression();
        if (const std::string* s = std::get_if<std::string>(&v))
        {
            out += *s;
        }
        else if (const double* f = std::get_if<double>(&v))
        {
            out += formatNumber(*f);
        }
        else if (const Vector* vec = std::get_if<Vector>(&v))
        {
            out += '<';
            for (int i = 0; i < vec->size; ++i)
            {
                out += (i ? "," : "") + formatNumber((*vec)[i]);
            }
            out += '>';
        }
        else
        {
            fail(loc, std::string("#write cannot write a ") + valueKindName(v));
        }
        accept(TokenKind::Comma);
    }
    expect(TokenKind::RParen, "')' to close #write");
}

} // namespace osgPov::sdl
