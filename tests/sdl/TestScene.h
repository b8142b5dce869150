// SPDX-License-Identifier: MIT
#pragma once

// A scene parsed from text, with what the parse reported: what every SDL test starts from.

#include "sdl/Parse.h"

#include "scene/Diagnostics.h"
#include "scene/Scene.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace osgPov::sdltest
{

/// Selects the constructor that parses a file rather than text.
struct FromFile
{
};
inline constexpr FromFile fromFile{};

struct TestScene
{
    std::string name;
    scene::SourceManager sources;
    scene::CollectingSink sink;
    std::optional<scene::Scene> scene;

    /// Parses `text` as the file `name` (the name diagnostics start with).
    explicit TestScene(const std::string& text, const sdl::ParseOptions& options = {},
                       const std::string& name = "test.pov")
        : name(name)
    {
        scene = sdl::parseSceneText(name, text, options, sources, sink);
    }
    /// Parses the file at `path`, as a reader would.
    TestScene(FromFile, const std::string& path, const sdl::ParseOptions& options = {}) : name(path)
    {
        scene = sdl::parseSceneFile(path, options, sources, sink);
    }
    TestScene(const TestScene&) = delete;
    TestScene& operator=(const TestScene&) = delete;

    /// The first error as formatted for the user; "(no error)" when there is none.
    std::string firstError() const
    {
        const scene::Diagnostic* d = sink.firstError();
        return d ? scene::formatDiagnostic(sources, *d) : std::string("(no error)");
    }

    /// Every diagnostic, one per line.
    std::string diagnostics() const
    {
        std::string out;
        for (const scene::Diagnostic& d : sink.diagnostics())
        {
            out += scene::formatDiagnostic(sources, d) + "\n";
        }
        return out;
    }

    /// The #debug lines, in order.
    std::vector<std::string> debug() const
    {
        std::vector<std::string> out;
        for (const scene::Diagnostic& d : sink.diagnostics())
        {
            if (d.severity == scene::Severity::Note && d.message.rfind("#debug: ", 0) == 0)
            {
                out.push_back(d.message.substr(8));
            }
        }
        return out;
    }

    const scene::Object& object(std::size_t i) const { return scene->objects.at(i); }

    /// Expects the parse to have failed with its first error at `place` ("line:column") and
    /// `inMessage` in its text.
    void expectFirstError(const std::string& place, const std::string& inMessage) const
    {
        EXPECT_FALSE(scene.has_value());
        const std::string e = firstError();
        EXPECT_EQ(e.rfind(name + ":" + place + ": error:", 0), 0u) << e;
        EXPECT_NE(e.find(inMessage), std::string::npos) << e;
    }
};

} // namespace osgPov::sdltest
