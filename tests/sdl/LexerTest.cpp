// SPDX-License-Identifier: MIT
// sdl::Lexer on in-memory sources: comments, numbers, strings, words and places.
#include "sdl/Lexer.h"

#include "scene/Diagnostics.h"
#include "scene/SourceManager.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace osgPov;

namespace
{

/// Tokenizes `text` as file "test.pov"; the sink and manager outlive the tokens.
struct Lexed
{
    scene::SourceManager sources;
    scene::CollectingSink sink;
    std::uint32_t fileId = 0;
    std::vector<sdl::Token> tokens;

    explicit Lexed(std::string text)
    {
        fileId = sources.addVirtualFile("test.pov", std::move(text));
        sdl::Lexer lexer(sources, fileId, sink);
        tokens = lexer.tokenize();
    }

    std::string firstErrorText() const
    {
        const scene::Diagnostic* d = sink.firstError();
        return d ? scene::formatDiagnostic(sources, *d) : std::string("(no error)");
    }
};

std::vector<sdl::TokenKind> kinds(const std::vector<sdl::Token>& tokens)
{
    std::vector<sdl::TokenKind> out;
    for (const sdl::Token& t : tokens)
    {
        out.push_back(t.kind);
    }
    return out;
}

void expectPlace(const sdl::Token& t, std::uint32_t line, std::uint32_t column)
{
    EXPECT_EQ(t.loc.line, line) << "token '" << t.text << "'";
    EXPECT_EQ(t.loc.column, column) << "token '" << t.text << "'";
}

using K = sdl::TokenKind;

} // namespace

TEST(Lexer, EmptyTextGivesOnlyEnd)
{
    const Lexed l("");
    ASSERT_EQ(l.tokens.size(), 1u);
    EXPECT_EQ(l.tokens[0].kind, K::End);
    EXPECT_EQ(l.tokens[0].loc.fileId, l.fileId);
    expectPlace(l.tokens[0], 1, 1);
    EXPECT_TRUE(l.sink.diagnostics().empty());
}

TEST(Lexer, SkipsNestedBlockComments)
{
    const Lexed l("a /* outer /* inner */ still comment */ b");
    ASSERT_EQ(kinds(l.tokens), (std::vector<K>{K::Identifier, K::Identifier, K::End}));
    EXPECT_EQ(l.tokens[0].text, "a");
    EXPECT_EQ(l.tokens[1].text, "b");
    EXPECT_FALSE(l.sink.hasErrors());
}

TEST(Lexer, SkipsLineComments)
{
    const Lexed l("a // comment /* not a block\nb // last line without newline");
    ASSERT_EQ(kinds(l.tokens), (std::vector<K>{K::Identifier, K::Identifier, K::End}));
    EXPECT_EQ(l.tokens[1].text, "b");
    expectPlace(l.tokens[1], 2, 1);
    EXPECT_FALSE(l.sink.hasErrors());
}

TEST(Lexer, LineCommentInsideBlockCommentDoesNotHideItsEnd)
{
    const Lexed l("/* a // b */ c");
    ASSERT_EQ(kinds(l.tokens), (std::vector<K>{K::Identifier, K::End}));
    EXPECT_EQ(l.tokens[0].text, "c");
}

TEST(Lexer, ReadsNumbers)
{
    const Lexed l("1 1.5 .5 1e3 2.5E-2 3e+2 7.");
    ASSERT_EQ(l.tokens.size(), 8u);
    const double expected[] = {1.0, 1.5, 0.5, 1000.0, 0.025, 300.0, 7.0};
    for (std::size_t i = 0; i < 7; ++i)
    {
        EXPECT_EQ(l.tokens[i].kind, K::Number) << i;
        EXPECT_DOUBLE_EQ(l.tokens[i].number, expected[i]) << l.tokens[i].text;
    }
    EXPECT_EQ(l.tokens[3].text, "1e3");
    EXPECT_EQ(l.tokens[4].text, "2.5E-2");
    EXPECT_FALSE(l.sink.hasErrors());
}

TEST(Lexer, ExponentNeedsDigits)
{
    // "2e" is the number 2 followed by the identifier e; "2e-x" likewise keeps the minus.
    const Lexed l("2e 3e-x");
    ASSERT_EQ(kinds(l.tokens), (std::vector<K>{K::Number, K::Identifier, K::Number, K::Identifier,
                                               K::Minus, K::Keyword, K::End}));
    EXPECT_DOUBLE_EQ(l.tokens[0].number, 2.0);
    EXPECT_EQ(l.tokens[1].text, "e");
    expectPlace(l.tokens[1], 1, 2);
    EXPECT_DOUBLE_EQ(l.tokens[2].number, 3.0);
    EXPECT_EQ(l.tokens[5].keyword, sdl::Keyword::X);
}

TEST(Lexer, NumberThenDotMember)
{
    // A dot without a digit after it is not part of a number: "V.x" and "<1,2>.x".
    const Lexed l("V.x 1..5");
    ASSERT_EQ(kinds(l.tokens),
              (std::vector<K>{K::Identifier, K::Dot, K::Keyword, K::Number, K::Number, K::End}));
    EXPECT_DOUBLE_EQ(l.tokens[3].number, 1.0);
    EXPECT_DOUBLE_EQ(l.tokens[4].number, 0.5);
}

TEST(Lexer, ReadsStringsWithEscapes)
{
    const Lexed l(R"("plain" "a\"b\\c\nd\te" "")");
    ASSERT_EQ(kinds(l.tokens), (std::vector<K>{K::String, K::String, K::String, K::End}));
    EXPECT_EQ(l.tokens[0].string, "plain");
    EXPECT_EQ(l.tokens[1].string, "a\"b\\c\nd\te");
    EXPECT_EQ(l.tokens[2].string, "");
    EXPECT_EQ(l.tokens[1].text, R"("a\"b\\c\nd\te")");
    EXPECT_TRUE(l.sink.diagnostics().empty());
}

TEST(Lexer, UnknownEscapeIsKeptWithWarning)
{
    // POV-Ray keeps "C:\dir" as written (Windows paths) and warns.
    const Lexed l(R"("C:\dir")");
    ASSERT_EQ(l.tokens[0].kind, K::String);
    EXPECT_EQ(l.tokens[0].string, R"(C:\dir)");
    EXPECT_FALSE(l.sink.hasErrors());
    ASSERT_EQ(l.sink.diagnostics().size(), 1u);
    const scene::Diagnostic& d = l.sink.diagnostics()[0];
    EXPECT_EQ(d.severity, scene::Severity::Warning);
    EXPECT_EQ(d.loc.line, 1u);
    EXPECT_EQ(d.loc.column, 4u); // the backslash
}

TEST(Lexer, KeywordsAndIdentifiers)
{
    const Lexed l("sphere Sphere sphere2 _x x light_source rgb MyColour");
    ASSERT_EQ(l.tokens.size(), 9u);
    EXPECT_TRUE(l.tokens[0].is(sdl::Keyword::Sphere));
    EXPECT_EQ(l.tokens[1].kind, K::Identifier); // keywords are case-sensitive
    EXPECT_EQ(l.tokens[1].keyword, sdl::Keyword::None);
    EXPECT_EQ(l.tokens[2].kind, K::Identifier);
    EXPECT_EQ(l.tokens[3].kind, K::Identifier);
    EXPECT_TRUE(l.tokens[4].is(sdl::Keyword::X));
    EXPECT_TRUE(l.tokens[5].is(sdl::Keyword::LightSource));
    EXPECT_TRUE(l.tokens[6].is(sdl::Keyword::Rgb));
    EXPECT_EQ(l.tokens[7].kind, K::Identifier);
    EXPECT_EQ(l.tokens[7].text, "MyColour");
}

TEST(Lexer, KeywordTableRoundTrips)
{
    EXPECT_EQ(sdl::lookupKeyword("look_at"), sdl::Keyword::LookAt);
    EXPECT_EQ(sdl::keywordSpelling(sdl::Keyword::GlobalSettings), "global_settings");
    EXPECT_EQ(sdl::lookupKeyword("not_a_keyword"), sdl::Keyword::None);
    EXPECT_EQ(sdl::keywordSpelling(sdl::Keyword::None), "");
}

TEST(Lexer, Punctuation)
{
    const Lexed l("#{}()[]<><=>==!=,;+-*/?:!.&|");
    EXPECT_EQ(kinds(l.tokens),
              (std::vector<K>{K::Hash,      K::LBrace,   K::RBrace,   K::LParen,  K::RParen,
                              K::LBracket,  K::RBracket, K::Less,     K::Greater, K::LessEq,
                              K::GreaterEq, K::Equal,    K::NotEqual, K::Comma,   K::Semicolon,
                              K::Plus,      K::Minus,    K::Star,     K::Slash,   K::Question,
                              K::Colon,     K::Bang,     K::Dot,      K::Amp,     K::Pipe,
                              K::End}));
    EXPECT_FALSE(l.sink.hasErrors());
}

TEST(Lexer, EveryTokenHasItsLineAndColumn)
{
    const Lexed l("sphere {\n  <1, 2.5>, .5 // c\n\t/* x\n y */ \"s\" }\r\nid");
    ASSERT_EQ(l.tokens.size(), 13u);
    const std::uint32_t places[][2] = {
        {1, 1},  // sphere
        {1, 8},  // {
        {2, 3},  // <
        {2, 4},  // 1
        {2, 5},  // ,
        {2, 7},  // 2.5
        {2, 10}, // >
        {2, 11}, // ,
        {2, 13}, // .5
        {4, 7},  // "s"
        {4, 11}, // }
        {5, 1},  // id
    };
    for (std::size_t i = 0; i < 12; ++i)
    {
        expectPlace(l.tokens[i], places[i][0], places[i][1]);
        EXPECT_EQ(l.tokens[i].loc.fileId, l.fileId);
    }
    EXPECT_EQ(l.tokens[11].kind, K::Identifier);
    EXPECT_EQ(l.tokens.back().kind, K::End);
}

TEST(Lexer, EndTokenIsAtEndOfText)
{
    const Lexed l("a\nbc ");
    ASSERT_EQ(l.tokens.size(), 3u);
    expectPlace(l.tokens[2], 2, 4);
}

TEST(Lexer, UnterminatedCommentIsReportedAtItsStart)
{
    const Lexed l("a\n  /* open /* nested */ never closed\n");
    EXPECT_TRUE(l.sink.hasErrors());
    EXPECT_EQ(l.sink.errorCount(), 1u);
    EXPECT_EQ(l.firstErrorText().rfind("test.pov:2:3: error:", 0), 0u) << l.firstErrorText();
    ASSERT_EQ(kinds(l.tokens), (std::vector<K>{K::Identifier, K::End}));
}

TEST(Lexer, UnterminatedStringIsReportedAtItsStart)
{
    {
        const Lexed l("x \"no end");
        EXPECT_EQ(l.sink.errorCount(), 1u);
        EXPECT_EQ(l.firstErrorText().rfind("test.pov:1:3: error:", 0), 0u) << l.firstErrorText();
        ASSERT_GE(l.tokens.size(), 2u);
        EXPECT_EQ(l.tokens[1].kind, K::String);
        EXPECT_EQ(l.tokens[1].string, "no end");
    }
    {
        // A string ends at the end of its line; the next line is lexed normally.
        const Lexed l("\"open\nnext");
        EXPECT_EQ(l.sink.errorCount(), 1u);
        EXPECT_EQ(l.firstErrorText().rfind("test.pov:1:1: error:", 0), 0u) << l.firstErrorText();
        ASSERT_EQ(kinds(l.tokens), (std::vector<K>{K::String, K::Identifier, K::End}));
        expectPlace(l.tokens[1], 2, 1);
    }
    {
        // A backslash as the very last character.
        const Lexed l("\"abc\\");
        EXPECT_TRUE(l.sink.hasErrors());
        EXPECT_EQ(l.tokens.back().kind, K::End);
    }
}

TEST(Lexer, BadCharactersAreReportedAndLexingGoesOn)
{
    const Lexed l("a @\n  $ b");
    EXPECT_EQ(l.sink.errorCount(), 2u);
    EXPECT_EQ(l.firstErrorText().rfind("test.pov:1:3: error:", 0), 0u) << l.firstErrorText();
    ASSERT_EQ(l.sink.diagnostics().size(), 2u);
    const std::string second = scene::formatDiagnostic(l.sources, l.sink.diagnostics()[1]);
    EXPECT_EQ(second.rfind("test.pov:2:3: error:", 0), 0u) << second;
    EXPECT_NE(second.find('$'), std::string::npos) << second;
    ASSERT_EQ(kinds(l.tokens),
              (std::vector<K>{K::Identifier, K::Invalid, K::Invalid, K::Identifier, K::End}));
    expectPlace(l.tokens[3], 2, 5);
}

TEST(Lexer, NonPrintableBytesAreReportedByCode)
{
    const Lexed l(std::string("a\x01 \xC3\xA9", 5));
    EXPECT_EQ(l.sink.errorCount(), 3u);
    ASSERT_GE(l.sink.diagnostics().size(), 1u);
    EXPECT_NE(l.sink.diagnostics()[0].message.find("code 1"), std::string::npos)
        << l.sink.diagnostics()[0].message;
    EXPECT_EQ(l.tokens.back().kind, K::End);
}

TEST(Lexer, EmbeddedNulIsABadCharacter)
{
    const Lexed l(std::string("a\0b", 3));
    EXPECT_EQ(l.sink.errorCount(), 1u);
    ASSERT_EQ(kinds(l.tokens), (std::vector<K>{K::Identifier, K::Invalid, K::Identifier, K::End}));
    expectPlace(l.tokens[2], 1, 3);
}
