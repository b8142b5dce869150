// SPDX-License-Identifier: MIT
#pragma once

#include "ParseOptions.h"
#include "SymbolTable.h"
#include "TokenStream.h"
#include "Value.h"
#include "scene/Diagnostics.h"
#include "scene/SceneSink.h"

namespace osgPov::sdl
{

/// The SDL interpreter: runs directives as it reads and hands finished items to a SceneSink.
/// One function per grammar production, named after it, its syntax in the comment above.
/// Errors throw scene::FatalError, caught by sdl::parse*() (Parse.h).
class Parser
{
public:
    Parser(scene::SourceManager& sources, scene::DiagnosticSink& diagnostics,
           scene::SceneSink& sink, const ParseOptions& options);

    /// Parses the whole file; throws scene::FatalError on the first error.
    void parseFile(std::uint32_t fileId);

private:
    // Token access: every fetch first runs pending '#' directives, as POV-Ray does.
    const Token& peek();
    Token next();
    bool accept(TokenKind kind);
    bool accept(Keyword keyword);
    Token expect(TokenKind kind, const char* what);
    [[noreturn]] void fail(const scene::SourceLoc& loc, const std::string& message);
    [[noreturn]] void unexpected(const Token& token, const std::string& context);
    void warn(const scene::SourceLoc& loc, const std::string& message);

    // Statements (ParserStatements.cpp)
    void parseStatement();
    void parseCamera();
    void parseLightSource();
    void parseGlobalSettings();
    void parseBackground();

    // Directives (ParserDirectives.cpp) and control flow (ParserControl.cpp)
    void runDirective();
    void parseVersionDirective();
    void parseDeclareDirective(bool local);

    // Identifiers: plain values, array elements, macro calls (ParserMacros.cpp)
    /// The value of identifier `name` (already consumed) in an expression; a macro call
    /// substitutes the macro's body and parses the expression it makes.
    Value parseIdentifierValue(const Token& name);

    // Generic statements (ParserGeneric.cpp): everything without a typed scene model yet
    /// After '#declare NAME =' when no expression starts: pigment, finish, texture, an object,
    /// or any other declarable item.
    Value parseItemForDeclare();

    // Objects (ParserObjects.cpp)
    bool startsObject(const Token& token) const;
    void parseObjectStatement();
    scene::Object parseSphere();
    scene::Object parseBox();
    scene::Object parsePlane();
    void parseObjectModifiers(scene::Object& object);
    bool parseTransform(scene::Transform& transform);

    // Textures (ParserTextures.cpp)
    /// A pigment or finish block edits `base`: the object's current one, or the default.
    scene::Pigment parsePigment(const scene::Pigment& base);
    scene::Finish parseFinish(const scene::Finish& base);
    scene::Texture parseTexture();
    scene::Color parseColor();
    bool startsColor(const Token& token);
    bool parseColorKeyword(Vector& color);

    // Expressions (ParserExpressions.cpp)
    Value parseExpression();
    Value parseTernary(bool allowGreater);
    Value parseOr(bool allowGreater);
    Value parseAnd(bool allowGreater);
    Value parseRelational(bool allowGreater);
    Value parseAdditive();
    Value parseMultiplicative();
    Value parseUnary();
    Value parsePostfix();
    Value parsePrimary();
    /// After the '<' at `open`.
    Value parseVectorLiteral(const scene::SourceLoc& open);
    Value parseFunctionCall(const Token& name);
    double parseFloat();
    glm::dvec3 parseVector3();
    bool parseOptionalBool();
    bool startsExpression(const Token& token);
    double toFloat(const Value& value, const scene::SourceLoc& loc, const char* what);
    Vector toVector(const Value& value, int size, const scene::SourceLoc& loc, const char* what);
    scene::Color toColor(const Value& value, const scene::SourceLoc& loc);

    scene::SourceManager& _sources;
    scene::DiagnosticSink& _diagnostics;
    scene::SceneSink& _sink;
    ParseOptions _options;
    TokenStream _tokens;
    SymbolTable _symbols;
    scene::LanguageVersion _version;
    scene::GlobalSettings _globals;
    scene::Texture _defaultTexture;
    int _directiveDepth = 0;
    int _expressionDepth = 0;
};

} // namespace osgPov::sdl
