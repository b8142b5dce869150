// SPDX-License-Identifier: MIT
#include "Parse.h"

#include "Parser.h"

#include <new>

namespace osgPov::sdl
{

namespace
{
/// Counts errors passing through, so a parse that recovered from one still reports failure.
class ErrorCountingSink : public scene::DiagnosticSink
{
public:
    explicit ErrorCountingSink(scene::DiagnosticSink& target) : _target(target) {}
    void report(const scene::Diagnostic& d) override
    {
        if (d.severity == scene::Severity::Error || d.severity == scene::Severity::Fatal)
        {
            ++errors;
        }
        _target.report(d);
    }
    int errors = 0;

private:
    scene::DiagnosticSink& _target;
};

std::optional<scene::Scene> collect(std::uint32_t fileId, const ParseOptions& options,
                                    scene::SourceManager& sources,
                                    scene::DiagnosticSink& diagnostics)
{
    scene::SceneCollector collector;
    if (!parse(fileId, options, sources, diagnostics, collector))
    {
        return std::nullopt;
    }
    return collector.takeScene();
}
} // namespace

bool parse(std::uint32_t fileId, const ParseOptions& options, scene::SourceManager& sources,
           scene::DiagnosticSink& diagnostics, scene::SceneSink& sink)
{
    ErrorCountingSink counting(diagnostics);
    try
    {
        Parser parser(sources, counting, sink, options);
        parser.parseFile(fileId);
    }
    catch (const scene::FatalError& e)
    {
        counting.report(e.diagnostic());
    }
    catch (const std::bad_alloc&)
    {
        counting.report(scene::Diagnostic{scene::Severity::Fatal,
                                          scene::SourceLoc{fileId, 1, 1},
                                          "out of memory while parsing",
                                          {}});
    }
    return counting.errors == 0;
}

std::optional<scene::Scene> parseSceneFile(const std::string& path, const ParseOptions& options,
                                           scene::SourceManager& sources,
                                           scene::DiagnosticSink& diagnostics)
{
    const std::optional<std::uint32_t> fileId = sources.loadFile(path);
    if (!fileId)
    {
        diagnostics.report(scene::Diagnostic{
            scene::Severity::Error, {}, "cannot read scene file '" + path + "'", {}});
        return std::nullopt;
    }
    return collect(*fileId, options, sources, diagnostics);
}

std::optional<scene::Scene> parseSceneText(const std::string& name, std::string text,
                                           const ParseOptions& options,
                                           scene::SourceManager& sources,
                                           scene::DiagnosticSink& diagnostics)
{
    const std::uint32_t fileId = sources.addVirtualFile(name, std::move(text));
    return collect(fileId, options, sources, diagnostics);
}

} // namespace osgPov::sdl
