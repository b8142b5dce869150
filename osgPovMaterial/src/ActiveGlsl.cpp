// SPDX-License-Identifier: MIT
// A small GLSL preprocessor evaluator, enough to measure how much of each shader a variant
// compiles (ProgramStats). Unknown constructs count as true so that nothing is under-counted.
#include <osgPovMaterial/ProgramStats>

#include <cctype>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace osgPovMaterial
{

namespace
{

/// Evaluates one #if expression over the defines: recursive descent with C's precedence.
class ConditionParser
{
public:
    ConditionParser(const std::string& text, const std::map<std::string, std::string>& defines)
        : _text(text), _defines(defines)
    {
    }

    long evaluate() { return orExpression(); }

private:
    void skipSpace()
    {
        while (_at < _text.size() && std::isspace(static_cast<unsigned char>(_text[_at])))
        {
            ++_at;
        }
    }

    bool accept(const char* op)
    {
        skipSpace();
        const std::string o(op);
        if (_text.compare(_at, o.size(), o) == 0)
        {
            _at += o.size();
            return true;
        }
        return false;
    }

    std::string identifier()
    {
        skipSpace();
        const std::size_t start = _at;
        while (_at < _text.size() &&
               (std::isalnum(static_cast<unsigned char>(_text[_at])) || _text[_at] == '_'))
        {
            ++_at;
        }
        return _text.substr(start, _at - start);
    }

    long orExpression()
    {
        long v = andExpression();
        while (accept("||"))
        {
            v = andExpression() || v;
        }
        return v;
    }

    long andExpression()
    {
        long v = comparison();
        while (accept("&&"))
        {
            v = comparison() && v;
        }
        return v;
    }

    long comparison()
    {
        const long a = unary();
        if (accept("=="))
            return a == unary();
        if (accept("!="))
            return a != unary();
        if (accept(">="))
            return a >= unary();
        if (accept("<="))
            return a <= unary();
        if (accept(">"))
            return a > unary();
        if (accept("<"))
            return a < unary();
        return a;
    }

    long unary()
    {
        if (accept("!"))
        {
            return !unary();
        }
        if (accept("("))
        {
            const long v = orExpression();
            accept(")");
            return v;
        }
        skipSpace();
        if (_at < _text.size() && std::isdigit(static_cast<unsigned char>(_text[_at])))
        {
            return std::strtol(identifier().c_str(), nullptr, 10);
        }
        const std::string name = identifier();
        if (name == "defined")
        {
            const bool paren = accept("(");
            const std::string tested = identifier();
            if (paren)
            {
                accept(")");
            }
            return _defines.count(tested) ? 1 : 0;
        }
        if (name.empty())
        {
            ++_at; // something else: skip it rather than loop
            return 1;
        }
        const auto it = _defines.find(name);
        return it == _defines.end() ? 0 : std::strtol(it->second.c_str(), nullptr, 10);
    }

    const std::string& _text;
    const std::map<std::string, std::string>& _defines;
    std::size_t _at = 0;
};

/// One open #if: whether the enclosing code is live, whether a branch was taken, and whether
/// the current branch is.
struct Branch
{
    bool outerLive;
    bool taken;
    bool live;
};

std::string trimmed(const std::string& line)
{
    const std::size_t a = line.find_first_not_of(" \t");
    if (a == std::string::npos)
    {
        return {};
    }
    const std::size_t b = line.find_last_not_of(" \t\r");
    return line.substr(a, b - a + 1);
}

} // namespace

std::size_t activeGlslBytes(const std::string& source, std::map<std::string, std::string> defines)
{
    std::vector<Branch> stack;
    const auto live = [&] { return stack.empty() || stack.back().live; };
    std::istringstream lines(source);
    std::size_t bytes = 0;
    bool inComment = false;
    for (std::string raw; std::getline(lines, raw);)
    {
        const std::string line = trimmed(raw);
        if (!line.empty() && line[0] == '#')
        {
            std::istringstream words(line.substr(1));
            std::string directive, rest;
            words >> directive;
            std::getline(words, rest);
            const auto test = [&](const std::string& e)
            { return ConditionParser(e, defines).evaluate() != 0; };
            if (directive == "if" || directive == "ifdef" || directive == "ifndef")
            {
                const std::string name = trimmed(rest);
                const bool value = directive == "if"      ? test(rest)
                                   : directive == "ifdef" ? defines.count(name) != 0
                                                          : defines.count(name) == 0;
                const bool outer = live();
                stack.push_back({outer, outer && value, outer && value});
            }
            else if (directive == "elif" && !stack.empty())
            {
                Branch& b = stack.back();
                b.live = b.outerLive && !b.taken && test(rest);
                b.taken = b.taken || b.live;
            }
            else if (directive == "else" && !stack.empty())
            {
                Branch& b = stack.back();
                b.live = b.outerLive && !b.taken;
                b.taken = true;
            }
            else if (directive == "endif" && !stack.empty())
            {
                stack.pop_back();
            }
            else if (directive == "define" && live())
            {
                std::istringstream def(rest);
                std::string name, value;
                def >> name;
                std::getline(def, value);
                defines[name] = trimmed(value);
            }
            else if (directive == "undef" && live())
            {
                defines.erase(trimmed(rest));
            }
            continue;
        }
        if (!live())
        {
            continue;
        }
        // Comments count for nothing: a line counts when code is left once they are removed.
        std::string code;
        for (std::size_t i = 0; i < line.size(); ++i)
        {
            if (inComment)
            {
                if (line.compare(i, 2, "*/") == 0)
                {
                    inComment = false;
                    ++i;
                }
                continue;
            }
            if (line.compare(i, 2, "//") == 0)
            {
                break;
            }
            if (line.compare(i, 2, "/*") == 0)
            {
                inComment = true;
                ++i;
                continue;
            }
            code += line[i];
        }
        code = trimmed(code);
        if (!code.empty())
        {
            bytes += code.size() + 1;
        }
    }
    return bytes;
}

} // namespace osgPovMaterial
